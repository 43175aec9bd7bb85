// The cache round-trips every array exactly, and truncated, corrupt or foreign files are
// reported with the file's name instead of being read out of bounds.
#include "dancenet/data/cache.hpp"
#include "dancenet/data/stats.hpp"
#include "data/fake_song.hpp"

#include "common/files.hpp"
#include "common/mutation_fuzz.hpp"
#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace dancenet::data {
namespace {

namespace fs = std::filesystem;
using testing::fake_song;
using test::read_bytes;
using test::write_bytes;

CacheContents fake_contents() {
  CacheContents c;
  c.window_spec = {8, 4};
  for (int i = 0; i < 3; ++i) {
    c.songs.push_back(fake_song(i, 10 + 5 * i));
    c.splits.push_back(i == 1 ? Split::kTest : Split::kTrain);
    for (const Window& w : song_windows(i, c.songs.back().num_beats(), c.window_spec)) c.windows.push_back(w);
  }
  c.songs[2].true_beats.clear();
  StatsAccumulator b(kFeatureDim), iv(4 * kFeatureDim), p(kPoseDim), cu(kCurveDim);
  for (const auto& s : c.songs) {
    b.add(s.beat_features.data(), s.num_beats());
    iv.add(s.interval_features.data(), s.num_beats() - 1);
    p.add(s.key_poses.data(), s.num_beats());
    cu.add(s.curves.data(), s.num_beats() - 1);
  }
  c.beat_stats = b.finish();
  c.interval_stats = iv.finish();
  c.pose_stats = p.finish();
  c.curve_stats = cu.finish();
  c.summary = {{"pairs", 4}, {"skipped", 1}};
  return c;
}

TEST(Cache, RoundTripsEveryArrayExactly) {
  const test::TempDir dir;
  const CacheContents c = fake_contents();
  const std::string path = dir.file("round.cache");
  write_cache(path, c);
  const Cache cache = Cache::open(path);
  ASSERT_EQ(cache.num_songs(), 3);
  EXPECT_EQ(cache.subwindows(), 4);
  EXPECT_EQ(cache.windows(), c.windows);
  EXPECT_EQ(cache.window_spec().beats, 8);
  EXPECT_EQ(cache.window_spec().hop, 4);
  EXPECT_EQ(cache.summary().at("skipped"), 1);
  for (int i = 0; i < 3; ++i) {
    const SongData d = cache.song_data(i);
    const SongData& s = c.songs[i];
    EXPECT_EQ(d.name, s.name);
    EXPECT_EQ(d.style, s.style);
    EXPECT_EQ(d.music, s.music);
    EXPECT_EQ(d.beats, s.beats);
    EXPECT_EQ(d.true_beats, s.true_beats);
    EXPECT_EQ(d.beat_features, s.beat_features);
    EXPECT_EQ(d.key_poses, s.key_poses);
    EXPECT_EQ(d.interval_features, s.interval_features);
    EXPECT_EQ(d.curves, s.curves);
    EXPECT_EQ(d.start_pose, s.start_pose);
    EXPECT_EQ(cache.song(i).split, c.splits[i]);
    EXPECT_EQ(cache.song(i).intervals, s.num_beats() - 1);
  }
  EXPECT_EQ(cache.stats("curves").mean, c.curve_stats.mean);
  EXPECT_EQ(cache.stats("beat_features").std, c.beat_stats.std);
  EXPECT_THROW(cache.song(3), std::runtime_error);
}

TEST(Cache, PartFileWithoutStatsSaysSo) {
  const test::TempDir dir;
  CacheContents c;
  c.songs.push_back(fake_song(0, 5));
  c.splits.push_back(Split::kTrain);
  const std::string path = dir.file("part.cache");
  write_cache(path, c);
  const Cache cache = Cache::open(path);
  EXPECT_EQ(cache.song_data(0).curves, c.songs[0].curves);
  EXPECT_THROW(cache.stats("key_poses"), std::runtime_error);
}

TEST(Cache, WriterRejectsInconsistentSongs) {
  const test::TempDir dir;
  CacheContents c = fake_contents();
  c.songs[1].curves.pop_back();
  EXPECT_THROW(write_cache(dir.file("bad.cache"), c), std::runtime_error);
  c = fake_contents();
  c.songs[0].beats[3] = c.songs[0].beats[2];
  EXPECT_THROW(write_cache(dir.file("bad.cache"), c), std::runtime_error);
  c = fake_contents();
  c.windows.push_back({0, 5, 8});  // beyond song 0's 10 beats
  EXPECT_THROW(write_cache(dir.file("bad.cache"), c), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir.file("bad.cache")));  // nothing half-written
}

// Cache::open refuses the file with one line that names it and says `problem`.
::testing::AssertionResult refused(const std::string& path, const std::string& problem) {
  return test::throws_one_clear_line([&] { Cache::open(path); }, path, problem);
}

TEST(Cache, ReportsMissingEmptyTruncatedForeignAndCorruptFiles) {
  const test::TempDir dir;
  const std::string good = dir.file("good.cache"), bad = dir.file("broken.cache");
  write_cache(good, fake_contents());
  const std::string bytes = read_bytes(good);
  EXPECT_TRUE(refused(dir.file("absent.cache"), "cannot open"));
  write_bytes(bad, "");
  EXPECT_TRUE(refused(bad, "too short"));
  write_bytes(bad, bytes.substr(0, bytes.size() - 100));
  EXPECT_TRUE(refused(bad, "truncated"));
  std::string foreign = bytes;
  foreign.replace(0, 4, "RIFF");
  write_bytes(bad, foreign);
  EXPECT_TRUE(refused(bad, "bad magic"));
  std::string v = bytes;
  v[8] = 9;
  write_bytes(bad, v);
  EXPECT_TRUE(refused(bad, "version 9"));
  std::string flipped = bytes;
  flipped[bytes.size() - 7] ^= 0x10;
  write_bytes(bad, flipped);
  EXPECT_TRUE(refused(bad, "checksum"));
  std::string header = bytes;
  header[45] = '#';
  write_bytes(bad, header);
  EXPECT_TRUE(refused(bad, "corrupt cache header"));
}

TEST(Cache, RandomMutationsNeverCrash) {
  const test::TempDir dir;
  const std::string good = dir.file("fuzz_src.cache");
  write_cache(good, fake_contents());
  const std::string bytes = read_bytes(good);
  test::Mutations m;
  m.seed = 7;
  m.files = 300;
  m.alphabet = "0123456789";
  // The data section is checksummed, so mutate where the parser works: the prelude and header.
  m.region = 40 + *reinterpret_cast<const uint64_t*>(bytes.data() + 16);
  const test::FuzzOutcome outcome = test::fuzz_mutations(bytes, dir.file("fuzz.cache"), m, [](const std::string& p) {
    const Cache c = Cache::open(p);
    // Whatever opened must be readable in full without leaving the mapping.
    for (int s = 0; s < c.num_songs(); ++s) EXPECT_GE(c.song_data(s).num_beats(), 2);
  });
  EXPECT_GT(outcome.rejected, 0);
}

}  // namespace
}  // namespace dancenet::data
