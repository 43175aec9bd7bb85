// Local tempo (tempogram.hpp): songs whose tempo steps between two sections are followed, and a
// steady song's period is left exactly as it was.
#include "dancenet/audio/tempogram.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/features.hpp"
#include "dancenet/synth/groove_song.hpp"

namespace dancenet::audio {
namespace {

struct Stepped {
  std::vector<float> samples;
  std::vector<double> beats;
};

// 15 s at `from` BPM, then 15 s at `to`, the second part starting on the beat after the first
// part's last.
Stepped tempo_step(double from, double to, uint64_t seed) {
  const synth::GrooveSong a = synth::make_song({.bpm = from, .seconds = 15, .seed = seed});
  const synth::GrooveSong b = synth::make_song({.bpm = to, .seconds = 15, .seed = seed + 1});
  const size_t cut = std::min(a.samples.size(), size_t((a.beats.back() + 60.0 / from) * a.sample_rate));
  Stepped s{{a.samples.begin(), a.samples.begin() + cut}, a.beats};
  const double offset = double(cut) / a.sample_rate;
  s.samples.insert(s.samples.end(), b.samples.begin(), b.samples.end());
  for (double t : b.beats) s.beats.push_back(t + offset);
  return s;
}

TEST(LocalTempo, TempoStepsBetweenSectionsAreFollowed) {
  // The two cases first (F 0.73 and 0.54 with one tempo per song).
  const std::vector<std::pair<double, double>> steps = {{100, 130}, {120, 90}, {90, 120}, {160, 120}, {110, 150}};
  for (const auto& [from, to] : steps) {
    const Stepped s = tempo_step(from, to, uint64_t(from + to));
    const Analysis a = analyze(s.samples);
    const double f = beat_f_measure(s.beats, track_beats(a).beats);
    BeatOptions global;
    global.local_tempo = false;
    const double f_global = beat_f_measure(s.beats, track_beats(a, global).beats);
    std::printf("  %3.0f -> %3.0f BPM: F %.3f (one tempo: %.3f)\n", from, to, f, f_global);
    EXPECT_GE(f, 0.95) << from << " -> " << to;
    EXPECT_LT(f_global, 0.9) << from << " -> " << to << ": the case no longer needs the local tempo";
  }
}

TEST(LocalTempo, EachTempoGetsItsOwnOctave) {
  // Steps where one section alone would be tracked at another octave (a slow backbeat's hi-hat
  // eighths, a fast one's snares between the beats): with one verdict for the whole song these
  // scored F 0.76-0.86, one section at double or half tempo.
  const std::vector<std::pair<double, double>> steps = {{75, 100}, {140, 105}, {105, 140}, {85, 115},
                                                        {180, 135}, {135, 180}, {65, 90}, {100, 75}};
  for (const auto& [from, to] : steps) {
    const Stepped s = tempo_step(from, to, uint64_t(from + to));
    const double f = beat_f_measure(s.beats, track_beats(analyze(s.samples)).beats);
    std::printf("  %3.0f -> %3.0f BPM: F %.3f\n", from, to, f);
    EXPECT_GE(f, 0.95) << from << " -> " << to;
  }
}

TEST(LocalTempo, ASteadySongKeepsItsOnePeriod) {
  const synth::GrooveSong g = synth::make_song({.bpm = 118, .seconds = 30, .seed = 9});
  const Analysis a = analyze(g.samples);
  const Tempogram tg = tempogram(a.onset, int(8 * kFrameRate));
  const double period = 60.0 * kFrameRate / 118.0;
  const std::vector<double> p = local_period(tg, a.num_frames(), period, TempoOptions{});
  ASSERT_EQ(int(p.size()), a.num_frames());
  EXPECT_TRUE(std::all_of(p.begin(), p.end(), [&](double q) { return q == period; }));
  BeatOptions global;
  global.local_tempo = false;
  EXPECT_EQ(track_beats(a).beats, track_beats(a, global).beats);
}

TEST(LocalTempo, TempogramWindowsOneASecondAndQuietOnesUnused) {
  std::vector<float> onset(30 * 43, 0.0f);
  for (size_t t = 15 * 43; t < onset.size(); t += 20) onset[t] = 5.0f;  // silence, then a pulse
  const Tempogram tg = tempogram(onset, 344);
  ASSERT_EQ(tg.centres.size(), tg.acf.size());
  EXPECT_EQ(tg.centres[1] - tg.centres[0], 43);
  EXPECT_FALSE(tg.used.front());
  EXPECT_TRUE(tg.used.back());
  EXPECT_NEAR(tg.acf.back()[0], 1.0, 1e-9);                               // normalised at lag 0
  EXPECT_GT(tg.acf.back()[20], 0.5);                                       // the pulse's period
  EXPECT_GT(tg.acf.back()[20], tg.acf.back()[10] + 0.5);
}

}  // namespace
}  // namespace dancenet::audio
