// The sharded optimiser step (train/sharded_update.hpp) on three ranks run as threads of
// this process, with shared memory (one machine) and without (several), against one Adam
// step on the summed loss: the same weights, moments and losses, with the clip active,
// shards that split parameters, and a parameter no gradient reaches; and every rank
// skipping the step alike when one rank's loss is not finite. (Two real MPI ranks running
// the whole training step, both ways, are mpi_test.cpp.)
#include "dancenet/core/ops.hpp"
#include "dancenet/train/sharded_update.hpp"

#include <gtest/gtest.h>

#include <barrier>
#include <cmath>
#include <cstring>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace dancenet::train {
namespace {

using core::Tensor;

// N ranks as threads: each collective posts this rank's buffer, waits for every rank, reads
// the others' buffers, and waits again before any rank may write its own.
struct Hub {
  Hub(int n, bool can_share) : size(n), share(can_share), barrier(n), posted(size_t(n)) {}
  int size;
  bool share;  // whether the ranks can share memory, as on one machine
  std::barrier<> barrier;
  std::vector<const void*> posted;
  std::vector<std::vector<float>> memory;  // every block share() made (growing moves none of their buffers)
  std::vector<std::vector<float*>> allocations;
  std::mutex lock;
};

class ThreadRank final : public Ranks {
 public:
  ThreadRank(Hub& hub, int rank) : hub_(hub), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return hub_.size; }
  void sum(std::span<double> v) override { sum_of(v); }
  void sum_scatter(std::span<const float> values, std::span<float> shard, const Shards& shards) override {
    post(values.data());
    for (size_t i = 0; i < shard.size(); ++i) {
      float s = 0;
      for (const void* p : hub_.posted) s += static_cast<const float*>(p)[shards.first[rank_] + i];
      shard[i] = s;
    }
    hub_.barrier.arrive_and_wait();
  }
  void gather(std::span<float> values, const Shards& shards) override {
    std::vector<float> all(values.begin(), values.end());
    post(values.data());
    for (int k = 0; k < hub_.size; ++k)
      std::memcpy(all.data() + shards.first[k], static_cast<const float*>(hub_.posted[k]) + shards.first[k],
                  sizeof(float) * shards.count[k]);
    hub_.barrier.arrive_and_wait();
    std::copy(all.begin(), all.end(), values.begin());
  }
  void broadcast(std::string&) override {}
  std::vector<float*> share(size_t count) override {
    if (!hub_.share) return {};
    if (rank_ == 0) hub_.allocations.emplace_back(size_t(hub_.size));
    hub_.barrier.arrive_and_wait();
    {
      std::lock_guard<std::mutex> g(hub_.lock);
      hub_.memory.emplace_back(count);
      hub_.allocations.back()[size_t(rank_)] = count ? hub_.memory.back().data() : nullptr;
    }
    hub_.barrier.arrive_and_wait();
    std::vector<float*> blocks = hub_.allocations.back();
    hub_.barrier.arrive_and_wait();  // every rank has its copy before rank 0 may start another
    return blocks;
  }
  std::vector<float*> shared_blocks(const float* mine) const override {
    for (const auto& a : hub_.allocations)
      if (mine && a[size_t(rank_)] == mine) return a;
    return {};
  }
  void barrier() override { hub_.barrier.arrive_and_wait(); }

 private:
  void end_others(int) override {}
  void post(const void* p) {
    hub_.posted[rank_] = p;
    hub_.barrier.arrive_and_wait();
  }
  template <class T>
  void sum_of(std::span<T> v) {
    std::vector<T> total(v.size(), T(0));
    post(v.data());
    for (const void* p : hub_.posted)
      for (size_t i = 0; i < v.size(); ++i) total[i] += static_cast<const T*>(p)[i];
    hub_.barrier.arrive_and_wait();
    std::copy(total.begin(), total.end(), v.begin());
  }

  Hub& hub_;
  int rank_;
};

// A network of five parameters (packed: 96 values in three shards of 32 that split a and b).
// "unused" gets no gradient; "late" gets one from rank 0's data alone, though rank 2 owns
// its shard (as a layer that only some batches use would). Rank r's loss weights its own
// data; the ranks' losses sum to the whole batch's.
struct Net {
  core::ParameterStore store;
  Tensor a = store.add("a", Tensor::from_vector({0.5f, -1, 2, 0, 1, 3, -2, 0.25f, 1, 1, -1, 0.5f, 2, 2, -3, 1, 0, 0.75f,
                                                  -0.5f, 1},
                                                 {4, 5}));
  Tensor b = store.add("b", Tensor::from_vector({1, 2, 3, 4, -1, -2, 0.5f}, {7}));
  Tensor unused = store.add("unused", Tensor::from_vector({7, 8, 9, 10}, {4}));
  Tensor c = store.add("c", Tensor::from_vector({0.1f, 0.2f, 0.3f, -0.4f, 0.5f, 0.6f}, {2, 3}));
  Tensor late = store.add("late", Tensor::from_vector({1, -1, 2}, {3}));
  core::Adam adam{store, {0.05, 0.9, 0.999, 1e-8}};

  // Σ a·x_r + (r + 1)/10 · Σ b² + (r − 1) Σ c (+ Σ late² for rank 0), over the given ranks.
  Tensor loss(std::initializer_list<int> ranks) const {
    Tensor total;
    for (int r : ranks) {
      std::vector<float> x(20);
      for (int i = 0; i < 20; ++i) x[size_t(i)] = std::sin(float(i * 3 + r));
      Tensor l = core::add(core::add(core::sum_all(core::mul(a, Tensor::from_vector(x, {4, 5}))),
                                     core::mul_scalar(core::sum_all(core::mul(b, b)), float(r + 1) / 10)),
                           core::mul_scalar(core::sum_all(c), float(r - 1)));
      if (r == 0) l = core::add(l, core::sum_all(core::mul(late, late)));
      total = total.defined() ? core::add(total, l) : l;
    }
    return total;
  }
};

constexpr int kRanks = 3, kSteps = 4;
constexpr double kClip = 2.0;  // below every step's gradient norm here: the clip acts

// The ranks of `hub` as threads, rank r packing nets[r] and running body(rank, nets[r]).
// (The hub holds the shared memory the nets may be packed into.)
void run_ranks(Hub& hub, std::vector<Net>& nets, const std::function<void(ThreadRank&, Net&)>& body) {
  std::vector<std::thread> threads;
  for (int r = 0; r < hub.size; ++r)
    threads.emplace_back([&, r] {
      ThreadRank rank(hub, r);
      pack_for_ranks(rank, nets[size_t(r)].store);
      body(rank, nets[size_t(r)]);
    });
  for (auto& t : threads) t.join();
}

class ShardedUpdate : public testing::TestWithParam<bool> {};  // whether the ranks share memory

TEST_P(ShardedUpdate, ThreeRanksTakeTheStepOneProcessTakesOnTheWholeBatch) {
  Net whole;
  std::vector<double> whole_losses;
  for (int t = 0; t < kSteps; ++t) {
    whole.store.zero_grad();
    Tensor l = whole.loss({0, 1, 2});
    whole_losses.push_back(l.item());
    l.backward();
    ASSERT_GT(whole.adam.clip_grad_norm(kClip), kClip);
    whole.adam.step();
  }

  std::vector<std::vector<double>> losses(kRanks);
  Hub hub(kRanks, GetParam());
  std::vector<Net> nets(kRanks);
  run_ranks(hub, nets, [&](ThreadRank& rank, Net& n) {
    for (int t = 0; t < kSteps; ++t) {
      n.store.zero_grad();
      Tensor l = n.loss({rank.rank()});
      double mine[2] = {l.item(), 1.0};
      l.backward();
      EXPECT_TRUE(sharded_update(rank, n.store, n.adam, kClip, mine));
      EXPECT_EQ(mine[1], double(kRanks));  // the losses come back summed
      losses[size_t(rank.rank())].push_back(mine[0]);
    }
    gather_moments(rank, n.adam);
  });

  auto near = [](std::span<const float> got, std::span<const float> want, const char* what, int r) {
    ASSERT_EQ(got.size(), want.size());
    for (size_t i = 0; i < got.size(); ++i)
      EXPECT_NEAR(got[i], want[i], 1e-5 * (1 + std::abs(want[i]))) << what << " " << i << " on rank " << r;
  };
  for (int r = 0; r < kRanks; ++r) {
    Net& n = nets[size_t(r)];
    ASSERT_TRUE(n.store.packed());
    // Sharing memory, the ranks hold one copy of the weights; else each its own.
    if (r > 0) EXPECT_EQ(n.a.data() == nets[0].a.data(), GetParam()) << r;
    near(n.a.to_vector(), whole.a.to_vector(), "a", r);
    near(n.b.to_vector(), whole.b.to_vector(), "b", r);
    near(n.c.to_vector(), whole.c.to_vector(), "c", r);
    near(n.late.to_vector(), whole.late.to_vector(), "late", r);
    EXPECT_EQ(n.unused.to_vector(), (std::vector<float>{7, 8, 9, 10}));
    near(n.adam.exp_avg_values(), whole.adam.exp_avg_values(), "exp_avg", r);
    near(n.adam.exp_avg_sq_values(), whole.adam.exp_avg_sq_values(), "exp_avg_sq", r);
    EXPECT_EQ(n.adam.steps(), kSteps);
    for (int t = 0; t < kSteps; ++t) EXPECT_NEAR(losses[size_t(r)][size_t(t)], whole_losses[size_t(t)], 1e-5);
  }
}

TEST_P(ShardedUpdate, ANonFiniteLossOnOneRankSkipsTheStepOnEveryRank) {
  std::vector<int> took(kRanks, -1);
  Hub hub(kRanks, GetParam());
  std::vector<Net> nets(kRanks);
  run_ranks(hub, nets, [&](ThreadRank& rank, Net& n) {
    n.store.zero_grad();
    Tensor l = n.loss({rank.rank()});
    double mine = rank.rank() == 1 ? NAN : l.item();
    l.backward();
    took[size_t(rank.rank())] = sharded_update(rank, n.store, n.adam, kClip, std::span<double>(&mine, 1));
  });
  const Net fresh;
  for (int r = 0; r < kRanks; ++r) {
    EXPECT_EQ(took[size_t(r)], 0) << r;
    EXPECT_EQ(nets[size_t(r)].a.to_vector(), fresh.a.to_vector());
    EXPECT_EQ(nets[size_t(r)].adam.steps(), 0);
  }
}

INSTANTIATE_TEST_SUITE_P(, ShardedUpdate, testing::Bool(),
                         [](const testing::TestParamInfo<bool>& i) { return i.param ? "SharedMemory" : "Messages"; });

}  // namespace
}  // namespace dancenet::train
