// A user's beat times (beats_file.hpp): the formats `dancenet beats` writes and JSON read back;
// a song's known bars; every malformed file refused with one line naming it; random bytes
// never crash the readers.
#include "dancenet/audio/beats_file.hpp"

#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

namespace dancenet::audio {
namespace {

std::string write(const test::TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir.file(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The message of read_beats_file's error ("" if it reads).
std::string error_of(const std::string& path) {
  try {
    read_beats_file(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(BeatsFile, ReadsTextAndJson) {
  const test::TempDir dir;
  const std::vector<double> want = {0.5, 1.0, 1.52};
  EXPECT_EQ(read_beats_file(write(dir, "a.txt", "# my beats\n0.500\n\n1.000\r\n 1.52  # last\n")), want);
  EXPECT_EQ(read_beats_file(write(dir, "b.json", R"({"tempo_bpm": 118, "beats": [0.5, 1.0, 1.52]})")), want);
  EXPECT_EQ(read_beats_file(write(dir, "c.json", " [0.5, 1, 1.52]")), want);
}

TEST(BeatsFile, BadFilesFailWithOneLineNamingThem) {
  const test::TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "empty file"},
      {"  \n\n", "empty file"},
      {"0.5\nabc\n", "line 2 is not a time"},
      {"0.5 0.7\n", "line 1 is not a time"},
      {"1.0\n0.5\n", "not after the beat before it"},
      {"1.0\n1.0\n", "not after the beat before it"},
      {"-0.5\n1.0\n", "negative or not finite"},
      {"0.5\n1e9\n", "3-hour limit"},
      {"0.5\n", "1 beat(s)"},
      {"{\"tempo\": 120}", "without a \"beats\" array"},
      {"{\"beats\": 3}", "not an array"},
      {"{\"beats\": [0.5, \"x\"]}", "beat 2 is not a number"},
      {"[0.5, 1.0", "not valid JSON"},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    const std::string path = write(dir, "bad" + std::to_string(i), cases[i].first);
    const std::string e = error_of(path);
    EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << e;
    EXPECT_NE(e.find(cases[i].second), std::string::npos) << "file \"" << cases[i].first << "\": " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  EXPECT_NE(error_of(dir.file("missing.txt")).find("cannot open"), std::string::npos);
}

TEST(BeatsFile, KnownBarsReadBothListsAndRefuseBadOnes) {
  const test::TempDir dir;
  const KnownBars k = read_known_bars(write(dir, "ok.json", R"({"beats": [0.5, 1, 1.5, 2], "downbeats": [0.5, 2]})"));
  EXPECT_EQ(k.beats, (std::vector<double>{0.5, 1, 1.5, 2}));
  EXPECT_EQ(k.downbeats, (std::vector<double>{0.5, 2}));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"([0.5, 1.0])", "not a JSON object with \"beats\" and \"downbeats\""},
      {R"({"beats": [0.5, 1.0]})", "without a \"downbeats\" array"},
      {R"({"downbeats": [0.5, 1.0]})", "without a \"beats\" array"},
      {R"({"beats": [0.5, 1.0], "downbeats": [0.5]})", "1 downbeat(s); bars need at least 2"},
      {R"({"beats": [0.5, 1.0], "downbeats": [1.0, 0.5]})", "downbeat 2 (0.500000 s) is not after the downbeat"},
      {R"({"beats": [0.5, 1.0], "downbeats": [0.5, "x"]})", "downbeat 2 is not a number"},
      {R"({"beats": [0.5], "downbeats": [0.5, 1.0]})", "1 beat(s)"},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    const std::string path = write(dir, "bad" + std::to_string(i) + ".json", cases[i].first);
    std::string e;
    try {
      read_known_bars(path);
    } catch (const std::runtime_error& x) {
      e = x.what();
    }
    EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << e;
    EXPECT_NE(e.find(cases[i].second), std::string::npos) << cases[i].first << ": " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(BeatsFile, TrackFromTimesChecksTheSongLength) {
  const BeatTrack t = beat_track_from_times({1.0, 1.5, 2.0, 2.6}, 10.0, "b.txt");
  EXPECT_NEAR(t.tempo_bpm, 120.0, 1e-9);  // the median interval
  EXPECT_EQ(t.frames.size(), 4u);
  EXPECT_EQ(t.frames[1], int(std::lround(1.5 * kFrameRate)));
  EXPECT_EQ(t.confidence, 1.0);
  try {
    beat_track_from_times({1.0, 12.0}, 10.0, "b.txt");
    FAIL() << "a beat past the song's end was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("after the end of the song"), std::string::npos) << e.what();
  }
}

// Folders of songs with known bars, in both layouts; the truth files are named, not read.
TEST(BeatsFile, FindsTheSongsOfAFolder) {
  const test::TempDir dir;
  const std::string pairs = dir.file("pairs");
  std::filesystem::create_directories(pairs);
  for (const char* f : {"b.json", "b.flac", "a.json", "a.wav", "lonely.json", "notes.txt"}) write(dir, std::string("pairs/") + f, "x");
  const std::vector<KnownSong> songs = find_known_songs(pairs);
  ASSERT_EQ(songs.size(), 2u);  // lonely.json has no music beside it
  EXPECT_EQ(songs[0].name, "a");
  EXPECT_EQ(songs[0].music, pairs + "/a.wav");
  EXPECT_EQ(songs[0].truth, pairs + "/a.json");
  EXPECT_EQ(songs[1].music, pairs + "/b.flac");

  const std::string set = dir.file("set");
  std::filesystem::create_directories(set);
  write(dir, "set/index.json", R"({"items": [{"music": "music/s2.wav", "beats": "beats/s2.json"}, {"music": "music/s1.wav", "beats": "beats/s1.json"}]})");
  const std::vector<KnownSong> indexed = find_known_songs(set);
  ASSERT_EQ(indexed.size(), 2u);
  EXPECT_EQ(indexed[0].name, "s2");  // the index's order
  EXPECT_EQ(indexed[0].music, set + "/music/s2.wav");
  EXPECT_EQ(indexed[1].truth, set + "/beats/s1.json");

  auto fails = [](const std::string& folder, const std::string& named, const std::string& problem) {
    return test::throws_one_clear_line([&] { find_known_songs(folder); }, named, problem);
  };
  EXPECT_TRUE(fails(dir.file("none"), dir.file("none"), "no such folder"));
  const std::string empty = dir.file("empty");
  std::filesystem::create_directories(empty);
  EXPECT_TRUE(fails(empty, empty, "no songs"));
  write(dir, "set/index.json", R"({"items": [{"music": "m.wav"}]})");
  EXPECT_TRUE(fails(set, set + "/index.json", "an item without \"music\" and \"beats\""));
  write(dir, "set/index.json", R"({"items": [1]})");
  EXPECT_TRUE(fails(set, set + "/index.json", "an item without"));
  write(dir, "set/index.json", R"({"items": [{"music": "m.wav", "beats": 7}]})");
  EXPECT_TRUE(fails(set, set + "/index.json", "an item without"));
  write(dir, "set/index.json", R"([1, 2])");
  EXPECT_TRUE(fails(set, set + "/index.json", "no \"items\" list"));
  write(dir, "set/index.json", R"({"items": [)");
  EXPECT_TRUE(fails(set, set + "/index.json", "not valid JSON"));
}

TEST(BeatsFile, RandomBytesNeverCrash) {
  const test::TempDir dir;
  std::mt19937 rng(7);
  const std::string alphabet = "0123456789.-+eE#[]{}\",: \n\tbeatsnanif";
  for (int i = 0; i < 400; ++i) {
    std::string text(rng() % 64, ' ');
    for (char& c : text) c = i % 2 ? char(rng() % 256) : alphabet[rng() % alphabet.size()];
    const std::string path = write(dir, "fuzz", text);
    try {
      const std::vector<double> b = read_beats_file(path);
      ASSERT_GE(b.size(), 2u);
      for (size_t k = 1; k < b.size(); ++k) ASSERT_GT(b[k], b[k - 1]);
    } catch (const std::runtime_error& e) {
      ASSERT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    }
    try {
      const KnownBars k = read_known_bars(path);
      ASSERT_GE(k.beats.size(), 2u);
      ASSERT_GE(k.downbeats.size(), 2u);
    } catch (const std::runtime_error& e) {
      ASSERT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace dancenet::audio
