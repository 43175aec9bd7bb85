// Threading policy of core: OpenMP for large element-wise loops, Eigen's own OpenMP threads
// inside GEMM. Small loops stay serial: a parallel region's wake-up costs microseconds,
// more than a small op (the reference README measured threading overhead dominating small
// ops). Parallel loops only split independent outputs, so results are bit-for-bit the same
// for any thread count.
#pragma once

#include <cstdint>
#include <functional>

namespace dancenet::core {

// Element-wise loops with fewer elements than this run on the calling thread.
inline constexpr int64_t kParallelMinElements = 1 << 16;

// Sets the number of threads for OpenMP loops and Eigen's GEMM (>= 1).
void set_num_threads(int n);
int num_threads();

// Runs body(i) for every i in [0, n) on the OpenMP threads, one index at a time to whichever
// thread is free (songs, files: independent items of uneven cost). When calls throw, the
// exception of the lowest index is rethrown on the calling thread once the running calls end,
// the one a serial loop would meet first: the items before it all run, those after it that
// have not started are skipped. Code inside that touches shared state guards it itself with a
// std::mutex (an exception thrown inside an OpenMP critical section would leave it locked and
// hang the other threads). Ops inside run on their own thread (nested regions are serial).
void parallel_for_each(int n, const std::function<void(int)>& body);

}  // namespace dancenet::core
