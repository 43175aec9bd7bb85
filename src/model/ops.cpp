// Autograd wrappers of the model's kernels: shape checks, the forward kernel, and a
// backward lambda that keeps only the buffers its kernel needs.
#include "dancenet/model/ops.hpp"

#include "leaky_relu.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace dancenet::model::ops {
namespace {

// Saved forward state for a backward, uninitialised (the kernels write every element). A
// core tensor rather than a heap array so that it comes from core's storage cache: a step
// saves the same sizes every time, and fresh multi-MB heap blocks would fault their pages in.
using Buffer = Tensor;

Buffer buffer(size_t n) { return Tensor::empty({int64_t(n)}); }

bool any_grad(std::initializer_list<const Tensor*> ts) {
  if (!core::grad_enabled()) return false;
  for (const Tensor* t : ts)
    if (t->requires_grad()) return true;
  return false;
}

float* grad_ptr(std::vector<Tensor>& g, size_t i) { return g[i].defined() ? g[i].data() : nullptr; }

// For lambdas recorded with FirstGrad::take_fresh: which of the (input, weight, bias)
// gradients at positions 0, 1, 2 the kernel must write rather than add to.
kernels::Overwrite take_fresh3(std::vector<Tensor>& g) {
  return {core::take_fresh(g[0]), core::take_fresh(g[1]), core::take_fresh(g[2])};
}

[[noreturn]] void shape_error(const char* op, const std::string& what) {
  throw core::ShapeError(std::string(op) + ": " + what);
}

std::string shp(const Tensor& t) { return core::shape_str(t.shape()); }

void require(bool ok, const char* op, const std::string& what) {
  if (!ok) shape_error(op, what);
}

// Validated per-sequence lengths (empty = all `len`).
std::vector<int> checked_lengths(const std::vector<int>& lengths, int batch, int len, const char* op) {
  if (lengths.empty()) return {};
  require(int(lengths.size()) == batch, op, "lengths has " + std::to_string(lengths.size()) +
                                                " entries for a batch of " + std::to_string(batch));
  for (int l : lengths)
    require(l >= 1 && l <= len, op, "sequence length " + std::to_string(l) + " outside [1, " + std::to_string(len) + "]");
  return lengths;
}

}  // namespace

Tensor joint_linear(const Tensor& x, const Tensor& w, const Tensor& b) {
  require(w.ndim() == 3 && b.ndim() == 2 && b.dim(0) == w.dim(0) && b.dim(1) == w.dim(1),
          "joint_linear", "weight " + shp(w) + " / bias " + shp(b) + " are not [J, out, in] / [J, out]");
  const bool shared = x.ndim() == 2;
  require((shared || (x.ndim() == 3 && x.dim(0) == w.dim(0))) && x.dim(-1) == w.dim(2), "joint_linear",
          "input " + shp(x) + " does not fit weight " + shp(w));
  kernels::JointLinearShape s{int(w.dim(0)), int(x.dim(-2)), int(w.dim(2)), int(w.dim(1)), shared};
  Tensor y = Tensor::empty({s.joints, s.rows, s.out});
  kernels::joint_linear_forward(s, x.data(), w.data(), b.data(), y.data());
  if (!any_grad({&x, &w, &b})) return y;
  return core::record(y, "joint_linear", {x, w, b},
                      [s, x = x.detach(), w = w.detach()](const Tensor& gy, std::vector<Tensor>& g) {
                        kernels::joint_linear_backward(s, x.data(), w.data(), gy.data(), grad_ptr(g, 0),
                                                       grad_ptr(g, 1), grad_ptr(g, 2), take_fresh3(g));
                      },
                      core::FirstGrad::take_fresh);
}

Tensor linear(const Tensor& x, const Tensor& w, const Tensor& b, std::optional<float> slope) {
  require(w.ndim() == 2 && b.ndim() == 1 && b.dim(0) == w.dim(0) && x.ndim() >= 1 && x.dim(-1) == w.dim(1),
          "linear", "input " + shp(x) + ", weight " + shp(w) + ", bias " + shp(b) + " do not fit");
  core::Shape out_shape = x.shape();
  out_shape.back() = w.dim(0);
  kernels::JointLinearShape s{1, int(x.numel() / w.dim(1)), int(w.dim(1)), int(w.dim(0)), false};
  Tensor y = Tensor::empty(out_shape);
  kernels::joint_linear_forward(s, x.data(), w.data(), b.data(), y.data(), slope);
  const int64_t n = y.numel();
  if (!any_grad({&x, &w, &b})) return y;
  return core::record(y, slope ? "linear_act" : "linear", {x, w, b},
                      [s, slope, n, x = x.detach(), w = w.detach(), y = y.detach()](const Tensor& gy, std::vector<Tensor>& g) {
                        const float* grad = gy.data();
                        Buffer da;
                        if (slope) {  // through the activation, read from its output (slope ≥ 0)
                          da = buffer(size_t(n));
                          kernels::leaky_relu_backward(y.data(), grad, da.data(), n, *slope);
                          grad = da.data();
                        }
                        kernels::joint_linear_backward(s, x.data(), w.data(), grad, grad_ptr(g, 0), grad_ptr(g, 1),
                                                       grad_ptr(g, 2), take_fresh3(g));
                      },
                      core::FirstGrad::take_fresh);
}

Tensor layer_norm(const Tensor& x, const Tensor& gamma, const Tensor& beta, float eps) {
  require(gamma.shape() == beta.shape() && (gamma.ndim() == 1 || gamma.ndim() == 2), "layer_norm",
          "gamma " + shp(gamma) + " / beta " + shp(beta) + " must be [D] or [J, D]");
  const int D = int(gamma.dim(-1));
  require(x.ndim() >= 1 && x.dim(-1) == D, "layer_norm", "input " + shp(x) + " does not end in " + std::to_string(D));
  const int J = gamma.ndim() == 2 ? int(gamma.dim(0)) : 1;
  require(gamma.ndim() == 1 || (x.ndim() == 3 && x.dim(0) == J), "layer_norm",
          "per-joint gamma " + shp(gamma) + " needs an input [J, N, D], got " + shp(x));
  kernels::NormShape s{J, int(x.numel() / (int64_t(J) * D)), D, eps};
  Tensor y = Tensor::empty(x.shape());
  Buffer mean = buffer(size_t(J) * s.rows), rstd = buffer(size_t(J) * s.rows);
  kernels::layer_norm_forward(s, x.data(), gamma.data(), beta.data(), y.data(), mean.data(), rstd.data());
  if (!any_grad({&x, &gamma, &beta})) return y;
  return core::record(y, "layer_norm", {x, gamma, beta},
                      [s, x = x.detach(), gamma = gamma.detach(), mean, rstd](const Tensor& gy, std::vector<Tensor>& g) {
                        kernels::layer_norm_backward(s, x.data(), gamma.data(), mean.data(), rstd.data(),
                                                     gy.data(), grad_ptr(g, 0), grad_ptr(g, 1), grad_ptr(g, 2),
                                                     take_fresh3(g));
                      },
                      core::FirstGrad::take_fresh);
}

Tensor lla(const Tensor& q, const Tensor& k, const Tensor& v, const Tensor& kernel, int batch,
           bool causal, const std::vector<int>& lengths) {
  require(q.ndim() == 3 && k.ndim() == 3 && k.shape() == v.shape() && q.dim(0) == k.dim(0) &&
              q.dim(2) == k.dim(2) && batch > 0 && q.dim(1) % batch == 0 && k.dim(1) % batch == 0,
          "lla", "q " + shp(q) + ", k " + shp(k) + ", v " + shp(v) + " do not fit a batch of " + std::to_string(batch));
  require(kernel.ndim() == 2 && kernel.dim(0) == q.dim(0) && kernel.dim(1) % 2 == 1, "lla",
          "kernel " + shp(kernel) + " is not [J, 2R+1]");
  const int k_len = int(k.dim(1) / batch);
  auto lens = std::make_shared<std::vector<int>>(checked_lengths(lengths, batch, k_len, "lla"));
  kernels::LlaShape s{int(q.dim(0)), batch, int(q.dim(1) / batch), k_len, int(q.dim(2)),
                      int(kernel.dim(1) / 2), causal, nullptr, 0};
  s.key_lengths = lens->empty() ? nullptr : lens->data();
  Tensor out = Tensor::empty(q.shape());
  const bool grad = any_grad({&q, &k, &v, &kernel});
  Buffer probs = grad ? buffer(size_t(q.dim(0)) * q.dim(1) * kernel.dim(1)) : Buffer();
  kernels::lla_forward(s, q.data(), k.data(), v.data(), kernel.data(), out.data(), grad ? probs.data() : nullptr);
  if (!grad) return out;
  return core::record(out, "lla", {q, k, v, kernel},
                      [s, lens, probs, q = q.detach(), k = k.detach(), v = v.detach(), w = kernel.detach()](
                          const Tensor& go, std::vector<Tensor>& g) {
                        kernels::LlaShape sb = s;
                        sb.key_lengths = lens->empty() ? nullptr : lens->data();
                        kernels::lla_backward(sb, q.data(), k.data(), v.data(), w.data(), probs.data(), go.data(),
                                              grad_ptr(g, 0), grad_ptr(g, 1), grad_ptr(g, 2), grad_ptr(g, 3));
                      });
}

Tensor fkik_block(const Tensor& x, const Tensor& w, const Tensor& b, const Tensor& v,
                  const Tensor& c, const kernels::KinematicTree& tree, float slope) {
  const int J = tree.joints();
  require(x.ndim() == 3 && x.dim(0) == J, "fkik_block", "input " + shp(x) + " is not [J, N, D] with J = " + std::to_string(J));
  const int D = int(x.dim(2));
  const core::Shape ws{J, D, D}, bs{J, D};
  require(w.shape() == ws && v.shape() == ws && b.shape() == bs && c.shape() == bs, "fkik_block",
          "weights " + shp(w) + "/" + shp(v) + " and biases " + shp(b) + "/" + shp(c) + " do not fit input " + shp(x));
  kernels::FkIkShape s{&tree, int(x.dim(1)), D, slope};
  Tensor g = Tensor::empty(x.shape());
  const size_t n = size_t(x.numel());
  Buffer z = buffer(n), h = buffer(n), u = buffer(n);
  kernels::fkik_forward(s, x.data(), w.data(), b.data(), v.data(), c.data(), g.data(), z.data(), h.data(), u.data());
  if (!any_grad({&x, &w, &b, &v, &c})) return g;
  return core::record(g, "fkik_block", {x, w, b, v, c},
                      [s, z, h, u, out = g.detach(), w = w.detach(), v = v.detach()](const Tensor& gg, std::vector<Tensor>& gr) {
                        for (size_t i = 1; i < gr.size(); ++i) core::zero_if_fresh(gr[i]);  // parameters: small
                        kernels::fkik_backward(s, w.data(), v.data(), z.data(), h.data(), u.data(), out.data(),
                                               gg.data(), grad_ptr(gr, 0), grad_ptr(gr, 1), grad_ptr(gr, 2),
                                               grad_ptr(gr, 3), grad_ptr(gr, 4), core::take_fresh(gr[0]));
                      },
                      core::FirstGrad::take_fresh);
}

Tensor mha(const Tensor& q, const Tensor& k, const Tensor& v, int heads, const std::vector<int>& lengths) {
  require(q.ndim() == 3 && q.shape() == k.shape() && q.shape() == v.shape() && heads > 0 && q.dim(2) % heads == 0,
          "mha", "q " + shp(q) + ", k " + shp(k) + ", v " + shp(v) + " with " + std::to_string(heads) + " heads");
  const int B = int(q.dim(0)), L = int(q.dim(1));
  auto lens = std::make_shared<std::vector<int>>(checked_lengths(lengths, B, L, "mha"));
  kernels::MhaShape s{B, L, int(q.dim(2)), heads, lens->empty() ? nullptr : lens->data()};
  Tensor out = Tensor::empty(q.shape());
  Buffer probs = buffer(size_t(B) * heads * L * L);
  kernels::mha_forward(s, q.data(), k.data(), v.data(), out.data(), probs.data());
  if (!any_grad({&q, &k, &v})) return out;
  return core::record(out, "mha", {q, k, v},
                      [s, lens, probs, q = q.detach(), k = k.detach(), v = v.detach()](const Tensor& go, std::vector<Tensor>& g) {
                        kernels::MhaShape sb = s;
                        sb.key_lengths = lens->empty() ? nullptr : lens->data();
                        kernels::mha_backward(sb, q.data(), k.data(), v.data(), probs.data(), go.data(),
                                              grad_ptr(g, 0), grad_ptr(g, 1), grad_ptr(g, 2));
                      });
}

namespace {

// out[j, b·L + t, :] = in[b, t, j, :] (forward) or the reverse; accumulate adds.
void permute_bljk(const float* in, float* out, int B, int L, int J, int K, bool to_joint, bool accumulate) {
  for (int b = 0; b < B; ++b)
    for (int t = 0; t < L; ++t)
      for (int j = 0; j < J; ++j) {
        const long blj = ((long(b) * L + t) * J + j) * K, jbl = ((long(j) * B + b) * L + t) * K;
        const float* src = in + (to_joint ? blj : jbl);
        float* dst = out + (to_joint ? jbl : blj);
        for (int k = 0; k < K; ++k) dst[k] = accumulate ? dst[k] + src[k] : src[k];
      }
}

}  // namespace

Tensor to_joint_major(const Tensor& x) {
  require(x.ndim() == 4, "to_joint_major", "input " + shp(x) + " is not [B, L, J, k]");
  const int B = int(x.dim(0)), L = int(x.dim(1)), J = int(x.dim(2)), K = int(x.dim(3));
  Tensor y = Tensor::empty({J, int64_t(B) * L, K});
  permute_bljk(x.data(), y.data(), B, L, J, K, true, false);
  if (!any_grad({&x})) return y;
  return core::record(y, "to_joint_major", {x}, [B, L, J, K](const Tensor& gy, std::vector<Tensor>& g) {
    permute_bljk(gy.data(), g[0].data(), B, L, J, K, false, true);
  });
}

Tensor from_joint_major(const Tensor& x, int batch) {
  require(x.ndim() == 3 && batch > 0 && x.dim(1) % batch == 0, "from_joint_major",
          "input " + shp(x) + " is not [J, B·L, k] for B = " + std::to_string(batch));
  const int B = batch, L = int(x.dim(1) / batch), J = int(x.dim(0)), K = int(x.dim(2));
  Tensor y = Tensor::empty({B, L, J, K});
  permute_bljk(x.data(), y.data(), B, L, J, K, false, false);
  if (!any_grad({&x})) return y;
  return core::record(y, "from_joint_major", {x}, [B, L, J, K](const Tensor& gy, std::vector<Tensor>& g) {
    permute_bljk(gy.data(), g[0].data(), B, L, J, K, true, true);
  });
}

Tensor time_mean(const Tensor& x, const std::vector<int>& lengths) {
  require(x.ndim() == 3, "time_mean", "input " + shp(x) + " is not [B, L, H]");
  const int B = int(x.dim(0)), L = int(x.dim(1)), H = int(x.dim(2));
  auto lens = checked_lengths(lengths, B, L, "time_mean");
  if (lens.empty()) lens.assign(B, L);
  Tensor y = Tensor::zeros({B, H});
  for (int b = 0; b < B; ++b) {
    float* yb = y.data() + long(b) * H;
    for (int t = 0; t < lens[b]; ++t) {
      const float* xr = x.data() + (long(b) * L + t) * H;
      for (int h = 0; h < H; ++h) yb[h] += xr[h];
    }
    for (int h = 0; h < H; ++h) yb[h] /= float(lens[b]);
  }
  if (!any_grad({&x})) return y;
  return core::record(y, "time_mean", {x}, [B, L, H, lens](const Tensor& gy, std::vector<Tensor>& g) {
    for (int b = 0; b < B; ++b) {
      const float* gb = gy.data() + long(b) * H;
      for (int t = 0; t < lens[b]; ++t) {
        float* gx = g[0].data() + (long(b) * L + t) * H;
        for (int h = 0; h < H; ++h) gx[h] += gb[h] / float(lens[b]);
      }
    }
  });
}

Tensor concat_columns(const Tensor& a, const Tensor& b) {
  require(a.ndim() == 2 && b.ndim() == 2 && a.dim(0) == b.dim(0), "concat_columns",
          "inputs " + shp(a) + " and " + shp(b) + " are not [B, H1], [B, H2]");
  const int B = int(a.dim(0)), H1 = int(a.dim(1)), H2 = int(b.dim(1));
  Tensor y = Tensor::empty({B, H1 + H2});
  for (int r = 0; r < B; ++r) {
    std::copy_n(a.data() + long(r) * H1, H1, y.data() + long(r) * (H1 + H2));
    std::copy_n(b.data() + long(r) * H2, H2, y.data() + long(r) * (H1 + H2) + H1);
  }
  if (!any_grad({&a, &b})) return y;
  return core::record(y, "concat_columns", {a, b}, [B, H1, H2](const Tensor& gy, std::vector<Tensor>& g) {
    float* ga = grad_ptr(g, 0);
    float* gb = grad_ptr(g, 1);
    for (int r = 0; r < B; ++r) {
      const float* src = gy.data() + long(r) * (H1 + H2);
      if (ga)
        for (int h = 0; h < H1; ++h) ga[long(r) * H1 + h] += src[h];
      if (gb)
        for (int h = 0; h < H2; ++h) gb[long(r) * H2 + h] += src[H1 + h];
    }
  });
}

Tensor concat_rows(const Tensor& a, const Tensor& b) {
  require(a.ndim() >= 1 && a.ndim() == b.ndim(), "concat_rows", "inputs " + shp(a) + " and " + shp(b));
  for (int i = 1; i < a.ndim(); ++i)
    require(a.dim(i) == b.dim(i), "concat_rows", "inputs " + shp(a) + " and " + shp(b) + " differ past axis 0");
  core::Shape s = a.shape();
  s[0] += b.dim(0);
  Tensor y = Tensor::empty(s);
  const int64_t na = a.numel(), nb = b.numel();
  std::copy_n(a.data(), na, y.data());
  std::copy_n(b.data(), nb, y.data() + na);
  if (!any_grad({&a, &b})) return y;
  return core::record(y, "concat_rows", {a, b}, [na, nb](const Tensor& gy, std::vector<Tensor>& g) {
    const float* src = gy.data();
    if (float* ga = grad_ptr(g, 0))
      for (int64_t i = 0; i < na; ++i) ga[i] += src[i];
    if (float* gb = grad_ptr(g, 1))
      for (int64_t i = 0; i < nb; ++i) gb[i] += src[na + i];
  });
}

Tensor bce_with_logits(const Tensor& z, bool real) {
  require(z.ndim() == 1 && z.numel() > 0, "bce_with_logits", "logits " + shp(z) + " are not [B]");
  const int64_t n = z.numel();
  const float sign = real ? -1.0f : 1.0f;  // loss = softplus(sign · z)
  double acc = 0;
  for (int64_t i = 0; i < n; ++i) {
    const double x = sign * double(z.data()[i]);
    acc += std::max(x, 0.0) + std::log1p(std::exp(-std::abs(x)));
  }
  Tensor y = Tensor::scalar(float(acc / n));
  if (!any_grad({&z})) return y;
  return core::record(y, "bce_with_logits", {z}, [sign, n, z = z.detach()](const Tensor& gy, std::vector<Tensor>& g) {
    const float s = gy.data()[0] / float(n);
    const float* zp = z.data();
    float* gz = g[0].data();
    for (int64_t i = 0; i < n; ++i) {
      const float x = sign * zp[i];
      gz[i] += s * sign / (1.0f + std::exp(-x));  // d softplus(x)/dx = sigmoid(x)
    }
  });
}

Tensor mse(const Tensor& a, const Tensor& b, const std::vector<int>& lengths) {
  require(a.shape() == b.shape() && a.ndim() >= 2, "mse", "shapes " + shp(a) + " and " + shp(b));
  const int B = int(a.dim(0)), L = int(a.dim(1));
  const int64_t step = a.numel() / (int64_t(B) * L);
  auto lens = checked_lengths(lengths, B, L, "mse");
  if (lens.empty()) lens.assign(B, L);
  double acc = 0;
  int64_t count = 0;
  const float *pa = a.data(), *pb = b.data();
  for (int bi = 0; bi < B; ++bi) {
    const int64_t off = int64_t(bi) * L * step, m = int64_t(lens[bi]) * step;
    for (int64_t i = 0; i < m; ++i) {
      const double d = double(pa[off + i]) - pb[off + i];
      acc += d * d;
    }
    count += m;
  }
  Tensor y = Tensor::scalar(float(acc / count));
  if (!any_grad({&a, &b})) return y;
  return core::record(y, "mse", {a, b}, [B, L, step, lens, count, a = a.detach(), b = b.detach()](
                                            const Tensor& gy, std::vector<Tensor>& g) {
    const float s = 2.0f * gy.data()[0] / float(count);
    const float *pa = a.data(), *pb = b.data();
    float *ga = grad_ptr(g, 0), *gb = grad_ptr(g, 1);
    for (int bi = 0; bi < B; ++bi) {
      const int64_t off = int64_t(bi) * L * step, m = int64_t(lens[bi]) * step;
      for (int64_t i = off; i < off + m; ++i) {
        const float d = s * (pa[i] - pb[i]);
        if (ga) ga[i] += d;
        if (gb) gb[i] -= d;
      }
    }
  });
}

Tensor add_scaled(const Tensor& a, const Tensor& b, float scale) {
  require(a.numel() == 1 && b.numel() == 1, "add_scaled", "inputs " + shp(a) + " and " + shp(b) + " are not scalars");
  Tensor y = Tensor::scalar(a.data()[0] + scale * b.data()[0]);
  if (!any_grad({&a, &b})) return y;
  return core::record(y, "add_scaled", {a, b}, [scale](const Tensor& gy, std::vector<Tensor>& g) {
    if (g[0].defined()) g[0].data()[0] += gy.data()[0];
    if (g[1].defined()) g[1].data()[0] += scale * gy.data()[0];
  });
}

}  // namespace dancenet::model::ops
