// Tests of the written synthetic dataset: byte-identical for a seed, every file loads back
// through the audio and motion readers and matches what was synthesised, bad options and
// bad folders give one clear error, and the `dancenet synth` command works.
#include "dancenet/synth/dataset.hpp"

#include "dancenet/audio/io.hpp"
#include "dancenet/motion/formats.hpp"

#include "common/command.hpp"
#include "common/files.hpp"
#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace dancenet::synth {
namespace {

namespace fs = std::filesystem;

using test::read_bytes;

SynthOptions small_options(uint64_t seed) {
  SynthOptions o;
  o.songs = 7;  // every style, and house twice
  o.seconds = 6;
  o.seed = seed;
  return o;
}

TEST(SynthDataset, SameSeedGivesByteIdenticalFiles) {
  const test::TempDir tmp;
  const fs::path a = tmp.file("a"), b = tmp.file("b"), c = tmp.file("c");
  write_synth_dataset(a.string(), small_options(5));
  write_synth_dataset(b.string(), small_options(5));
  write_synth_dataset(c.string(), small_options(6));
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), a);
    EXPECT_EQ(rel.extension() == ".tmp", false) << rel;
    ASSERT_TRUE(fs::exists(b / rel)) << rel;
    EXPECT_TRUE(read_bytes(e.path()) == read_bytes(b / rel)) << rel << " differs between two runs with the same seed";
    ++files;
  }
  EXPECT_EQ(files, 2 + 3 * 7);
  EXPECT_FALSE(read_bytes(a / "music/synth_00000.wav") == read_bytes(c / "music/synth_00000.wav"));
  EXPECT_FALSE(read_bytes(a / "motion/synth_00000.json") == read_bytes(c / "motion/synth_00000.json"));
}

TEST(SynthDataset, WrittenFilesLoadBackAndMatchTheSynthesis) {
  const test::TempDir tmp;
  const fs::path dir = tmp.file("load");
  const SynthOptions o = small_options(9);
  write_synth_dataset(dir.string(), o);
  const nlohmann::json index = nlohmann::json::parse(read_bytes(dir / "index.json"));
  ASSERT_EQ(index["items"].size(), 7u);
  EXPECT_EQ(index["styles"].size(), size_t(kStyleCount));
  const nlohmann::json vocab = nlohmann::json::parse(read_bytes(dir / "vocabulary.json"));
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

    const nlohmann::json beats = nlohmann::json::parse(read_bytes(dir / item["beats"].get<std::string>()));
    EXPECT_EQ(beats["style"], item["style"]);
    EXPECT_EQ(beats["meter"], song.plan.meter);
    EXPECT_EQ(beats["beats"].get<std::vector<double>>(), song.plan.beats);
    EXPECT_EQ(beats["downbeats"].size(), song.plan.downbeats().size());
    EXPECT_EQ(beats["moves"].size(), song.plan.beats.size());
    EXPECT_FALSE(beats["moves"][0].get<std::string>().empty());  // a move starts on the first beat
    EXPECT_DOUBLE_EQ(beats["tempo_bpm"].get<double>(), song.plan.tempo_bpm);
  }
}

TEST(SynthDataset, SeveralDancesPerSongShareTheMusicAndDiffer) {
  const test::TempDir tmp;
  const fs::path dir = tmp.file("multi");
  SynthOptions o = small_options(4);
  o.songs = 2;
  o.dances_per_song = 3;
  write_synth_dataset(dir.string(), o);
  const nlohmann::json index = nlohmann::json::parse(read_bytes(dir / "index.json"));
  ASSERT_EQ(index["items"].size(), 6u);
  for (int i = 0; i < 2; ++i) {
    std::vector<std::string> motions;
    for (int k = 0; k < 3; ++k) {
      const nlohmann::json& item = index["items"][i * 3 + k];
      EXPECT_EQ(item["song"], index["items"][i * 3]["id"]);
      EXPECT_EQ(item["dance"], k);
      EXPECT_EQ(item["music"], index["items"][i * 3]["music"]);
      motions.push_back(read_bytes(dir / item["motion"].get<std::string>()));
    }
    EXPECT_NE(motions[0], motions[1]);
    EXPECT_NE(motions[1], motions[2]);
  }
  // Dance 0 is the dance a one-dance corpus has.
  const fs::path one = tmp.file("multi_one");
  o.dances_per_song = 1;
  write_synth_dataset(one.string(), o);
  EXPECT_EQ(read_bytes(one / "motion/synth_00001.json"), read_bytes(dir / "motion/synth_00001.json"));
}

TEST(SynthDataset, BadOptionsAndFoldersGiveOneClearError) {
  const test::TempDir tmp;
  const std::string dir = tmp.file("bad");
  SynthOptions o = small_options(1);
  const auto write = [&] { write_synth_dataset(dir, o); };
  o.songs = 0;
  EXPECT_TRUE(test::throws_one_clear_line(write, "--songs"));
  EXPECT_FALSE(fs::exists(dir));
  o = small_options(1);
  o.seconds = 1;
  EXPECT_THROW(write_synth_dataset(dir, o), std::runtime_error);
  o.seconds = std::nan("");
  EXPECT_THROW(write_synth_dataset(dir, o), std::runtime_error);
  for (int k : {0, 17}) {
    o = small_options(1);
    o.dances_per_song = k;
    EXPECT_TRUE(test::throws_one_clear_line(write, "--dances-per-song")) << k << " dances per song";
  }
  // The output path is an existing file, not a folder.
  tmp.write("bad", "x");
  o = small_options(1);
  EXPECT_TRUE(test::throws_one_clear_line(write, dir));
}

TEST(SynthCommand, WritesTheDatasetAndRejectsBadArguments) {
  const test::TempDir dir;
  const test::CommandResult r = test::run_dancenet("synth --out " + dir.path() + " --songs 2 --seconds 5 --seed 3");
  ASSERT_EQ(r.status, 0) << r;
  EXPECT_TRUE(fs::exists(dir.file("index.json")));
  EXPECT_TRUE(fs::exists(dir.file("music/synth_00001.wav")));
  EXPECT_TRUE(fs::exists(dir.file("motion/synth_00001.json")));
  EXPECT_NE(r.err.find("wrote 2 songs"), std::string::npos) << r;
  EXPECT_TRUE(test::fails_with_one_clear_line(test::run_dancenet("synth --out " + dir.path() + " --songs 0"),
                                              "dancenet: synth: --songs 0"));
}

}  // namespace
}  // namespace dancenet::synth
