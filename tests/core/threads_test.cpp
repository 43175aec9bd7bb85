// Results do not depend on the thread count: bit-for-bit for element-wise ops, reductions,
// softmax, bmm and the RNG; within 1e-6 for one large GEMM (Eigen picks its blocking by
// thread count).
#include "dancenet/core/ops.hpp"
#include "dancenet/core/rng.hpp"
#include "dancenet/core/threads.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <cmath>
#include <cstring>
#include <functional>

namespace dancenet::core {
namespace {

// Runs `work` (returns the tensors to compare) with 1 and then 2 threads.
std::pair<std::vector<Tensor>, std::vector<Tensor>> with_1_and_2_threads(
    const std::function<std::vector<Tensor>()>& work) {
  const int before = num_threads();
  set_num_threads(1);
  auto one = work();
  set_num_threads(2);
  auto two = work();
  set_num_threads(before);
  return {one, two};
}

std::vector<Tensor> big_graph() {
  Rng rng(11);
  // Sizes above kParallelMinElements, so the OpenMP paths really run.
  Tensor x = rng.normal({8, 64, 256}).requires_grad_();
  Tensor gamma = rng.normal({256}).requires_grad_(), beta = rng.normal({256}).requires_grad_();
  Tensor w = rng.normal({8, 64, 256}, 0, 0.05f).requires_grad_();
  Tensor jb = rng.normal({8, 64}).requires_grad_();
  Tensor h = gelu(add(mul(x, gamma), beta));                // trailing-broadcast operands
  Tensor j = add(bmm(h, w, true), jb.reshape({8, 1, 64}));  // [8, 64, 64]
  Tensor s = softmax(bmm(j, j, true));  // [8, 64, 64]
  Tensor loss = add(mean_all(mul(tanh(h), sigmoid(h))), sum_all(mul(s, j)));
  loss = add(loss, mean_all(sum(exp(mul_scalar(h, 0.1f)), 1)));
  Rng drop(3);
  loss = add(loss, mean_all(dropout(h, 0.2f, drop)));
  loss.backward();
  return {loss,
          h.detach(),
          s.detach(),
          x.grad(),
          gamma.grad(),
          beta.grad(),
          w.grad(),
          jb.grad(),
          rng.uniform({1 << 17}),
          rng.normal({1 << 17})};
}

TEST(Threads, BitIdenticalForOneAndTwoThreads) {
  auto [one, two] = with_1_and_2_threads(big_graph);
  for (size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one[i].numel(), two[i].numel());
    EXPECT_EQ(std::memcmp(one[i].data(), two[i].data(), sizeof(float) * one[i].numel()), 0) << "tensor " << i;
  }
}

TEST(Threads, LargeGemmAgreesWithin1e6) {
  auto [one, two] = with_1_and_2_threads([] {
    Rng rng(12);
    Tensor a = rng.uniform({512, 256}, -1, 1), b = rng.uniform({1024, 256}, -1, 1);
    return std::vector<Tensor>{matmul(a, b, true)};
  });
  double worst = 0;
  for (int64_t i = 0; i < one[0].numel(); ++i)
    worst = std::max(worst, std::abs(double(one[0].data()[i]) - two[0].data()[i]) /
                                std::max(1.0, std::abs(double(one[0].data()[i]))));
  EXPECT_LT(worst, 1e-6);
}

TEST(Threads, RngIsCounterBased) {
  // The same numbers whether drawn in one fill or element by element.
  Rng a(42), b(42);
  Tensor t = a.normal({1000});
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(b.normal(), t.data()[i]);
  EXPECT_EQ(a.counter(), 1000u);
  Rng c(43);
  EXPECT_NE(c.normal(), Rng(42).normal());
  EXPECT_THROW(set_num_threads(0), std::invalid_argument);
}

// parallel_for_each runs every index once on several threads; the lowest index's error is
// rethrown on the caller and the later indices not yet started are skipped.
TEST(Threads, ParallelForEachRunsEveryIndexAndRethrowsTheFirstError) {
  const int before = num_threads();
  set_num_threads(3);
  std::vector<int> seen(200, 0), thread_of(200, -1);
  parallel_for_each(200, [&](int i) {
    ++seen[i];
    thread_of[i] = omp_get_thread_num();
    std::this_thread::sleep_for(std::chrono::microseconds(200));  // so that every thread gets items
  });
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), 200);
  EXPECT_GT(*std::max_element(thread_of.begin(), thread_of.end()), 0);  // more than one thread ran
  // Item 0 fails at once; the others take 5 ms each, so most are never started.
  std::atomic<int> ran{0};
  EXPECT_THROW(parallel_for_each(100,
                                 [&](int i) {
                                   ++ran;
                                   if (i == 0) throw std::invalid_argument("item 0 is bad");
                                   std::this_thread::sleep_for(std::chrono::milliseconds(5));
                                 }),
               std::invalid_argument);
  EXPECT_LT(ran.load(), 50);
  // Of several failures, the lowest index's, whichever thread fails first: item 7 fails at
  // once, item 2 only after 20 ms.
  try {
    parallel_for_each(12, [](int i) {
      if (i == 2) std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (i == 2 || i == 7) throw std::runtime_error("item " + std::to_string(i));
    });
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "item 2");
  }
  // Every item before the failing one runs, though it fails first: a serial loop's work.
  std::vector<int> done(40, 0);
  EXPECT_THROW(parallel_for_each(40,
                                 [&](int i) {
                                   if (i == 5) throw std::runtime_error("item 5");
                                   std::this_thread::sleep_for(std::chrono::milliseconds(2));
                                   done[i] = 1;
                                 }),
               std::runtime_error);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(done[i], 1) << i;
  parallel_for_each(0, [](int) { FAIL() << "no items, no calls"; });
  set_num_threads(before);
}

}  // namespace
}  // namespace dancenet::core
