// The model's differentiable ops on core tensors: each runs one fused kernel of
// kernels.hpp forward and records its hand-written backward with core::record. Shapes use
// the decoder's joint-major layout [J, N, D] (N = B·L, row n = b·L + t) where noted.
//
// These are the network's layer ops: linear (optional fused LeakyReLU), joint_linear and
// layer_norm exist here only, not in core (core/ops.hpp has the general tensor ops), and
// every name below is in one of the two op lists only. Losses are scalars of shape {}, as
// core's reductions and PyTorch's.
//
// `lengths` (where taken) are the valid steps of each of the B sequences of a padded
// batch; an empty vector means every sequence is full length. Padding convention: padded
// positions are computed but never read by a valid one (attention masks the padded keys,
// everything else is per position), and losses/means skip them.
#pragma once

#include "dancenet/core/autograd.hpp"
#include "dancenet/core/tensor.hpp"
#include "dancenet/model/kernels.hpp"

#include <optional>
#include <vector>

namespace dancenet::model::ops {

using core::Tensor;

// Every differentiable op of the model, in one place (as core's DANCENET_CORE_OPS): one line
// per graph node with the C++ function that records it and the file holding its forward and
// backward kernels. tests/model/ops_test.cpp checks every entry against finite differences
// and fails when an entry has no case, so an op added here without a gradient test fails
// the suite.
// X(c_name, "graph name", kernel file)
#define DANCENET_MODEL_OPS(X)                               \
  X(joint_linear, "joint_linear", joint_linear.cpp)         \
  X(linear, "linear", joint_linear.cpp)                     \
  X(linear, "linear_act", joint_linear.cpp)                 \
  X(layer_norm, "layer_norm", layer_norm.cpp)               \
  X(lla, "lla", lla.cpp)                                    \
  X(fkik_block, "fkik_block", fkik.cpp)                     \
  X(mha, "mha", mha.cpp)                                    \
  X(to_joint_major, "to_joint_major", ops.cpp)              \
  X(from_joint_major, "from_joint_major", ops.cpp)          \
  X(time_mean, "time_mean", ops.cpp)                        \
  X(concat_columns, "concat_columns", ops.cpp)              \
  X(concat_rows, "concat_rows", ops.cpp)                    \
  X(bce_with_logits, "bce_with_logits", ops.cpp)            \
  X(mse, "mse", ops.cpp)                                    \
  X(add_scaled, "add_scaled", ops.cpp)

// x [J, N, in] · W[j]ᵀ + b[j] with W [J, out, in], b [J, out] → [J, N, out]. With x of
// shape [N, in], every joint reads the same input (the memory projection).
Tensor joint_linear(const Tensor& x, const Tensor& w, const Tensor& b);
// Ordinary linear layer over the last dim: x [..., in], W [out, in], b [out] → [..., out].
// With `slope`, the LeakyReLU (slope 0: ReLU) is fused in: y = act(x·Wᵀ + b).
Tensor linear(const Tensor& x, const Tensor& w, const Tensor& b, std::optional<float> slope = std::nullopt);
// Layer norm over the last dim. gamma/beta [D] (any x [..., D]) or [J, D] (x [J, N, D]).
Tensor layer_norm(const Tensor& x, const Tensor& gamma, const Tensor& beta, float eps);
// Fused LLA (see kernels::lla_forward): q [J, B·Lq, D], k, v [J, B·Lk, D], kernel [J, 2R+1].
Tensor lla(const Tensor& q, const Tensor& k, const Tensor& v, const Tensor& kernel, int batch,
           bool causal, const std::vector<int>& lengths = {});
// One FK-IK block: x [J, N, D], W, V [J, D, D], b, c [J, D].
Tensor fkik_block(const Tensor& x, const Tensor& w, const Tensor& b, const Tensor& v,
                  const Tensor& c, const kernels::KinematicTree& tree, float slope);
// Multi-head attention core: q, k, v [B, L, d] → [B, L, d], `heads` heads, masked keys.
Tensor mha(const Tensor& q, const Tensor& k, const Tensor& v, int heads,
           const std::vector<int>& lengths = {});
// [B, L, J, k] ↔ [J, B·L, k].
Tensor to_joint_major(const Tensor& x);
Tensor from_joint_major(const Tensor& x, int batch);
// [B, L, H] → [B, H]: mean over the valid steps of each sequence.
Tensor time_mean(const Tensor& x, const std::vector<int>& lengths = {});
// Concatenation of [B, H1] and [B, H2] → [B, H1 + H2].
Tensor concat_columns(const Tensor& a, const Tensor& b);
// Concatenation along axis 0 (same trailing dims).
Tensor concat_rows(const Tensor& a, const Tensor& b);
// mean over z [B] of BCE-with-logits against the constant label (1 real, 0 fake):
// mean softplus(−z) or mean softplus(z) → scalar {} (torch's F.binary_cross_entropy_with_logits
// against ones / zeros). The network's only BCE: core has none.
Tensor bce_with_logits(const Tensor& z, bool real);
// mean((a − b)²) over all elements of the valid steps; a, b [B, L, ...] → scalar {}.
Tensor mse(const Tensor& a, const Tensor& b, const std::vector<int>& lengths = {});
// a + scale·b for one-element a, b (the losses' scalars {}) → scalar {}.
Tensor add_scaled(const Tensor& a, const Tensor& b, float scale);

}  // namespace dancenet::model::ops
