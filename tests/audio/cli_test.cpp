// `dancenet beats` and `dancenet features` as a user runs them.
#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/io.hpp"
#include "dancenet/synth/groove_song.hpp"

#include "common/command.hpp"
#include "common/flat_bar_model.hpp"
#include "common/one_line.hpp"
#include "common/synth_corpus.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace dancenet::audio {
namespace {

using synth::Groove;
using synth::SongSpec;
using test::run_dancenet;

TEST(Cli, BeatsPrintsOneTimePerLineAndJson) {
  const test::TempDir dir;
  SongSpec spec;
  spec.bpm = 110;
  spec.seconds = 15;
  spec.sample_rate = 44100;
  synth::GrooveSong song = synth::make_song(spec);
  std::string wav = dir.file("song.wav");
  write_audio(wav, song.samples, 44100);

  const test::CommandResult r = run_dancenet("beats " + wav);
  ASSERT_EQ(r.status, 0) << r;
  std::vector<double> beats;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    ASSERT_EQ(line.size() - line.find('.'), 4u) << line;  // three decimals
    beats.push_back(std::stod(line));
  }
  EXPECT_GE(beat_f_measure(song.beats, beats), 0.95);

  const test::CommandResult j = run_dancenet("beats " + wav + " --json");
  ASSERT_EQ(j.status, 0) << j;
  auto obj = nlohmann::json::parse(j.out);
  EXPECT_NEAR(obj["tempo_bpm"].get<double>(), 110, 2);
  EXPECT_EQ(obj["sample_rate"], kSampleRate);
  EXPECT_NEAR(obj["duration_s"].get<double>(), 15.0, 0.01);
  EXPECT_EQ(obj["beats"].size(), beats.size());
  // Bars and phrases (their accuracy is bars_test's): make_song is in 4/4; each downbeat is
  // a beat whose beat_in_bar is 0.
  EXPECT_EQ(obj["beats_per_bar"], 4);
  ASSERT_EQ(obj["beat_in_bar"].size(), obj["beats"].size());
  std::vector<double> downbeats;
  for (size_t i = 0; i < obj["beats"].size(); ++i)
    if (obj["beat_in_bar"][i] == 0) downbeats.push_back(obj["beats"][i]);
  EXPECT_EQ(obj["downbeats"].get<std::vector<double>>(), downbeats);
  EXPECT_FALSE(obj["phrase_starts"].empty());
  EXPECT_GE(obj["confidence"].get<double>(), kLowBeatConfidence);
  const test::CommandResult given = run_dancenet("beats " + wav + " --json --tempo 55");
  ASSERT_EQ(given.status, 0) << given;
  EXPECT_EQ(nlohmann::json::parse(given.out)["tempo_bpm"], 55.0);
  EXPECT_NE(run_dancenet("beats " + wav + " --tempo 0").status, 0);
  EXPECT_TRUE(test::fails_with_one_clear_line(run_dancenet("beats " + wav + " --tempo nan"), "tempo nan BPM",
                                              "is not in 30..400"));

  std::string out = dir.file("beats.txt");
  ASSERT_EQ(run_dancenet("beats " + wav + " --out " + out).status, 0);
  std::ifstream f(out);
  std::string text((std::istreambuf_iterator<char>(f)), {});
  EXPECT_EQ(text, r.out);
}

TEST(Cli, SilenceWarnsAndBadInputFailsWithOneLine) {
  const test::TempDir dir;
  std::string quiet = dir.file("quiet.flac");
  write_audio(quiet, std::vector<float>(5 * kSampleRate, 0.0f), kSampleRate);
  const test::CommandResult r = run_dancenet("beats " + quiet);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;

  const test::CommandResult missing = run_dancenet("beats " + dir.file("nope.wav"));
  EXPECT_EQ(missing.status, 1);
  EXPECT_EQ(missing.err, "dancenet: " + dir.file("nope.wav") + ": no such file\n");
  const test::CommandResult folder = run_dancenet("features " + dir.path() + " --out " + dir.file("x.json"));
  EXPECT_TRUE(test::fails_with_one_clear_line(folder, dir.path()));
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.json")));
}

TEST(Cli, FeaturesWritesFrameBeatAndIntervalFeatures) {
  const test::TempDir dir;
  SongSpec spec;
  spec.bpm = 96;
  spec.seconds = 12;
  synth::GrooveSong song = synth::make_song(spec);
  std::string wav = dir.file("song.ogg");
  write_audio(wav, song.samples, kSampleRate);
  std::string out = dir.file("f.json");
  const test::CommandResult r = run_dancenet("features " + wav + " --out " + out + " --sub-windows 3");
  ASSERT_EQ(r.status, 0) << r;
  std::ifstream in(out);
  auto j = nlohmann::json::parse(in);
  const int T = j["frame_features"]["shape"][0], L = int(j["beats"].size());
  EXPECT_EQ(j["frame_features"]["shape"][1], kFeatureDim);
  EXPECT_EQ(int(j["frame_features"]["data"].size()), T);
  EXPECT_NEAR(T, 12.0 * kFrameRate, 2);
  EXPECT_GT(L, 10);
  EXPECT_EQ(j["beat_features"]["shape"], nlohmann::json({L, kFeatureDim}));
  EXPECT_EQ(j["interval_features"]["shape"], nlohmann::json({L - 1, 3 * kFeatureDim}));
  EXPECT_EQ(j["interval_features"]["data"][0].size(), size_t(3 * kFeatureDim));
  EXPECT_EQ(j["layout"]["chroma"], nlohmann::json({40, 52}));
  EXPECT_EQ(j["beats_per_bar"], 4);
  EXPECT_EQ(int(j["beat_in_bar"].size()), L);
  EXPECT_EQ(int(j["beat_in_phrase"].size()), L);
}

// --beats FILE, --bar-model FILE of beats and features: the bars of the user's beats, by the
// user's model; bad files fail in one line before the song is read, and write nothing.
TEST(Cli, BeatsAndFeaturesTakeTheUsersBeatsAndBarModel) {
  const test::TempDir dir;
  const synth::GrooveSong song = synth::make_song({.bpm = 100, .beats_per_bar = 4, .seconds = 14, .seed = 6});
  const std::string wav = dir.file("song.wav");
  write_audio(wav, song.samples, kSampleRate);
  // Every other true beat: half-time beats whose bars the model still finds.
  std::string text;
  std::vector<double> half;
  for (size_t i = 0; i < song.beats.size(); i += 2) half.push_back(song.beats[i]), text += std::to_string(song.beats[i]) + "\n";
  const std::string beats = dir.file("half.txt");
  std::ofstream(beats) << text;
  const test::CommandResult given = run_dancenet("beats " + wav + " --json --beats " + beats);
  ASSERT_EQ(given.status, 0) << given;
  const nlohmann::json g = nlohmann::json::parse(given.out);
  ASSERT_EQ(g["beats"].size(), half.size());
  for (size_t i = 0; i < half.size(); ++i) EXPECT_NEAR(g["beats"][i].get<double>(), half[i], 1e-6);
  EXPECT_EQ(g["confidence"], 1.0);
  EXPECT_EQ(g["beat_in_bar"].size(), half.size());
  const test::CommandResult both = run_dancenet("beats " + wav + " --beats " + beats + " --tempo 90");
  EXPECT_NE(both.status, 0);
  EXPECT_NE(both.err.find("--tempo excludes --beats"), std::string::npos) << both;

  // A model of one meter, 5 beats: every song's bars are 5 beats long.
  const std::string five = test::write_flat_bar_model(dir.file("five.json"), 5);
  const test::CommandResult plain = run_dancenet("beats " + wav + " --bar-model " + five);  // no bars to print
  EXPECT_NE(plain.status, 0);
  EXPECT_NE(plain.err.find("--bar-model requires --json"), std::string::npos) << plain;
  const test::CommandResult b = run_dancenet("beats " + wav + " --json --bar-model " + five);
  ASSERT_EQ(b.status, 0) << b;
  EXPECT_EQ(nlohmann::json::parse(b.out)["beats_per_bar"], 5);
  const std::string features = dir.file("f.json");
  const test::CommandResult f = run_dancenet("features " + wav + " --out " + features + " --bar-model " + five + " --beats " + beats);
  ASSERT_EQ(f.status, 0) << f;
  const nlohmann::json fj = nlohmann::json::parse(std::ifstream(features));
  EXPECT_EQ(fj["beats_per_bar"], 5);
  EXPECT_EQ(fj["beats"].size(), half.size());
  EXPECT_EQ(fj["beat_features"]["shape"][0], half.size());

  // Bad files: one line naming the file, before the song is read (a missing song is not
  // reported), and no output.
  std::ofstream(dir.file("bad.json")) << R"({"format": "dancenet-bar-model", "version": 9})";
  const std::string out = dir.file("out.txt");
  EXPECT_TRUE(test::fails_with_one_clear_line(run_dancenet("beats " + dir.file("none.wav") + " --json --bar-model " + dir.file("bad.json") + " --out " + out),
                                              dir.file("bad.json"), "version 9"));
  EXPECT_TRUE(test::fails_with_one_clear_line(run_dancenet("features " + dir.file("none.wav") + " --out " + out + " --bar-model " + dir.file("no.json")),
                                              dir.file("no.json"), "cannot open bar model"));
  std::ofstream(dir.file("late.txt")) << "1.0\n2.0\n30.0\n";
  EXPECT_TRUE(test::fails_with_one_clear_line(run_dancenet("beats " + wav + " --json --beats " + dir.file("late.txt") + " --out " + out),
                                              dir.file("late.txt"), "after the end of the song"));
  EXPECT_FALSE(std::filesystem::exists(out));
}

// `dancenet fit-bars`: fits on a synth dataset and on a folder of NAME.json beside NAME.wav,
// reports each folder, and writes the model as C++ source; bad folders fail in one line.
TEST(Cli, FitBarsReportsEachFolderAndWritesTheModelSource) {
  const test::SynthCorpus& corpus = test::synth_corpus({8, 30, 11});
  const test::TempDir dir;
  // A folder of the other layout: one corpus song as NAME.wav + NAME.json.
  const std::string pairs = dir.file("pairs");
  std::filesystem::create_directories(pairs);
  const nlohmann::json index = nlohmann::json::parse(std::ifstream(corpus.root + "/index.json"));
  const auto& item = index["items"][0];
  std::filesystem::copy_file(corpus.root + "/" + item["music"].get<std::string>(), pairs + "/one.wav");
  std::filesystem::copy_file(corpus.root + "/" + item["beats"].get<std::string>(), pairs + "/one.json");

  const std::string cpp = dir.file("bar_model.cpp");
  const test::CommandResult r =
      run_dancenet("fit-bars " + corpus.root + " --test " + pairs + " --leave-one-out --cpp " + cpp + " --model " + dir.file("bars.json"));
  ASSERT_EQ(r.status, 0) << r;
  const std::string name = std::filesystem::path(corpus.root).filename().string();
  // The summary lines: "FOLDER  N songs: downbeat F X, on the tracked beats Y[; each left out ...]".
  auto summary = [&](const std::string& folder, int songs) {
    const std::string tail = " " + std::to_string(songs) + " songs: downbeat F ";
    const size_t at = r.out.find(tail, r.out.rfind("\n" + folder + " "));
    return at == std::string::npos ? std::string() : r.out.substr(at + tail.size(), r.out.find('\n', at) - at - tail.size());
  };
  const std::string fitted = summary(name, 8), tested = summary("pairs (test)", 1);
  ASSERT_FALSE(fitted.empty()) << r.out;
  ASSERT_FALSE(tested.empty()) << r.out;
  EXPECT_GE(std::stod(fitted), 0.9) << r.out;
  EXPECT_NE(fitted.find("each left out"), std::string::npos) << r.out;
  EXPECT_EQ(tested.find("each left out"), std::string::npos) << r.out;  // scored, not fitted
  std::ifstream in(cpp);
  const std::string source((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(source.find("const BarModel& default_bar_model()"), std::string::npos) << source;
  EXPECT_NE(source.find("meter(3, 0,"), std::string::npos) << source;
  EXPECT_NE(source.find("meter(4, "), std::string::npos) << source;
  EXPECT_NE(source.find(name + " (8)."), std::string::npos) << source;
  // The model file holds the fitted model (the source's 4/4 bias is the file's), and `dancenet
  // beats` reads it.
  const nlohmann::json file = nlohmann::json::parse(std::ifstream(dir.file("bars.json")));
  ASSERT_EQ(file["meters"].size(), 2u);
  char bias[64];
  std::snprintf(bias, sizeof bias, "meter(4, %.9g,", file["meters"][1]["bias"].get<double>());
  EXPECT_NE(source.find(bias), std::string::npos) << bias << "\n" << source;
  EXPECT_NE(file["meters"][1]["bias"].get<double>(), 0.0);
  const test::CommandResult with_model = run_dancenet("beats " + pairs + "/one.wav --json --bar-model " + dir.file("bars.json"));
  ASSERT_EQ(with_model.status, 0) << with_model;
  const nlohmann::json found = nlohmann::json::parse(with_model.out);
  EXPECT_EQ(found["beats_per_bar"], item["meter"]);

  const test::CommandResult missing = run_dancenet("fit-bars " + dir.file("nope"));
  EXPECT_TRUE(test::fails_with_one_clear_line(missing, dir.file("nope"), "no such folder"));
  const std::string empty = dir.file("empty");
  std::filesystem::create_directories(empty);
  EXPECT_TRUE(test::fails_with_one_clear_line(run_dancenet("fit-bars " + empty), empty, "no songs"));
  // One song cannot be left out of its own fit; a folder named with a trailing slash is
  // labelled by its name.
  const test::CommandResult one = run_dancenet("fit-bars " + pairs + "/ --leave-one-out");
  EXPECT_TRUE(test::fails_with_one_clear_line(one, pairs, "--leave-one-out needs at least 2 songs"));
  const test::CommandResult slash = run_dancenet("fit-bars " + pairs + "/");
  ASSERT_EQ(slash.status, 0) << slash;
  EXPECT_NE(slash.out.find("\npairs "), std::string::npos) << slash.out;
  EXPECT_TRUE(test::fails_with_one_clear_line(run_dancenet("fit-bars " + pairs + " --model " + dir.file("no/bars.json")),
                                              dir.file("no/bars.json"), "no folder"));
  // Other meters: the model holds the ones asked for, in that order; a song of none of them is
  // left out with a warning that names them, and a fit with no song left fails.
  const test::CommandResult two = run_dancenet("fit-bars " + pairs + " --meters 4,2 --model " + dir.file("two.json"));
  ASSERT_EQ(two.status, 0) << two;
  const nlohmann::json two_file = nlohmann::json::parse(std::ifstream(dir.file("two.json")));
  std::vector<int> meters;
  for (const auto& m : two_file["meters"]) meters.push_back(m["beats_per_bar"]);
  EXPECT_EQ(meters, std::vector<int>({4, 2}));
  const test::CommandResult five = run_dancenet("fit-bars " + pairs + " --meters 5,7");
  EXPECT_EQ(five.status, 1) << five;
  EXPECT_NE(five.err.find("one.json: its downbeats after 5 s lie on no grid of 5 or 7 beats"), std::string::npos) << five;
  EXPECT_NE(five.err.find(pairs + ": no song whose downbeats lie on a grid of 5 or 7 beats\n"), std::string::npos) << five;
  EXPECT_TRUE(test::fails_with_one_clear_line(run_dancenet("fit-bars " + pairs + " --meters 3,4,3"), "--meters", "3 is given twice"));
  for (const char* meters : {"1", "3,17"}) {
    const test::CommandResult bad = run_dancenet("fit-bars " + pairs + " --meters " + meters);
    EXPECT_NE(bad.status, 0) << meters;
    EXPECT_NE(bad.err.find("--meters"), std::string::npos) << bad;
    EXPECT_NE(bad.err.find("not in range 2 to 16"), std::string::npos) << bad;
  }
  std::ofstream(pairs + "/one.json") << R"({"beats": [0.5, 1.0, 1.5], "downbeats": [0.5]})";
  EXPECT_TRUE(test::fails_with_one_clear_line(run_dancenet("fit-bars " + pairs), pairs + "/one.json",
                                              "1 downbeat(s); bars need at least 2"));
  std::ofstream(pairs + "/one.json") << R"({"beats": [0.5, 1.0, 1.5]})";
  const test::CommandResult no_downbeats = run_dancenet("fit-bars " + pairs + " --cpp " + dir.file("x.cpp"));
  EXPECT_TRUE(test::fails_with_one_clear_line(no_downbeats, pairs + "/one.json", "downbeats"));
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.cpp")));
}

}  // namespace
}  // namespace dancenet::audio
