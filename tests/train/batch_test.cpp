// Batches carry the right rows, standardised music, masks for padding and the start/key
// poses each stage needs; the data order is a per-epoch permutation fixed by the seed.
#include "dancenet/data/stats.hpp"
#include "dancenet/train/batch.hpp"
#include "dancenet/train/order.hpp"
#include "train/train_fixture.hpp"

#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace dancenet::train {
namespace {

using namespace dancenet::data;

TEST(WindowBatch, StageOneRowsMasksAndStartPoses) {
  const test::TempDir dir;
  const Cache cache = Cache::open(testing::fake_cache(dir.path()));
  const FeatureNorm norm = FeatureNorm::from_cache(cache);
  const std::vector<Window>& w = cache.windows();
  // Find a window mid-song and the short song's window.
  int mid = -1, shortw = -1;
  for (int i = 0; i < (int)w.size(); ++i) {
    if (w[i].start > 0 && mid < 0) mid = i;
    if (w[i].beats < 8) shortw = i;
  }
  ASSERT_GE(mid, 0);
  ASSERT_GE(shortw, 0);
  const std::vector<int> idx{mid, shortw};
  const WindowBatch b = make_batch(cache, norm, 1, w, idx);
  EXPECT_EQ(b.batch, 2);
  EXPECT_EQ(b.length, 8);
  EXPECT_EQ(b.in_dim, 52);
  EXPECT_EQ(b.out_dim, 7);
  const SongView s = cache.song(w[mid].song);
  for (int t = 0; t < 8; ++t) {
    EXPECT_EQ(b.mask[t], 1.0f);
    for (int k = 0; k < kPoseDim; k += 17)
      EXPECT_EQ(b.target[t * kPoseDim + k], s.key_poses[(w[mid].start + t) * kPoseDim + k]);
    for (int k = 0; k < kFeatureDim; k += 5) {
      const float raw = s.beat_features[(w[mid].start + t) * kFeatureDim + k];
      EXPECT_FLOAT_EQ(b.music[t * kFeatureDim + k], (raw - norm.beat.mean[k]) / norm.beat.std[k]);
    }
  }
  for (int k = 0; k < kPoseDim; ++k)
    ASSERT_EQ(b.start_pose[k], s.key_poses[(w[mid].start - 1) * kPoseDim + k]);  // right shift continues
  const SongView sh = cache.song(w[shortw].song);
  for (int t = 0; t < 8; ++t) EXPECT_EQ(b.mask[8 + t], t < sh.beats ? 1.0f : 0.0f);
  EXPECT_EQ(b.target[(8 + 7) * kPoseDim + 3], 0.0f);  // padding is zero
  for (int k = 0; k < kPoseDim; ++k) ASSERT_EQ(b.start_pose[kPoseDim + k], sh.start_pose[k]);  // window at beat 0
  EXPECT_NEAR(b.valid_fraction(), (8 + sh.beats) / 16.0, 1e-6);
}

TEST(WindowBatch, StageTwoIntervalsAndKeyPosesAtBothEnds) {
  const test::TempDir dir;
  const Cache cache = Cache::open(testing::fake_cache(dir.path()));
  const FeatureNorm norm = FeatureNorm::from_cache(cache);
  const std::vector<Window>& w = cache.windows();
  const std::vector<int> idx{1};
  const WindowBatch b = make_batch(cache, norm, 2, w, idx);
  EXPECT_EQ(b.length, 7);
  EXPECT_EQ(b.in_dim, 4 * 52);
  EXPECT_EQ(b.out_dim, 56);
  ASSERT_EQ(b.keyposes.size(), size_t(8 * kPoseDim));
  const SongView s = cache.song(w[1].song);
  for (int k = 0; k < 8 * kPoseDim; k += 13) EXPECT_EQ(b.keyposes[k], s.key_poses[w[1].start * kPoseDim + k]);
  for (int k = 0; k < 7 * kCurveDim; k += 101) EXPECT_EQ(b.target[k], s.curves[w[1].start * kCurveDim + k]);
  EXPECT_TRUE(b.start_pose.empty());
}

TEST(WindowBatch, SplitWindowsFollowTheSongSplit) {
  const test::TempDir dir;
  const Cache cache = Cache::open(testing::fake_cache(dir.path()));
  const auto train = split_windows(cache, Split::kTrain), test = split_windows(cache, Split::kTest);
  EXPECT_EQ(train.size() + test.size(), cache.windows().size());
  EXPECT_FALSE(test.empty());
  for (const auto& w : test) EXPECT_EQ(cache.song(w.song).split, Split::kTest);
}

TEST(DataOrder, EpochsArePermutationsAndBatchesWrap) {
  const DataOrder order(10, 4, 42, 1);
  const auto e0 = order.epoch_order(0), e1 = order.epoch_order(1);
  EXPECT_EQ(std::set<int>(e0.begin(), e0.end()).size(), 10u);
  EXPECT_NE(e0, e1);
  EXPECT_EQ(order.batch_at(0), (std::vector<int>{e0[0], e0[1], e0[2], e0[3]}));
  EXPECT_EQ(order.batch_at(2), (std::vector<int>{e0[8], e0[9], e1[0], e1[1]}));  // wraps into epoch 1
  EXPECT_EQ(DataOrder(10, 4, 42, 1).batch_at(7), order.batch_at(7));
  EXPECT_NE(DataOrder(10, 4, 43, 1).epoch_order(0), e0);
  EXPECT_NE(DataOrder(10, 4, 42, 2).epoch_order(0), e0);
  EXPECT_THROW(DataOrder(0, 4, 1, 1), std::runtime_error);
}

}  // namespace
}  // namespace dancenet::train
