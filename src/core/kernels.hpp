// Small building blocks shared by the op implementations: Eigen maps of raw buffers and a
// size-gated OpenMP loop. Private to src/core.
#pragma once

#include "dancenet/core/threads.hpp"

#include <Eigen/Core>

#include <cstdint>

namespace dancenet::core {

using RowMat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using MatMap = Eigen::Map<RowMat>;
using CMatMap = Eigen::Map<const RowMat>;
using VecMap = Eigen::Map<Eigen::VectorXf>;
using CVecMap = Eigen::Map<const Eigen::VectorXf>;

// fn(i) for i in [0, n): in parallel when n * cost_per_item reaches kParallelMinElements.
// Each i must write only its own outputs, so the result does not depend on the threads.
template <class Fn>
inline void parallel_for(int64_t n, int64_t cost_per_item, Fn&& fn) {
  if (n > 1 && n * cost_per_item >= kParallelMinElements) {
#pragma omp parallel for schedule(static)
    for (int64_t i = 0; i < n; ++i) fn(i);
  } else {
    for (int64_t i = 0; i < n; ++i) fn(i);
  }
}

// fn(begin, end) over [0, n) split into fixed-size chunks (for vectorisable element loops).
template <class Fn>
inline void parallel_chunks(int64_t n, Fn&& fn) {
  constexpr int64_t kChunk = 1 << 14;
  const int64_t chunks = (n + kChunk - 1) / kChunk;
  parallel_for(chunks, kChunk, [&](int64_t c) { fn(c * kChunk, std::min(n, (c + 1) * kChunk)); });
}

}  // namespace dancenet::core
