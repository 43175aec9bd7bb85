// The pieces of data parallelism that need no second process (train/ranks.hpp): how a
// global batch and an array of values are split over the ranks, and what one rank's
// collectives do. The sharded step is sharded_update_test.cpp; the runs over MPI are
// mpi_test.cpp.
#include "dancenet/train/ranks.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace dancenet::train {
namespace {

TEST(Ranks, RowSlicesCoverTheBatchContiguouslyAndEvenly) {
  for (int total : {2, 3, 7, 8, 64})
    for (int ranks : {1, 2, 3, 5}) {
      if (total < ranks) continue;
      int next = 0;
      for (int r = 0; r < ranks; ++r) {
        const RowSlice s = row_slice(total, r, ranks);
        EXPECT_EQ(s.first, next);
        EXPECT_EQ(s.total, total);
        EXPECT_GE(s.count, total / ranks);
        EXPECT_LE(s.count, total / ranks + 1);
        next += s.count;
      }
      EXPECT_EQ(next, total) << total << " rows over " << ranks;
    }
  EXPECT_THROW(row_slice(1, 0, 2), AllRanksError);
}

TEST(Ranks, OneRankLeavesValuesAsTheyAre) {
  SingleRank one;
  std::vector<double> f{1.5, -2.0};
  std::string s = "abc";
  one.sum(f);
  one.broadcast(s);
  EXPECT_EQ(f, (std::vector<double>{1.5, -2.0}));
  EXPECT_EQ(s, "abc");
  EXPECT_EQ(world_ranks().size(), 1);  // no launcher started this test
}

TEST(Ranks, ShardsCoverTheValuesContiguouslyAndEvenly) {
  for (int64_t total : {0, 1, 5, 1000, 2080001})
    for (int ranks : {1, 2, 3, 7}) {
      const Shards s = shards_of(total, ranks);
      ASSERT_EQ(s.first.size(), size_t(ranks));
      int64_t next = 0;
      for (int r = 0; r < ranks; ++r) {
        EXPECT_EQ(s.first[r], next);
        EXPECT_GE(s.count[r], total / ranks);
        EXPECT_LE(s.count[r], total / ranks + 1);
        next += s.count[r];
      }
      EXPECT_EQ(next, total) << total << " values over " << ranks;
    }
  EXPECT_THROW(shards_of(int64_t(1) << 31, 2), AllRanksError);
}

TEST(Ranks, OneRanksScatteredSumIsItsOwnValues) {
  SingleRank one;
  const std::vector<float> v{1, 2, 3};
  std::vector<float> shard(3);
  one.sum_scatter(v, shard, shards_of(3, 1));
  EXPECT_EQ(shard, v);
}

}  // namespace
}  // namespace dancenet::train
