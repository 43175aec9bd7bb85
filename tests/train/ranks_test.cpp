// The pieces of data parallelism that need no second process (train/ranks.hpp): how a
// global batch is split over the ranks, and how gradients are packed into buckets, summed
// and unpacked (with a stand-in for the other ranks). The runs over MPI are mpi_test.cpp.
#include "dancenet/core/ops.hpp"
#include "dancenet/train/ranks.hpp"

#include <gtest/gtest.h>

#include <numeric>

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
  std::vector<float> f{1.5f, -2.0f};
  std::string s = "abc";
  one.sum(f);
  one.broadcast(s);
  EXPECT_EQ(f, (std::vector<float>{1.5f, -2.0f}));
  EXPECT_EQ(s, "abc");
  EXPECT_EQ(world_ranks().size(), 1);  // no launcher started this test
}

// Three ranks of which the other two hold copies of this one's values: a sum triples every
// value. Records the length of every call.
class MirrorRanks final : public Ranks {
 public:
  std::vector<size_t> calls;
  int rank() const override { return 0; }
  int size() const override { return 3; }
  void sum(std::span<float> v) override {
    calls.push_back(v.size());
    for (float& x : v) x += 2 * x;
  }
  void sum(std::span<double> v) override {
    for (double& x : v) x += 2 * x;
  }
  void broadcast(std::string&) override {}

 private:
  void end_others(int) override {}
};

TEST(Ranks, GradientsAreSummedInBucketsWithTheExtrasAppended) {
  core::ParameterStore ps;
  // 1.2 M gradient values: two buckets; the middle tensor straddles them; "unused" gets no gradient.
  const core::Tensor a = ps.add("a", core::Tensor::full({1000, 700}, 1.0f));
  const core::Tensor b = ps.add("b", core::Tensor::full({500, 1000}, 1.0f));
  const core::Tensor unused = ps.add("unused", core::Tensor::full({3}, 1.0f));
  core::sum_all(core::add(core::sum_all(core::mul_scalar(a, 2.0f)), core::sum_all(core::mul_scalar(b, -1.0f))))
      .backward();
  ASSERT_FALSE(unused.grad().defined());
  MirrorRanks ranks;
  std::vector<float> extra{0.25f, 4.0f};
  sum_gradients(ranks, ps, extra);
  const size_t total = 700000 + 500000 + extra.size();
  ASSERT_EQ(ranks.calls.size(), (total + kBucketFloats - 1) / kBucketFloats);
  EXPECT_EQ(std::accumulate(ranks.calls.begin(), ranks.calls.end(), size_t(0)), total);
  for (size_t n : ranks.calls) EXPECT_LE(n, kBucketFloats);
  for (int64_t i = 0; i < a.numel(); ++i) ASSERT_EQ(a.grad().data()[i], 6.0f) << i;
  for (int64_t i = 0; i < b.numel(); ++i) ASSERT_EQ(b.grad().data()[i], -3.0f) << i;
  EXPECT_FALSE(unused.grad().defined());
  EXPECT_EQ(extra, (std::vector<float>{0.75f, 12.0f}));
}

}  // namespace
}  // namespace dancenet::train
