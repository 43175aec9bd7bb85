// Bar model files (bar_model_file.hpp): the shipped model written and read back exactly, a
// read model finding the same bars, every malformed file refused with one line naming it, and
// mutated files never crashing the reader.
#include "dancenet/audio/bar_model_file.hpp"

#include "common/mutation_fuzz.hpp"
#include "common/one_line.hpp"
#include "common/flat_bar_model.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>

#include "dancenet/audio/features.hpp"
#include "dancenet/synth/groove_song.hpp"

namespace dancenet::audio {
namespace {

// The message of read_bar_model's error ("" if it reads).
std::string error_of(const std::string& path) {
  return test::error_message([&] { read_bar_model(path); });
}

void expect_same(const BarModel& a, const BarModel& b) {
  ASSERT_EQ(a.meters.size(), b.meters.size());
  for (size_t i = 0; i < a.meters.size(); ++i) {
    EXPECT_EQ(a.meters[i].beats_per_bar, b.meters[i].beats_per_bar);
    EXPECT_EQ(a.meters[i].bias, b.meters[i].bias);
    EXPECT_EQ(a.meters[i].position_weights, b.meters[i].position_weights);
    EXPECT_EQ(a.meters[i].repeat_weights, b.meters[i].repeat_weights);
  }
}

TEST(BarModelFile, TheShippedModelReadsBackExactlyAndFindsTheSameBars) {
  const test::TempDir dir;
  const std::string path = dir.file("bars.json");
  write_bar_model(path, default_bar_model());
  const BarModel read = read_bar_model(path);
  expect_same(read, default_bar_model());
  // The file names its cues, so a reader can tell what the columns are.
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(path));
  ASSERT_EQ(j["cues"].size(), size_t(kNumBarCues));
  EXPECT_EQ(j["cues"][kBassOnset], "bass_onset");

  const synth::GrooveSong g = synth::make_song({.bpm = 110, .beats_per_bar = 3, .seconds = 20, .seed = 4});
  const Analysis a = analyze(g.samples);
  BarOptions from_file;
  from_file.model = &read;
  const BarTrack shipped = track_bars(a, g.beats), loaded = track_bars(a, g.beats, from_file);
  EXPECT_EQ(loaded.beats_per_bar, shipped.beats_per_bar);
  EXPECT_EQ(loaded.beat_in_bar, shipped.beat_in_bar);
  EXPECT_EQ(loaded.confidence, shipped.confidence);
}

TEST(BarModelFile, AModelOfOtherMetersIsUsedAsWritten) {
  // One meter of 5 with all weights zero: every song is in 5, the phase the first beat's.
  const test::TempDir dir;
  const std::string path = test::write_flat_bar_model(dir.file("five.json"), 5);
  const BarModel read = read_bar_model(path);
  const synth::GrooveSong g = synth::make_song({.bpm = 120, .beats_per_bar = 4, .seconds = 12, .seed = 2});
  BarOptions opt;
  opt.model = &read;
  const BarTrack t = track_bars(analyze(g.samples), g.beats, opt);
  EXPECT_EQ(t.beats_per_bar, 5);
  EXPECT_EQ(t.beat_in_bar[5], 0);
}

TEST(BarModelFile, MalformedFilesAreRefusedWithOneLineNamingThem) {
  const test::TempDir dir;
  const std::string good = bar_model_text(default_bar_model());
  // Each case edits the shipped model's JSON and names the problem its message must give.
  struct Case {
    const char* problem;
    std::function<void(nlohmann::json&)> edit;
  };
  const Case cases[] = {
      {"not a bar model", [](nlohmann::json& j) { j.erase("format"); }},
      {"not a bar model", [](nlohmann::json& j) { j = nlohmann::json::array({1, 2}); }},
      {"version 2", [](nlohmann::json& j) { j["version"] = 2; }},
      {"cues are not this build's", [](nlohmann::json& j) { std::swap(j["cues"][0], j["cues"][1]); }},
      {"cues are not this build's", [](nlohmann::json& j) { j["cues"].erase(6); }},
      {"no \"meters\"", [](nlohmann::json& j) { j["meters"] = nlohmann::json::array(); }},
      {"meter 3 has 3 beats per bar, as an earlier one", [](nlohmann::json& j) {
         for (int i = 0; i < 100; ++i) j["meters"].push_back(j["meters"][0]);
       }},
      {"meter 1 has no \"bias\"", [](nlohmann::json& j) { j["meters"][0].erase("bias"); }},
      {"meter 2: beats_per_bar is not a whole number in 2..16", [](nlohmann::json& j) { j["meters"][1]["beats_per_bar"] = 1; }},
      {"beats_per_bar is not a whole number", [](nlohmann::json& j) { j["meters"][0]["beats_per_bar"] = 3.5; }},
      {"beats_per_bar is not a whole number", [](nlohmann::json& j) { j["meters"][0]["beats_per_bar"] = 17; }},
      {"meter 2 has 3 beats per bar, as an earlier one", [](nlohmann::json& j) {
         j["meters"][1] = j["meters"][0];
       }},
      {"position_weights is not a list of 3 rows", [](nlohmann::json& j) { j["meters"][0]["position_weights"].erase(0); }},
      {"position_weights row 2 is not a list of 7 numbers",
       [](nlohmann::json& j) { j["meters"][0]["position_weights"][1].push_back(0.5); }},
      {"repeat_weights: weight 3 is not a number", [](nlohmann::json& j) { j["meters"][1]["repeat_weights"][2] = "x"; }},
      {"meter 2: repeat weight 1 is not finite and within ±1e+06", [](nlohmann::json& j) { j["meters"][1]["repeat_weights"][0] = 2e6; }},
      {"meter 1: position weight 7 of row 3 is not finite", [](nlohmann::json& j) { j["meters"][0]["position_weights"][2][6] = -3e6; }},
      {"meter 2: the bias is not finite", [](nlohmann::json& j) { j["meters"][1]["bias"] = -1e7; }},
      {"meter 1: bias is not a number", [](nlohmann::json& j) { j["meters"][0]["bias"] = nullptr; }},
  };
  for (const Case& c : cases) {
    nlohmann::json j = nlohmann::json::parse(good);
    c.edit(j);
    const std::string path = dir.write("bad.json", j.dump());
    const std::string e = error_of(path);
    EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << c.problem << ": " << e;
    EXPECT_NE(e.find(c.problem), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  EXPECT_NE(error_of(dir.file("missing.json")).find("cannot open bar model"), std::string::npos);
  EXPECT_NE(error_of(dir.write("empty.json", "")).find("empty file"), std::string::npos);
  EXPECT_NE(error_of(dir.write("cut.json", good.substr(0, good.size() / 2))).find("not valid JSON"), std::string::npos);
  // A number past a double's range is refused too.
  nlohmann::json j = nlohmann::json::parse(good);
  j["meters"][1]["bias"] = 12345.5;
  std::string huge = j.dump();
  huge.replace(huge.find("12345.5"), 7, "1e999");
  const std::string e = error_of(dir.write("huge.json", huge));
  EXPECT_EQ(e.rfind(dir.file("huge.json") + ": ", 0), 0u) << e;
}

// The writer refuses what the reader would: a fit gone wrong is not saved for later.
TEST(BarModelFile, AModelTheReaderWouldRefuseIsNotWritten) {
  const test::TempDir dir;
  BarModel broken = default_bar_model();
  broken.meters[1].repeat_weights(2) = std::nan("");
  const std::string path = dir.file("broken.json");
  try {
    write_bar_model(path, broken);
    FAIL() << "a NaN weight was written";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": not written: meter 2: repeat weight 3 is not finite and within ±1e+06");
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  BarModel twice = default_bar_model();
  twice.meters[1] = twice.meters[0];
  EXPECT_THROW(write_bar_model(path, twice), std::runtime_error);
  EXPECT_THROW(write_bar_model(path, BarModel{}), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(path));
}

// A model whose only meter needs more beats than the song has (two bars of 16) finds no bars.
TEST(BarModelFile, AMeterLongerThanTheSongGivesNoBars) {
  const BarModel model{{test::flat_meter(16)}};
  const synth::GrooveSong g = synth::make_song({.bpm = 120, .beats_per_bar = 4, .seconds = 12, .seed = 2});
  ASSERT_LT(g.beats.size(), 32u);
  BarOptions opt;
  opt.model = &model;
  const BarTrack t = track_bars(analyze(g.samples), g.beats, opt);
  EXPECT_EQ(t.beats_per_bar, 0);
  EXPECT_TRUE(t.beat_in_bar.empty());
  EXPECT_TRUE(t.downbeats.empty());
  EXPECT_TRUE(t.phrase_starts.empty());
}

TEST(BarModelFile, MutatedFilesNeverCrashTheReader) {
  const test::TempDir dir;
  const test::FuzzOutcome o = test::fuzz_mutations(bar_model_text(default_bar_model()), dir.file("m.json"),
                                                   {.seed = 3, .files = 400, .alphabet = "0123456789.-e[]{}\",: "},
                                                   [](const std::string& path) {
                                                     const BarModel m = read_bar_model(path);
                                                     for (const MeterTemplate& t : m.meters)
                                                       ASSERT_EQ(t.position_weights.rows(), t.beats_per_bar);
                                                   });
  EXPECT_GT(o.rejected, 0);
  EXPECT_GT(o.parsed, 0);  // edits of a digit still read
}

}  // namespace
}  // namespace dancenet::audio
