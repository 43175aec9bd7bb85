// Threading policy of core: OpenMP for large element-wise loops, Eigen's own OpenMP threads
// inside GEMM. Small loops stay serial: a parallel region's wake-up costs microseconds,
// more than a small op (the reference README measured threading overhead dominating small
// ops). Parallel loops only split independent outputs, so results are bit-for-bit the same
// for any thread count.
#pragma once

#include <cstdint>

namespace dancenet::core {

// Element-wise loops with fewer elements than this run on the calling thread.
inline constexpr int64_t kParallelMinElements = 1 << 16;

// Sets the number of threads for OpenMP loops and Eigen's GEMM (>= 1).
void set_num_threads(int n);
int num_threads();

}  // namespace dancenet::core
