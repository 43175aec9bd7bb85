// Every differentiable op of core, in one place.
//
// DANCENET_CORE_OPS below is the list (ggml style): one line per op with its graph name and
// the file holding its forward and backward side by side. Tests iterate over it to make
// sure every op has a finite-difference case (tests/core/gradcheck_ops_test.cpp), so an op
// added here without a gradient test fails the suite. The declarations follow, grouped as
// the list is; shapes are in the comments. All ops allocate a new output (no in-place ops)
// and record themselves when grad is on (autograd.hpp).
//
// The network's layer ops (linear with optional fused LeakyReLU, joint_linear, layer_norm
// with shared or per-joint γ/β) and its losses (bce_with_logits against a constant label,
// masked mse) are the model's fused ops, listed in DANCENET_MODEL_OPS
// (dancenet/model/ops.hpp): every op name exists in one of the two lists only. Scalars are
// shape {} in both (PyTorch's convention).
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
  X(transpose, "transpose", ops_shape.cpp)         \
  X(concat, "concat", ops_shape.cpp)               \
  X(narrow, "narrow", ops_shape.cpp)               \
  X(index_select, "index_select", ops_shape.cpp)   \
  X(sum, "sum", ops_reduce.cpp)                    \
  X(mean, "mean", ops_reduce.cpp)                  \
  X(sum_all, "sum_all", ops_reduce.cpp)            \
  X(mean_all, "mean_all", ops_reduce.cpp)          \
  X(softmax, "softmax", ops_nn.cpp)                \
  X(log_softmax, "log_softmax", ops_nn.cpp)        \
  X(dropout, "dropout", ops_nn.cpp)                \
  X(mse_loss, "mse_loss", ops_loss.cpp)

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
Tensor gelu(const Tensor& a);                            // x Φ(x), exact (erf) as torch's default

// ---- matrix products (Eigen GEMM on the raw buffers) -----------------------------------
// [..., M, K] × [K, N] → [..., M, N]: the leading dims of `a` are flattened into M.
// With transpose_b, b is [N, K] (a Linear weight): a × bᵀ.
Tensor matmul(const Tensor& a, const Tensor& b, bool transpose_b = false);
// Batched: [B, M, K] × [B, K, N] → [B, M, N] (or b [B, N, K] with transpose_b).
Tensor bmm(const Tensor& a, const Tensor& b, bool transpose_b = false);

// ---- moving values ---------------------------------------------------------------------
// Swap two axes: [.., a, .., b, ..] → [.., b, .., a, ..] (a copy; any two of up to 4 axes).
Tensor transpose(const Tensor& x, int axis0, int axis1);
// Join along `axis`; all other dims must match: [.., n_k, ..] → [.., Σ n_k, ..].
Tensor concat(const std::vector<Tensor>& parts, int axis);
// Indices [start, start + length) of `axis` (a copy; see Tensor::slice for a view on axis 0).
Tensor narrow(const Tensor& x, int axis, int64_t start, int64_t length);
// Cut `axis` into consecutive pieces of the given sizes (they must add up to the dim).
std::vector<Tensor> split(const Tensor& x, const std::vector<int64_t>& sizes, int axis);
// Gather whole slices: out[.., k, ..] = x[.., indices[k], ..]; repeated indices allowed.
Tensor index_select(const Tensor& x, int axis, const std::vector<int64_t>& indices);

// ---- reductions ------------------------------------------------------------------------
// Over one axis: [.., n, ..] → [.., ..] (or [.., 1, ..] with keepdim).
Tensor sum(const Tensor& a, int axis, bool keepdim = false);
Tensor mean(const Tensor& a, int axis, bool keepdim = false);
// Over everything → shape {}.
Tensor sum_all(const Tensor& a);
Tensor mean_all(const Tensor& a);

// ---- fused softmax, dropout -------------------------------------------------------------
// Over the last axis: [..., D] → [..., D]. `mask` (optional, no grad) is added to x before
// normalising and broadcasts to x with the same last dim, e.g. [L, L] for [B, H, L, L];
// use -inf (or a large negative number) to exclude entries. A row that is entirely -inf
// gives zeros (softmax) / -inf (log_softmax), never NaN.
Tensor softmax(const Tensor& x, const Tensor& mask = Tensor());
Tensor log_softmax(const Tensor& x, const Tensor& mask = Tensor());
class Rng;
// Inverted dropout with probability p in [0, 1), mask drawn from `rng` (deterministic for a
// seed). Returns x itself when !training or p == 0.
Tensor dropout(const Tensor& x, float p, Rng& rng, bool training = true);

// ---- losses (mean over all elements → shape {}) ----------------------------------------
Tensor mse_loss(const Tensor& prediction, const Tensor& target);  // same shapes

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
