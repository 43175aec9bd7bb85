// C = A·B for the decoder's per-joint products, whose output rows are only 32 or 64 floats
// wide (D per joint): a register-blocked kernel over the raw buffers, without packing.
//
// Eigen's GEMM packs both operands into panels before its micro-kernel runs; for a
// [512, 32]·[32, 32] product that packing and its 48×4 tiling (wider than the 32 output
// columns) left it at 65–90 GFLOP/s on this machine, where a plain kernel that keeps a
// block of C rows in registers and streams B's rows reaches 150–190 (microbenchmark,
// D = 32 and 64). Private to src/model.
#pragma once

namespace dancenet::model::kernels {

// C[m, n] = A[m, k]·B[k, n] (+ bias[n], then LeakyReLU(slope) when given), or
// C += A·B when accumulate. A's element (i, p) is a[i·a_row + p·a_col], so both A and Aᵀ
// of a row-major buffer are views; B and C are row-major with row strides ldb, ldc.
// Widths n of one to four SIMD packets (16–64 floats with AVX-512) run the register kernel;
// other widths go through Eigen, whose packed GEMM is the better choice for wide outputs.
struct SmallGemm {
  int m = 0, k = 0, n = 0;
  const float* a = nullptr;
  long a_row = 0, a_col = 1;
  const float* b = nullptr;
  long ldb = 0;
  float* c = nullptr;
  long ldc = 0;
  bool accumulate = false;
  const float* bias = nullptr;  // only without accumulate
  const float* slope = nullptr;  // LeakyReLU after the bias, only without accumulate
};
void small_gemm(const SmallGemm& g);

}  // namespace dancenet::model::kernels
