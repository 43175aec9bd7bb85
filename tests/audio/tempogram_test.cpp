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
  double second_starts = 0;  // seconds: where the second song begins
};

// Song `first`, then song `second` starting on the beat after the first one's last.
Stepped joined(const synth::SongSpec& first, const synth::SongSpec& second) {
  const synth::GrooveSong a = synth::make_song(first), b = synth::make_song(second);
  const size_t cut = std::min(a.samples.size(), size_t((a.beats.back() + 60.0 / first.bpm) * a.sample_rate));
  Stepped s{{a.samples.begin(), a.samples.begin() + cut}, a.beats, double(cut) / a.sample_rate};
  s.samples.insert(s.samples.end(), b.samples.begin(), b.samples.end());
  for (double t : b.beats) s.beats.push_back(t + s.second_starts);
  return s;
}

// 15 s at `from` BPM, then 15 s at `to`.
Stepped tempo_step(double from, double to, uint64_t seed) {
  return joined({.bpm = from, .seconds = 15, .seed = seed}, {.bpm = to, .seconds = 15, .seed = seed + 1});
}

TEST(LocalTempo, TempoStepsBetweenSectionsAreFollowed) {
  // The two cases first (F 0.73 and 0.54 with one tempo per song).
  const std::vector<std::pair<double, double>> steps = {{100, 130}, {120, 90}, {90, 120}, {160, 120}, {110, 150}};
  for (const auto& [from, to] : steps) {
    const Stepped s = tempo_step(from, to, uint64_t(from + to));
    const Analysis a = analyze(s.samples);
    const double f = beat_f_measure(s.beats, track_beats(a).beats);
    // Ellis's DP alone: one tempo, intervals held to it, no interval-to-interval continuity
    // (which follows some steps by itself).
    BeatOptions ellis;
    ellis.local_tempo = false, ellis.tightness = 100, ellis.continuity = 0;
    const double f_ellis = beat_f_measure(s.beats, track_beats(a, ellis).beats);
    std::printf("  %3.0f -> %3.0f BPM: F %.3f (one tempo, no continuity: %.3f)\n", from, to, f, f_ellis);
    EXPECT_GE(f, 0.95) << from << " -> " << to;
    EXPECT_LT(f_ellis, 0.9) << from << " -> " << to << ": the case is no test of following a tempo change";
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

TEST(LocalTempo, ARitardandoIsFollowed) {
  // 20 s steady, then the tempo falls linearly for a few seconds (a song's closing
  // ritardando), too short for the 8 s tempogram windows to see: the DP's interval-to-interval
  // continuity follows it. Held to the period alone (tightness 100, no continuity) the beats
  // over the ritardando scored F 0.63-0.73.
  struct Rit {
    double from, to, seconds;
  };
  for (const Rit& r : {Rit{120, 80, 6}, Rit{140, 90, 8}, Rit{90, 60, 5}, Rit{160, 100, 8}}) {
    const Stepped s = joined({.bpm = r.from, .seconds = 20, .seed = 5},
                             {.bpm = r.from, .end_bpm = r.to, .seconds = r.seconds, .seed = 6});
    const BeatTrack track = track_beats(analyze(s.samples));
    std::vector<double> slowing, tracked_slowing;
    for (double t : s.beats)
      if (t >= s.second_starts) slowing.push_back(t);
    for (double t : track.beats)
      if (t >= s.second_starts - 0.1) tracked_slowing.push_back(t);
    const double f = beat_f_measure(s.beats, track.beats), f_slowing = beat_f_measure(slowing, tracked_slowing, 0.07, 0.0);
    std::printf("  %3.0f -> %3.0f BPM over the last %.0f s: F %.3f, over the ritardando %.3f\n", r.from, r.to, r.seconds, f, f_slowing);
    EXPECT_GE(f, 0.95) << r.from << " -> " << r.to;
    EXPECT_GE(f_slowing, 0.85) << r.from << " -> " << r.to;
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
