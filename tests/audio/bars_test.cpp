// Downbeats, meter and phrases (bars.hpp) on songs whose bars are known: the synthetic
// corpus's arrangements (General MIDI instruments or oscillators, 3/4 and 4/4, written
// downbeats), and make_song's grooves for the bookkeeping.
#include "dancenet/audio/bars.hpp"

#include "common/synth_corpus.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "dancenet/audio/beats.hpp"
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
  EXPECT_GT(b.contrast, 0.5);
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
