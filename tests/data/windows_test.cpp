// Windows cover every beat, overlap as specified, and the split is deterministic by name.
#include "dancenet/data/windows.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

namespace dancenet::data {
namespace {

TEST(Windows, CoverEveryBeatWithTheTailFlushToTheEnd) {
  const WindowSpec spec{8, 4};
  const auto w = song_windows(3, 22, spec);
  // starts 0,4,8,12 (12+8 = 20 < 22 → continue), then 16 would end at 24 > 22: tail at 14.
  ASSERT_EQ(w.size(), 5u);
  EXPECT_EQ(w[0], (Window{3, 0, 8}));
  EXPECT_EQ(w[3], (Window{3, 12, 8}));
  EXPECT_EQ(w[4], (Window{3, 14, 8}));
  std::vector<int> covered(22, 0);
  for (const auto& x : w)
    for (int b = x.start; b < x.start + x.beats; ++b) covered[b]++;
  EXPECT_TRUE(std::all_of(covered.begin(), covered.end(), [](int c) { return c > 0; }));
}

TEST(Windows, ExactMultipleHasNoDuplicateTail) {
  const auto w = song_windows(0, 16, {8, 8});
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[1], (Window{0, 8, 8}));
}

TEST(Windows, ShortSongGivesOneShortWindowAndTooShortNone) {
  EXPECT_EQ(song_windows(1, 5, {8, 4}), (std::vector<Window>{{1, 0, 5}}));
  EXPECT_TRUE(song_windows(1, 1, {8, 4}).empty());
  EXPECT_TRUE(song_windows(1, 0, {8, 4}).empty());
}

TEST(Windows, RejectsBadSpecs) {
  EXPECT_THROW(song_windows(0, 10, {1, 1}), std::runtime_error);
  EXPECT_THROW(song_windows(0, 10, {8, 0}), std::runtime_error);
  EXPECT_THROW(song_windows(0, 10, {8, 9}), std::runtime_error);
}

TEST(Split, DeterministicIndependentOfOrderAndNeverEmpty) {
  std::vector<std::string> names;
  for (int i = 0; i < 40; ++i) names.push_back("song" + std::to_string(i));
  const auto a = split_by_song(names, 0.2);
  EXPECT_EQ(std::count(a.begin(), a.end(), true), 8);
  std::vector<std::string> reversed(names.rbegin(), names.rend());
  const auto b = split_by_song(reversed, 0.2);
  for (int i = 0; i < 40; ++i) EXPECT_EQ(a[i], b[39 - i]) << names[i];
  // Small datasets still get one test song, and never only test songs.
  const auto two = split_by_song({"x", "y"}, 0.01);
  EXPECT_EQ(std::count(two.begin(), two.end(), true), 1);
  const auto two_big = split_by_song({"x", "y"}, 0.9);
  EXPECT_EQ(std::count(two_big.begin(), two_big.end(), true), 1);
  EXPECT_EQ(split_by_song({"only"}, 0.5), std::vector<bool>{false});
  EXPECT_THROW(split_by_song(names, 1.0), std::runtime_error);
  EXPECT_THROW(split_by_song(names, -0.1), std::runtime_error);
}

TEST(Hash, KnownFnv1aValues) {
  EXPECT_EQ(fnv1a64("", 0), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a", 1), 0xaf63dc4c8601ec8cULL);
}

}  // namespace
}  // namespace dancenet::data
