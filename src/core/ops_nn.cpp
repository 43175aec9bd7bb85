// Fused neural-network ops with hand-written backward: softmax and log-softmax over the last
// axis (optional additive mask) and seeded dropout. (Layer norm is the model's fused op.)
#include "dancenet/core/autograd.hpp"
#include "dancenet/core/ops.hpp"
#include "dancenet/core/rng.hpp"

#include "broadcast.hpp"
#include "kernels.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace dancenet::core {
namespace {

using ArrMap = Eigen::Map<Eigen::ArrayXf>;
using CArrMap = Eigen::Map<const Eigen::ArrayXf>;

// Where each row of x (viewed as [rows, D]) finds its mask row; mask broadcasts to x with
// the same last dim.
struct MaskRows {
  const float* data = nullptr;
  Broadcast bc;
  const float* row(int64_t r) const {
    if (!data) return nullptr;
    const int64_t i2 = r % bc.dims[2], i1 = (r / bc.dims[2]) % bc.dims[1], i0 = r / (bc.dims[2] * bc.dims[1]);
    return data + i0 * bc.sb[0] + i1 * bc.sb[1] + i2 * bc.sb[2];
  }
};

MaskRows mask_rows(const Tensor& x, const Tensor& mask, const char* what) {
  MaskRows m;
  if (!mask.defined()) return m;
  if (x.ndim() == 0) throw ShapeError(std::string(what) + ": needs at least 1 dim");
  m.bc = broadcast_shapes(x.shape(), mask.shape(), what);
  if (m.bc.out != x.shape() || mask.ndim() == 0 || mask.dim(-1) != x.dim(-1))
    throw ShapeError(std::string(what) + ": mask of shape " + shape_str(mask.shape()) +
                                " does not broadcast to input " + shape_str(x.shape()) + " with the same last dim");
  if (mask.requires_grad())
    throw ShapeError(std::string(what) + ": the mask is a constant; it must not require grad");
  m.data = mask.data();
  return m;
}

// Softmax or log-softmax of the rows of x (+ mask). A row whose entries are all -inf gives
// zeros (softmax) or -inf (log-softmax) rather than NaN.
Tensor softmax_impl(const Tensor& x, const Tensor& mask, bool log_out) {
  const char* name = log_out ? "log_softmax" : "softmax";
  if (x.ndim() == 0) throw ShapeError(std::string(name) + ": needs at least 1 dim");
  const MaskRows mr = mask_rows(x, mask, name);
  const int64_t d = x.dim(-1);
  const int64_t rows = d ? x.numel() / d : 0;
  Tensor out = Tensor::empty(x.shape());
  const float* px = x.data();
  float* po = out.data();
  parallel_for(rows, d * 8, [&](int64_t r) {
    ArrMap y(po + r * d, d);
    y = CArrMap(px + r * d, d);
    if (const float* m = mr.row(r)) y += CArrMap(m, d);
    const float mx = y.maxCoeff();
    if (mx == -std::numeric_limits<float>::infinity()) {
      y.setConstant(log_out ? mx : 0.0f);
      return;
    }
    y -= mx;
    if (log_out) {
      y -= std::log(y.exp().sum());
    } else {
      y = y.exp();
      y *= 1.0f / y.sum();
    }
  });
  if (!needs_grad({&x})) return out;
  return record(out, name, {x}, [y = out.detach(), d, rows, log_out](const Tensor& g, std::vector<Tensor>& grads) {
    const float* py = y.data();
    const float* pg = g.data();
    float* gx = grads[0].data();
    parallel_for(rows, d * 4, [&](int64_t r) {
      CArrMap yr(py + r * d, d), gr(pg + r * d, d);
      ArrMap dx(gx + r * d, d);
      if (log_out) {
        // y = x - logsumexp(x): dx = g - softmax(x) Σ g
        const float gs = gr.sum();
        dx += gr - yr.exp() * gs;
      } else {
        // dx = y (g - Σ g y)
        const float dot = (gr * yr).sum();
        dx += yr * (gr - dot);
      }
    });
  });
}

}  // namespace

// [..., D] (+ mask broadcasting to it) → [..., D]
Tensor softmax(const Tensor& x, const Tensor& mask) { return softmax_impl(x, mask, false); }
Tensor log_softmax(const Tensor& x, const Tensor& mask) { return softmax_impl(x, mask, true); }

// Inverted dropout: zero each element with probability p, scale survivors by 1/(1-p).
Tensor dropout(const Tensor& x, float p, Rng& rng, bool training) {
  if (!(p >= 0.0f && p < 1.0f)) throw std::invalid_argument("dropout: p must be in [0, 1), got " + std::to_string(p));
  if (!training || p == 0.0f) return x;
  const int64_t n = x.numel();
  Tensor keep = Tensor::empty(x.shape());  // 0 or 1/(1-p) per element
  rng.fill_uniform(keep.data(), n);
  const float scale = 1.0f / (1.0f - p);
  float* pk = keep.data();
  const float* px = x.data();
  Tensor out = Tensor::empty(x.shape());
  float* po = out.data();
  parallel_chunks(n, [&](int64_t s, int64_t e) {
    for (int64_t i = s; i < e; ++i) {
      pk[i] = pk[i] >= p ? scale : 0.0f;
      po[i] = px[i] * pk[i];
    }
  });
  if (!needs_grad({&x})) return out;
  return record(out, "dropout", {x}, [keep](const Tensor& g, std::vector<Tensor>& grads) {
    const float* pk = keep.data();
    const float* pg = g.data();
    float* gx = grads[0].data();
    parallel_chunks(g.numel(), [&](int64_t s, int64_t e) {
      for (int64_t i = s; i < e; ++i) gx[i] += pg[i] * pk[i];
    });
  });
}

}  // namespace dancenet::core
