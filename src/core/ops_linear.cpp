// Fused affine layers: linear (x Wᵀ + b, PyTorch's weight layout) and joint_linear (one
// independent linear layer per joint over joint-major input), each one GEMM per matrix with
// the bias folded in, joints spread over threads.
#include "dancenet/core/autograd.hpp"
#include "dancenet/core/ops.hpp"

#include "kernels.hpp"

#include <stdexcept>

namespace dancenet::core {
namespace {

// Y = X Wᵀ + b for X [m, in], W [out, in], b [out] (or null).
inline void affine(const float* x, const float* w, const float* b, float* y, int64_t m, int64_t in, int64_t out) {
  MatMap Y(y, m, out);
  Y.noalias() = CMatMap(x, m, in) * CMatMap(w, out, in).transpose();
  if (b) Y.rowwise() += Eigen::Map<const Eigen::RowVectorXf>(b, out);
}

// dX += dY W, dW += dYᵀ X, db += Σ_rows dY.
inline void affine_backward(const float* x, const float* w, const float* gy, float* gx, float* gw, float* gb, int64_t m,
                            int64_t in, int64_t out) {
  CMatMap G(gy, m, out);
  if (gx) MatMap(gx, m, in).noalias() += G * CMatMap(w, out, in);
  if (gw) MatMap(gw, out, in).noalias() += G.transpose() * CMatMap(x, m, in);
  if (gb) Eigen::Map<Eigen::RowVectorXf>(gb, out) += G.colwise().sum();
}

// GEMM work below which spreading joints over threads costs more than it saves.
constexpr int64_t kGemmCost = 4;  // multiply-adds per "element" of parallel_for's threshold

}  // namespace

// x [..., in], weight [out, in], bias [out] (optional) → [..., out]
Tensor linear(const Tensor& x, const Tensor& weight, const Tensor& bias) {
  if (x.ndim() < 1 || weight.ndim() != 2 || x.dim(-1) != weight.dim(1) ||
      (bias.defined() && bias.shape() != Shape{weight.dim(0)}))
    throw ShapeError("linear: input " + shape_str(x.shape()) + ", weight " + shape_str(weight.shape()) +
                                ", bias " + (bias.defined() ? shape_str(bias.shape()) : "none") +
                                " (need [..., in], [out, in], [out])");
  const int64_t in = weight.dim(1), out_dim = weight.dim(0);
  const int64_t m = in ? x.numel() / in : 0;
  Shape shape = x.shape();
  shape.back() = out_dim;
  Tensor out = Tensor::empty(shape);
  affine(x.data(), weight.data(), bias.defined() ? bias.data() : nullptr, out.data(), m, in, out_dim);
  if (!needs_grad({&x, &weight, &bias})) return out;
  return record(out, "linear", {x, weight, bias},
                [x, weight, m, in, out_dim](const Tensor& g, std::vector<Tensor>& grads) {
                  affine_backward(x.data(), weight.data(), g.data(), grads[0].defined() ? grads[0].data() : nullptr,
                                  grads[1].defined() ? grads[1].data() : nullptr,
                                  grads[2].defined() ? grads[2].data() : nullptr, m, in, out_dim);
                });
}

// x [J, N, in], weight [J, out, in], bias [J, out] (optional) → [J, N, out]:
// y[j] = x[j] W[j]ᵀ + b[j].
Tensor joint_linear(const Tensor& x, const Tensor& weight, const Tensor& bias) {
  if (x.ndim() != 3 || weight.ndim() != 3 || x.dim(0) != weight.dim(0) || x.dim(2) != weight.dim(2) ||
      (bias.defined() && bias.shape() != Shape{weight.dim(0), weight.dim(1)}))
    throw ShapeError(
        "joint_linear: input " + shape_str(x.shape()) + ", weight " + shape_str(weight.shape()) + ", bias " +
        (bias.defined() ? shape_str(bias.shape()) : "none") + " (need [J, N, in], [J, out, in], [J, out])");
  const int64_t joints = x.dim(0), n = x.dim(1), in = x.dim(2), out_dim = weight.dim(1);
  Tensor out = Tensor::empty({joints, n, out_dim});
  const float* px = x.data();
  const float* pw = weight.data();
  const float* pb = bias.defined() ? bias.data() : nullptr;
  float* po = out.data();
  parallel_for(joints, n * in * out_dim / kGemmCost, [&](int64_t j) {
    affine(px + j * n * in, pw + j * out_dim * in, pb ? pb + j * out_dim : nullptr, po + j * n * out_dim, n, in,
           out_dim);
  });
  if (!needs_grad({&x, &weight, &bias})) return out;
  return record(out, "joint_linear", {x, weight, bias},
                [x, weight, joints, n, in, out_dim](const Tensor& g, std::vector<Tensor>& grads) {
                  const float* px = x.data();
                  const float* pw = weight.data();
                  const float* pg = g.data();
                  float* gx = grads[0].defined() ? grads[0].data() : nullptr;
                  float* gw = grads[1].defined() ? grads[1].data() : nullptr;
                  float* gb = grads[2].defined() ? grads[2].data() : nullptr;
                  parallel_for(joints, n * in * out_dim / kGemmCost, [&](int64_t j) {
                    affine_backward(px + j * n * in, pw + j * out_dim * in, pg + j * n * out_dim,
                                    gx ? gx + j * n * in : nullptr, gw ? gw + j * out_dim * in : nullptr,
                                    gb ? gb + j * out_dim : nullptr, n, in, out_dim);
                  });
                });
}

}  // namespace dancenet::core
