// `dancenet beats` and `dancenet features` as a user runs them.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "audio/test_signals.hpp"
#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/io.hpp"
#include "dancenet/synth/groove_song.hpp"

namespace dancenet::audio {
namespace {

using synth::Groove;
using synth::SongSpec;

struct CliRun {
  int status;
  std::string out, err;
};

CliRun run(const std::string& args, const TempDir& dir) {
  std::string err_file = dir.file("stderr.txt");
  std::string cmd = std::string(DANCENET_BINARY) + " " + args + " 2>" + err_file;
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) r.out.append(buf.data(), n);
  r.status = WEXITSTATUS(pclose(p));
  std::ifstream e(err_file);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  return r;
}

TEST(Cli, BeatsPrintsOneTimePerLineAndJson) {
  TempDir dir;
  SongSpec spec;
  spec.bpm = 110;
  spec.seconds = 15;
  spec.sample_rate = 44100;
  synth::GrooveSong song = synth::make_song(spec);
  std::string wav = dir.file("song.wav");
  write_audio(wav, song.samples, 44100);

  CliRun r = run("beats " + wav, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  std::vector<double> beats;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    ASSERT_EQ(line.size() - line.find('.'), 4u) << line;  // three decimals
    beats.push_back(std::stod(line));
  }
  EXPECT_GE(beat_f_measure(song.beats, beats), 0.95);

  CliRun j = run("beats " + wav + " --json", dir);
  ASSERT_EQ(j.status, 0);
  auto obj = nlohmann::json::parse(j.out);
  EXPECT_NEAR(obj["tempo_bpm"].get<double>(), 110, 2);
  EXPECT_EQ(obj["sample_rate"], kSampleRate);
  EXPECT_NEAR(obj["duration_s"].get<double>(), 15.0, 0.01);
  EXPECT_EQ(obj["beats"].size(), beats.size());

  std::string out = dir.file("beats.txt");
  ASSERT_EQ(run("beats " + wav + " --out " + out, dir).status, 0);
  std::ifstream f(out);
  std::string text((std::istreambuf_iterator<char>(f)), {});
  EXPECT_EQ(text, r.out);
}

TEST(Cli, SilenceWarnsAndBadInputFailsWithOneLine) {
  TempDir dir;
  std::string quiet = dir.file("quiet.flac");
  write_audio(quiet, std::vector<float>(5 * kSampleRate, 0.0f), kSampleRate);
  CliRun r = run("beats " + quiet, dir);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;

  CliRun missing = run("beats " + dir.file("nope.wav"), dir);
  EXPECT_EQ(missing.status, 1);
  EXPECT_EQ(missing.err, "dancenet: " + dir.file("nope.wav") + ": no such file\n");
  CliRun folder = run("features " + dir.path() + " --out " + dir.file("x.json"), dir);
  EXPECT_EQ(folder.status, 1);
  EXPECT_EQ(std::count(folder.err.begin(), folder.err.end(), '\n'), 1);
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.json")));
}

TEST(Cli, FeaturesWritesFrameBeatAndIntervalFeatures) {
  TempDir dir;
  SongSpec spec;
  spec.bpm = 96;
  spec.seconds = 12;
  synth::GrooveSong song = synth::make_song(spec);
  std::string wav = dir.file("song.ogg");
  write_audio(wav, song.samples, kSampleRate);
  std::string out = dir.file("f.json");
  CliRun r = run("features " + wav + " --out " + out + " --sub-windows 3", dir);
  ASSERT_EQ(r.status, 0) << r.err;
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
}

}  // namespace
}  // namespace dancenet::audio
