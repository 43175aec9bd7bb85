// The model's hot loops as plain functions over raw float buffers: per-joint linear
// layers, (per-joint) layer norm, the fused local-window attention (LLA), one FK-IK block
// over the kinematic tree, and the encoder's multi-head attention core.
//
// Every kernel has a forward and a hand-written backward. Backward functions ACCUMULATE
// (+=) into the gradient buffers they are given, except those an Overwrite marks (buffers
// autograd handed over uninitialised, see core::take_fresh); a null gradient pointer
// means "not wanted" and skips that work. Layouts are row-major and contiguous; inside the decoder
// activations are joint-major [J, N, D] with N = B·L and row n = b·L + t (see
// docs/model.md). The autograd wrappers live in ops.hpp.
#pragma once

#include <optional>
#include <utility>
#include <vector>

namespace dancenet::model::kernels {

// Which gradient buffers of a backward kernel are written instead of added to: the input
// (x), the weight (w) and the bias (b). Default: accumulate into all.
struct Overwrite {
  bool x = false, w = false, b = false;
};

// ---- per-joint linear: y[j] = x[j] · W[j]ᵀ + b[j] -----------------------------------
// x [J, rows, in] (or [rows, in] shared by all joints when shared_input), W [J, out, in],
// b [J, out] (may be null), y [J, rows, out]. J = 1 is an ordinary linear layer. With a
// slope, y = LeakyReLU(x·Wᵀ + b), applied as the output is written.
struct JointLinearShape {
  int joints = 1, rows = 0, in = 0, out = 0;
  bool shared_input = false;
};
void joint_linear_forward(const JointLinearShape& s, const float* x, const float* w,
                          const float* b, float* y, std::optional<float> slope = std::nullopt);
// gx += gy·W (summed over joints when shared), gw += gyᵀ·x, gb += Σ_rows gy.
void joint_linear_backward(const JointLinearShape& s, const float* x, const float* w,
                           const float* gy, float* gx, float* gw, float* gb,
                           Overwrite overwrite = {});

// ---- layer norm over the last dim, per-joint gamma/beta ------------------------------
// x, y [J, rows, dim]; gamma, beta [J, dim]; mean, rstd [J, rows] are saved for backward.
// y = (x − mean) / sqrt(var + eps) · gamma + beta, biased variance.
struct NormShape {
  int joints = 1, rows = 0, dim = 0;
  float eps = 1e-5f;
};
void layer_norm_forward(const NormShape& s, const float* x, const float* gamma,
                        const float* beta, float* y, float* mean, float* rstd);
void layer_norm_backward(const NormShape& s, const float* x, const float* gamma,
                         const float* mean, const float* rstd, const float* gy, float* gx,
                         float* ggamma, float* gbeta, Overwrite overwrite = {});

// ---- LLA: local-window attention, one head per joint ---------------------------------
// q [J, B·q_len, D], k, v [J, B·k_len, D], kernel w [J, 2R+1], out [J, B·q_len, D].
// Query row i of batch b sits at position p = q_offset + i and sees keys
// t ∈ [p−R, p+R] ∩ [0, len_b − 1] (and t ≤ p when causal), len_b = key_lengths[b] or
// k_len. out = Σ_t softmax_t(q·k_t / √D) · w[t − p + R] · v_t over the window only; an
// empty window gives 0. No L×L matrix is formed: the probabilities are saved as
// probs [J, B·q_len, 2R+1] (tap-indexed, 0 outside the window) when probs is not null.
struct LlaShape {
  int joints = 0, batch = 0, q_len = 0, k_len = 0, dim = 0, half_window = 8;
  bool causal = false;
  const int* key_lengths = nullptr;  // [batch] valid keys per sequence, null = k_len
  int q_offset = 0;                  // position of query row 0 (incremental decoding)
};
void lla_forward(const LlaShape& s, const float* q, const float* k, const float* v,
                 const float* w, float* out, float* probs);
void lla_backward(const LlaShape& s, const float* q, const float* k, const float* v,
                  const float* w, const float* probs, const float* gout, float* gq, float* gk,
                  float* gv, float* gw);

// ---- the kinematic tree by depth level -----------------------------------------------
struct KinematicTree {
  std::vector<int> parents;                 // parent-first numbering, -1 for the root
  std::vector<std::pair<int, int>> levels;  // [begin, end) joint range of each depth
  std::vector<std::vector<int>> children;   // children[j], ascending
  // Throws unless parents[j] < j and joints are sorted by depth (true for SMPL), so that
  // every depth level is one contiguous joint range.
  static KinematicTree from_parents(const std::vector<int>& parents);
  int joints() const { return static_cast<int>(parents.size()); }
};

// ---- one FK-IK block ------------------------------------------------------------------
// FK root→leaves: h_j = act(W_j (x_j + h_parent) + b_j); IK leaves→root:
// g_j = act(V_j (h_j + Σ_children g_c) + c_j); act = LeakyReLU(slope). One GEMM per joint,
// level after level. x, g [J, N, D]; W, V [J, D, D]; b, c [J, D]. The forward saves
// z = FK inputs, h, u = IK inputs (each [J, N, D]) for the backward.
struct FkIkShape {
  const KinematicTree* tree = nullptr;
  int rows = 0, dim = 0;
  float slope = 0.2f;
};
void fkik_forward(const FkIkShape& s, const float* x, const float* w, const float* b,
                  const float* v, const float* c, float* g, float* z, float* h, float* u);
void fkik_backward(const FkIkShape& s, const float* w, const float* v, const float* z,
                   const float* h, const float* u, const float* g, const float* gg, float* gx,
                   float* gw, float* gb, float* gv, float* gc, bool overwrite_gx = false);

// ---- encoder multi-head attention core (after the q/k/v projections) ------------------
// q, k, v, out [B, L, d], H heads of d/H; full bidirectional attention over the keys
// t < key_lengths[b] (null: all L); probs [B, H, L, L] saved for backward.
struct MhaShape {
  int batch = 0, len = 0, dim = 0, heads = 1;
  const int* key_lengths = nullptr;
};
void mha_forward(const MhaShape& s, const float* q, const float* k, const float* v, float* out,
                 float* probs);
void mha_backward(const MhaShape& s, const float* q, const float* k, const float* v,
                  const float* probs, const float* gout, float* gq, float* gk, float* gv);

}  // namespace dancenet::model::kernels
