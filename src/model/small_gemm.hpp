// C = A·B (+ bias, LeakyReLU) over raw row-major buffers: the model's linear layers and
// per-joint products. A register-blocked kernel without packing.
//
// Eigen's GEMM packs both operands into panels before its micro-kernel runs; for the
// decoder's [512, D]·[D, D] per-joint products (D = 32, 64) that packing and its 48×4
// tiling left it at 65–120 GFLOP/s on this machine, and at 95–115 on the encoder's and
// discriminator's [512…1024, 128…512] layers. A kernel that keeps a block of C rows (up to
// four SIMD packets wide) in registers and streams B's rows reaches 160–190 on both
// (microbenchmarks, 24 joints' worth of buffers). Private to src/model.
#pragma once

namespace dancenet::model::kernels {

// C[m, n] = A[m, k]·B[k, n] (+ bias[n], then LeakyReLU(slope) when given), or
// C += A·B when accumulate. A's element (i, p) is a[i·a_row + p·a_col], so both A and Aᵀ
// of a row-major buffer are views; B and C are row-major with row strides ldb, ldc.
// Columns run in chunks of up to four SIMD packets (64 floats with AVX-512); the last
// n mod packet columns go through Eigen.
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
