// Downbeats, meter and phrases (bars.hpp) on songs whose bars are known: the synthetic
// corpus's arrangements (General MIDI instruments or oscillators, 3/4 and 4/4, written
// downbeats), and make_song's grooves for the bookkeeping.
#include "dancenet/audio/bars.hpp"

#include "common/synth_corpus.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/constants.hpp"
#include "dancenet/audio/features.hpp"
#include "dancenet/synth/groove_song.hpp"

namespace dancenet::audio {
namespace {

struct Song {
  Analysis analysis;
  std::vector<double> beats;
};

Song render(double bpm, int bar, uint64_t seed) {
  const synth::GrooveSong g = synth::make_song({.bpm = bpm, .beats_per_bar = bar, .seconds = 24, .seed = seed});
  return {analyze(g.samples), g.beats};
}

TEST(Bars, FindTheMeterAndDownbeatsOfTheSyntheticCorpus) {
  const test::SynthCorpus& corpus = test::synth_corpus({8, 30, 11});
  const nlohmann::json index = nlohmann::json::parse(std::ifstream(corpus.root + "/index.json"));
  double on_truth = 0, tracked = 0;
  int threes = 0;
  for (const auto& item : index["items"]) {
    const nlohmann::json truth = nlohmann::json::parse(std::ifstream(corpus.root + "/" + item["beats"].get<std::string>()));
    const auto beats = truth["beats"].get<std::vector<double>>();
    const auto downbeats = truth["downbeats"].get<std::vector<double>>();
    const int meter = item["meter"];
    threes += meter == 3;
    const Analysis a = analyze_file(corpus.root + "/" + item["music"].get<std::string>());
    const BarTrack t = track_bars(a, beats);
    EXPECT_EQ(t.beats_per_bar, meter) << item["id"];
    const BarTrack b = track_bars(a, track_beats(a).beats);
    EXPECT_EQ(b.beats_per_bar, meter) << item["id"] << " (tracked beats)";
    on_truth += beat_f_measure(downbeats, t.downbeats), tracked += beat_f_measure(downbeats, b.downbeats);
  }
  const double n = double(index["items"].size());
  EXPECT_GE(threes, 1);  // both meters are tested
  EXPECT_GE(on_truth / n, 0.95);
  EXPECT_GE(tracked / n, 0.9);
}

TEST(Bars, PositionsAndPhrasesAreConsistent) {
  const Song s = render(120, 4, 3);
  const BarTrack b = track_bars(s.analysis, s.beats);
  ASSERT_EQ(b.beat_in_bar.size(), s.beats.size());
  ASSERT_EQ(b.beat_in_phrase.size(), s.beats.size());
  const int span = 2 * b.beats_per_bar;  // BarOptions::bars_per_phrase = 2
  size_t downbeats = 0, phrases = 0;
  for (size_t i = 0; i < s.beats.size(); ++i) {
    EXPECT_EQ(b.beat_in_phrase[i] % b.beats_per_bar, b.beat_in_bar[i]) << i;  // phrases start on a bar
    if (i > 0) {
      EXPECT_EQ(b.beat_in_bar[i], (b.beat_in_bar[i - 1] + 1) % b.beats_per_bar) << i;
      EXPECT_EQ(b.beat_in_phrase[i], (b.beat_in_phrase[i - 1] + 1) % span) << i;
    }
    if (b.beat_in_bar[i] == 0) {
      EXPECT_DOUBLE_EQ(b.downbeats.at(downbeats++), s.beats[i]);
    }
    if (b.beat_in_phrase[i] == 0) {
      EXPECT_DOUBLE_EQ(b.phrase_starts.at(phrases++), s.beats[i]);
    }
  }
  EXPECT_EQ(downbeats, b.downbeats.size());
  EXPECT_EQ(phrases, b.phrase_starts.size());
  EXPECT_GT(b.confidence, 0.5);
}

// n beats at 120 BPM from 0.25 s, and the silence they fit in (half a beat to spare).
std::vector<double> beat_times(int n) {
  std::vector<double> beats;
  for (int i = 0; i < n; ++i) beats.push_back(0.25 + 0.5 * i);
  return beats;
}
std::vector<float> silence_for(const std::vector<double>& beats) {
  return std::vector<float>(size_t((beats.back() + 0.75) * kSampleRate), 0.0f);
}

// A tone burst of `seconds` at `hz` added to `x` at `t0`, decaying.
void add_burst(std::vector<float>& x, double t0, double hz, double seconds, double amplitude) {
  for (int k = 0; k < int(seconds * kSampleRate) && size_t(t0 * kSampleRate) + k < x.size(); ++k) {
    const double t = double(k) / kSampleRate;
    x[size_t(t0 * kSampleRate) + k] += float(amplitude * std::exp(-t / (0.3 * seconds)) * std::sin(2 * M_PI * hz * t));
  }
}

// The phrase grid is the one whose starts are the stronger downbeats: a new note held through
// each bar (a bass line of four pitches) struck harder on every other downbeat, and a tick on
// every beat; the first beat is a pickup.
TEST(Bars, PhrasesStartOnTheStrongerOfTheBarPairs) {
  const int n = 48;
  const std::vector<double> beats = beat_times(n);
  std::vector<float> x = silence_for(beats);
  const double line[] = {110.0, 147.0, 165.0, 131.0};
  for (int i = 0; i < n; ++i) {
    add_burst(x, beats[i], 5000.0, 0.03, 0.1);
    if (i % 4 == 1) add_burst(x, beats[i], line[(i / 4) % 4], 2.0, i % 8 == 5 ? 0.8 : 0.3);
  }
  const BarTrack b = track_bars(analyze(x), beats);
  ASSERT_EQ(b.beats_per_bar, 4);
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(b.beat_in_bar[i], (i + 3) % 4) << i;
    EXPECT_EQ(b.beat_in_phrase[i], (i + 3) % 8) << i;
  }
}

// Each cue reads what its name says: on a signal with a low note (60 Hz) on the even beats and
// a short high tone (5 kHz) on the odd ones, the bass cues are up on the even beats, the high
// onset on the odd ones.
TEST(Bars, EachCueReadsItsOwnPartOfTheSpectrum) {
  const int n = 40;
  const std::vector<double> beats = beat_times(n);
  std::vector<float> x = silence_for(beats);
  for (int i = 0; i < n; ++i) add_burst(x, beats[i], i % 2 ? 5000.0 : 60.0, i % 2 ? 0.05 : 0.3, 0.5);
  const BarCues c = bar_cues(analyze(x), beats);
  ASSERT_EQ(c.rows(), n);
  auto mean_at = [&](int cue, int parity) {
    double sum = 0;
    for (int i = parity; i < n; i += 2) sum += c(i, cue);
    return sum / (n / 2);
  };
  for (int cue : {kBassOnset, kBassLoudnessRise}) EXPECT_GT(mean_at(cue, 0), mean_at(cue, 1) + 1.0) << cue;
  EXPECT_GT(mean_at(kHighOnset, 1), mean_at(kHighOnset, 0) + 1.0);
  // z-scored: mean 0, standard deviation 1 (or all 0 where a cue never varies).
  for (int cue = 0; cue < kNumBarCues; ++cue) {
    EXPECT_NEAR(c.col(cue).mean(), 0.0, 1e-9) << cue;
    const double sd = std::sqrt(c.col(cue).squaredNorm() / n);
    EXPECT_TRUE(std::fabs(sd - 1.0) < 1e-9 || sd == 0.0) << cue << ": " << sd;
  }
}

TEST(Bars, TooFewBeatsGiveNoBars) {
  const Song s = render(120, 4, 5);
  const BarTrack b = track_bars(s.analysis, {s.beats[0], s.beats[1], s.beats[2], s.beats[3], s.beats[4]});
  EXPECT_EQ(b.beats_per_bar, 0);
  EXPECT_TRUE(b.downbeats.empty());
  EXPECT_TRUE(b.beat_in_bar.empty());
  EXPECT_EQ(track_bars(s.analysis, {}).beats_per_bar, 0);
}

}  // namespace
}  // namespace dancenet::audio
