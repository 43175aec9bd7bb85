// Every differentiable op of core, in one place.
//
// DANCENET_CORE_OPS below is the list (ggml style): one line per op with its graph name and
// the file holding its forward and backward side by side. Tests iterate over it to make
// sure every op has a finite-difference case (tests/core/gradcheck_ops_test.cpp), so an op
// added here without a gradient test fails the suite. The declarations follow, grouped as
// the list is; shapes are in the comments. All ops allocate a new output (no in-place ops)
// and record themselves when grad is on (autograd.hpp).
//
// Broadcasting (binary element-wise ops, softmax masks): numpy rules over up to 4 dims —
// shapes are aligned at the last dim, and a dim of size 1 (or a missing leading dim)
// stretches. The common case is a trailing-shape operand, e.g. [B, L, D] + [D].
#pragma once

#include "dancenet/core/tensor.hpp"

#include <cstdint>
#include <vector>

namespace dancenet::core {

// X(c_name, "graph name", source file)
#define DANCENET_CORE_OPS(X)                       \
  X(reshape, "reshape", tensor.cpp)                \
  X(slice, "slice", tensor.cpp)                    \
  X(add, "add", ops_elementwise.cpp)               \
  X(sub, "sub", ops_elementwise.cpp)               \
  X(mul, "mul", ops_elementwise.cpp)               \
  X(div, "div", ops_elementwise.cpp)               \
  X(add_scalar, "add_scalar", ops_elementwise.cpp) \
  X(mul_scalar, "mul_scalar", ops_elementwise.cpp) \
  X(pow_scalar, "pow_scalar", ops_elementwise.cpp) \
  X(exp, "exp", ops_elementwise.cpp)               \
  X(log, "log", ops_elementwise.cpp)               \
  X(tanh, "tanh", ops_elementwise.cpp)             \
  X(sigmoid, "sigmoid", ops_elementwise.cpp)       \
  X(relu, "relu", ops_elementwise.cpp)             \
  X(leaky_relu, "leaky_relu", ops_elementwise.cpp) \
  X(gelu, "gelu", ops_elementwise.cpp)             \
  X(matmul, "matmul", ops_matmul.cpp)              \
  X(bmm, "bmm", ops_matmul.cpp)                    \
  X(sum, "sum", ops_reduce.cpp)                    \
  X(mean, "mean", ops_reduce.cpp)                  \
  X(sum_all, "sum_all", ops_reduce.cpp)            \
  X(mean_all, "mean_all", ops_reduce.cpp)

// ---- element-wise, with broadcasting ---------------------------------------------------
Tensor add(const Tensor& a, const Tensor& b);  // broadcast(a, b) → out
Tensor sub(const Tensor& a, const Tensor& b);
Tensor mul(const Tensor& a, const Tensor& b);
Tensor div(const Tensor& a, const Tensor& b);
// ---- scalar ops: any shape → same shape ------------------------------------------------
Tensor add_scalar(const Tensor& a, float s);  // a + s
Tensor mul_scalar(const Tensor& a, float s);  // a * s
Tensor pow_scalar(const Tensor& a, float p);  // a ^ p (a > 0 unless p is a whole number)
// ---- unary: any shape → same shape -----------------------------------------------------
Tensor exp(const Tensor& a);
Tensor log(const Tensor& a);
Tensor tanh(const Tensor& a);
Tensor sigmoid(const Tensor& a);
Tensor relu(const Tensor& a);
Tensor leaky_relu(const Tensor& a, float slope = 0.2f);  // x > 0 ? x : slope * x
Tensor gelu(const Tensor& a);                          // x Φ(x), exact (erf) as torch's default

// ---- matrix products (Eigen GEMM on the raw buffers) -----------------------------------
// [..., M, K] × [K, N] → [..., M, N]: the leading dims of `a` are flattened into M.
// With transpose_b, b is [N, K] (a Linear weight): a × bᵀ.
Tensor matmul(const Tensor& a, const Tensor& b, bool transpose_b = false);
// Batched: [B, M, K] × [B, K, N] → [B, M, N] (or b [B, N, K] with transpose_b).
Tensor bmm(const Tensor& a, const Tensor& b, bool transpose_b = false);

// ---- reductions ------------------------------------------------------------------------
// Over one axis: [.., n, ..] → [.., ..] (or [.., 1, ..] with keepdim).
Tensor sum(const Tensor& a, int axis, bool keepdim = false);
Tensor mean(const Tensor& a, int axis, bool keepdim = false);
// Over everything → shape {}.
Tensor sum_all(const Tensor& a);
Tensor mean_all(const Tensor& a);

// ---- operators, for readable formulas --------------------------------------------------
inline Tensor operator+(const Tensor& a, const Tensor& b) { return add(a, b); }
inline Tensor operator-(const Tensor& a, const Tensor& b) { return sub(a, b); }
inline Tensor operator*(const Tensor& a, const Tensor& b) { return mul(a, b); }
inline Tensor operator/(const Tensor& a, const Tensor& b) { return div(a, b); }
inline Tensor operator+(const Tensor& a, float s) { return add_scalar(a, s); }
inline Tensor operator-(const Tensor& a, float s) { return add_scalar(a, -s); }
inline Tensor operator*(const Tensor& a, float s) { return mul_scalar(a, s); }
inline Tensor operator*(float s, const Tensor& a) { return mul_scalar(a, s); }
inline Tensor operator/(const Tensor& a, float s) { return mul_scalar(a, 1.0f / s); }
inline Tensor operator-(const Tensor& a) { return mul_scalar(a, -1.0f); }

}  // namespace dancenet::core
