// Tests of the written synthetic dataset: byte-identical for a seed, every file loads back
// through the audio and motion readers and matches what was synthesised, bad options and
// bad folders give one clear error, and the `dancenet synth` command works.
#include "dancenet/synth/dataset.hpp"

#include "dancenet/audio/io.hpp"
#include "dancenet/motion/formats.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace dancenet::synth {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("dancenet_synth_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

SynthOptions small_options(uint64_t seed) {
  SynthOptions o;
  o.songs = 7;  // every style, and house twice
  o.seconds = 6;
  o.seed = seed;
  return o;
}

TEST(SynthDataset, SameSeedGivesByteIdenticalFiles) {
  const fs::path a = fresh_dir("a"), b = fresh_dir("b"), c = fresh_dir("c");
  write_synth_dataset(a.string(), small_options(5));
  write_synth_dataset(b.string(), small_options(5));
  write_synth_dataset(c.string(), small_options(6));
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), a);
    EXPECT_EQ(rel.extension() == ".tmp", false) << rel;
    ASSERT_TRUE(fs::exists(b / rel)) << rel;
    EXPECT_TRUE(slurp(e.path()) == slurp(b / rel)) << rel << " differs between two runs with the same seed";
    ++files;
  }
  EXPECT_EQ(files, 2 + 3 * 7);
  EXPECT_FALSE(slurp(a / "music/synth_00000.wav") == slurp(c / "music/synth_00000.wav"));
  EXPECT_FALSE(slurp(a / "motion/synth_00000.json") == slurp(c / "motion/synth_00000.json"));
  for (const auto& p : {a, b, c}) fs::remove_all(p);
}

TEST(SynthDataset, WrittenFilesLoadBackAndMatchTheSynthesis) {
  const fs::path dir = fresh_dir("load");
  const SynthOptions o = small_options(9);
  write_synth_dataset(dir.string(), o);
  const nlohmann::json index = nlohmann::json::parse(slurp(dir / "index.json"));
  ASSERT_EQ(index["items"].size(), 7u);
  EXPECT_EQ(index["styles"].size(), size_t(kStyleCount));
  const nlohmann::json vocab = nlohmann::json::parse(slurp(dir / "vocabulary.json"));
  for (Style st : kAllStyles) {
    // Each style's typical key poses: named moves of the library with 24 rotations each.
    const auto& moves = vocab["styles"][style_name(st)]["moves"];
    ASSERT_GE(moves.size(), 8u) << style_name(st);
    for (const auto& m : moves) EXPECT_EQ(m["local_rotations"].size(), 24u);
  }

  for (int i = 0; i < 7; ++i) {
    const nlohmann::json& item = index["items"][i];
    const SynthSong song = make_synth_song(o, i);
    EXPECT_EQ(item["id"], song.id);
    EXPECT_EQ(item["style"], style_name(kAllStyles[i % kStyleCount]));

    const audio::Audio a = audio::load_audio((dir / item["music"].get<std::string>()).string(), o.sample_rate);
    ASSERT_EQ(a.samples.size(), song.audio.size());
    for (size_t k = 0; k < a.samples.size(); k += 97) ASSERT_NEAR(a.samples[k], song.audio[k], 2.0 / 32768);

    const motion::Motion m = motion::read_phantomdance((dir / item["motion"].get<std::string>()).string());
    ASSERT_EQ(m.frames(), song.dances[0].motion.frames());
    const motion::Skeleton& sk = song.dances[0].motion.skeleton;
    for (int t = 0; t < m.frames(); t += 7) {
      ASSERT_LT((m.root_positions[t] - song.dances[0].motion.root_positions[t]).norm(), 1e-4f);
      for (int j = 0; j < sk.joints(); ++j)
        ASSERT_LT(m.rotation(t, j).angularDistance(song.dances[0].motion.rotation(t, j)), 1e-3f) << "frame " << t << " joint " << j;
    }

    const nlohmann::json beats = nlohmann::json::parse(slurp(dir / item["beats"].get<std::string>()));
    EXPECT_EQ(beats["style"], item["style"]);
    EXPECT_EQ(beats["meter"], song.plan.meter);
    EXPECT_EQ(beats["beats"].get<std::vector<double>>(), song.plan.beats);
    EXPECT_EQ(beats["downbeats"].size(), song.plan.downbeats().size());
    EXPECT_EQ(beats["moves"].size(), song.plan.beats.size());
    EXPECT_FALSE(beats["moves"][0].get<std::string>().empty());  // a move starts on the first beat
    EXPECT_DOUBLE_EQ(beats["tempo_bpm"].get<double>(), song.plan.tempo_bpm);
  }
  fs::remove_all(dir);
}

TEST(SynthDataset, SeveralDancesPerSongShareTheMusicAndDiffer) {
  const fs::path dir = fresh_dir("multi");
  SynthOptions o = small_options(4);
  o.songs = 2;
  o.dances_per_song = 3;
  write_synth_dataset(dir.string(), o);
  const nlohmann::json index = nlohmann::json::parse(slurp(dir / "index.json"));
  ASSERT_EQ(index["items"].size(), 6u);
  for (int i = 0; i < 2; ++i) {
    std::vector<std::string> motions;
    for (int k = 0; k < 3; ++k) {
      const nlohmann::json& item = index["items"][i * 3 + k];
      EXPECT_EQ(item["song"], index["items"][i * 3]["id"]);
      EXPECT_EQ(item["dance"], k);
      EXPECT_EQ(item["music"], index["items"][i * 3]["music"]);
      motions.push_back(slurp(dir / item["motion"].get<std::string>()));
    }
    EXPECT_NE(motions[0], motions[1]);
    EXPECT_NE(motions[1], motions[2]);
  }
  // Dance 0 is the dance a one-dance corpus has.
  const fs::path one = fresh_dir("multi_one");
  o.dances_per_song = 1;
  write_synth_dataset(one.string(), o);
  EXPECT_EQ(slurp(one / "motion/synth_00001.json"), slurp(dir / "motion/synth_00001.json"));
  fs::remove_all(dir);
  fs::remove_all(one);
}

TEST(SynthDataset, BadOptionsAndFoldersGiveOneClearError) {
  const fs::path dir = fresh_dir("bad");
  SynthOptions o = small_options(1);
  o.songs = 0;
  try {
    write_synth_dataset(dir.string(), o);
    FAIL() << "no error for 0 songs";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--songs"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir));
  o = small_options(1);
  o.seconds = 1;
  EXPECT_THROW(write_synth_dataset(dir.string(), o), std::runtime_error);
  o.seconds = std::nan("");
  EXPECT_THROW(write_synth_dataset(dir.string(), o), std::runtime_error);
  for (int k : {0, 17}) {
    o = small_options(1);
    o.dances_per_song = k;
    try {
      write_synth_dataset(dir.string(), o);
      FAIL() << "no error for " << k << " dances per song";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("--dances-per-song"), std::string::npos) << e.what();
    }
  }
  // The output path is an existing file, not a folder.
  { std::ofstream(dir.string()) << "x"; }
  o = small_options(1);
  try {
    write_synth_dataset(dir.string(), o);
    FAIL() << "no error for a file as the output folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
  }
  fs::remove(dir);
}

int run(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(SynthCommand, WritesTheDatasetAndRejectsBadArguments) {
  const fs::path dir = fresh_dir("cli"), err = dir.string() + ".err";
  ASSERT_EQ(run(std::string(DANCENET_BINARY) + " synth --out " + dir.string() + " --songs 2 --seconds 5 --seed 3 2>" + err.string()), 0);
  EXPECT_TRUE(fs::exists(dir / "index.json"));
  EXPECT_TRUE(fs::exists(dir / "music/synth_00001.wav"));
  EXPECT_TRUE(fs::exists(dir / "motion/synth_00001.json"));
  EXPECT_NE(slurp(err).find("wrote 2 songs"), std::string::npos) << slurp(err);
  EXPECT_EQ(run(std::string(DANCENET_BINARY) + " synth --out " + dir.string() + " --songs 0 2>" + err.string()), 1);
  EXPECT_EQ(slurp(err).rfind("dancenet: synth: --songs 0", 0), 0u) << slurp(err);
  fs::remove_all(dir);
  fs::remove(err);
}

}  // namespace
}  // namespace dancenet::synth
