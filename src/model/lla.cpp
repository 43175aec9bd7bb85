// LLA, the fused local-window attention of the MoTrans decoder: per query only the ≤ 2R+1
// in-window keys are scored, so memory and time are O(L·window), never O(L²).
#include "dancenet/model/kernels.hpp"

#include "eigen_maps.hpp"

#include <algorithm>
#include <cmath>

namespace dancenet::model::kernels {
namespace {

struct Window {
  int lo, hi;  // inclusive key range; empty when lo > hi
};

Window window(const LlaShape& s, int b, int i) {
  const int p = s.q_offset + i;
  const int len = s.key_lengths ? std::min(s.key_lengths[b], s.k_len) : s.k_len;
  const int lo = std::max(0, p - s.half_window);
  int hi = std::min(len - 1, p + s.half_window);
  if (s.causal) hi = std::min(hi, p);
  return {lo, hi};
}

// The in-window keys t ∈ [lo, hi] are contiguous rows of k and v, so each query's scores,
// output and gradients are small matrix-vector products over that row block, with the
// vectors along D. The kernels are compiled for the configs' D = 32 and 64 as well as any
// D: with D fixed, Eigen unrolls these short products (coefficient-based, `lazyProduct`)
// instead of entering its general GEMV, whose set-up dominated at 17 keys by 32 floats.
template <int Dim>
using Rows = Eigen::Map<Eigen::Matrix<float, Eigen::Dynamic, Dim, Eigen::RowMajor>>;
template <int Dim>
using CRows = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Dim, Eigen::RowMajor>>;
template <int Dim>
using Vec = Eigen::Map<Eigen::Matrix<float, Dim, 1>>;
template <int Dim>
using CVec = Eigen::Map<const Eigen::Matrix<float, Dim, 1>>;

template <int Dim>
CRows<Dim> rows(const float* base, const Window& w, int D) { return CRows<Dim>(base + long(w.lo) * D, w.hi - w.lo + 1, D); }
template <int Dim>
Rows<Dim> rows(float* base, const Window& w, int D) { return Rows<Dim>(base + long(w.lo) * D, w.hi - w.lo + 1, D); }

template <int Dim>
void forward(const LlaShape& s, const float* q, const float* k, const float* v, const float* w,
             float* out, float* probs) {
  const int D = s.dim, T = 2 * s.half_window + 1;
  const float scale = 1.0f / std::sqrt(float(D));
  Eigen::VectorXf p(T);
  for (int j = 0; j < s.joints; ++j) {
    const float* wj = w + long(j) * T;
    for (int b = 0; b < s.batch; ++b) {
      const long seq = long(j) * s.batch + b;
      const float* kb = k + seq * s.k_len * D;
      const float* vb = v + seq * s.k_len * D;
      for (int i = 0; i < s.q_len; ++i) {
        const long row = seq * s.q_len + i;
        Vec<Dim> o(out + row * D, D);
        float* pr = probs ? probs + row * T : nullptr;
        if (pr) std::fill(pr, pr + T, 0.0f);
        const Window win = window(s, b, i);
        if (win.lo > win.hi) {
          o.setZero();
          continue;
        }
        const int n = win.hi - win.lo + 1;
        const int tap0 = win.lo + s.half_window - (s.q_offset + i);  // tap of key lo
        auto pn = p.head(n);
        pn.noalias() = rows<Dim>(kb, win, D).lazyProduct(CVec<Dim>(q + row * D, D));
        pn = ((pn.array() - pn.maxCoeff()) * scale).exp();
        pn /= pn.sum();
        if (pr) Eigen::Map<Eigen::VectorXf>(pr + tap0, n) = pn;
        pn.array() *= Eigen::Map<const Eigen::ArrayXf>(wj + tap0, n);
        o.noalias() = rows<Dim>(vb, win, D).transpose().lazyProduct(pn);
      }
    }
  }
}

template <int Dim>
void backward(const LlaShape& s, const float* q, const float* k, const float* v, const float* w,
              const float* probs, const float* gout, float* gq, float* gk, float* gv, float* gw) {
  const int D = s.dim, T = 2 * s.half_window + 1;
  const float scale = 1.0f / std::sqrt(float(D));
  Eigen::VectorXf a(T), ds(T);
  for (int j = 0; j < s.joints; ++j) {
    const float* wj = w + long(j) * T;
    float* gwj = gw ? gw + long(j) * T : nullptr;
    for (int b = 0; b < s.batch; ++b) {
      const long seq = long(j) * s.batch + b;
      const float* kb = k + seq * s.k_len * D;
      const float* vb = v + seq * s.k_len * D;
      float* gkb = gk ? gk + seq * s.k_len * D : nullptr;
      float* gvb = gv ? gv + seq * s.k_len * D : nullptr;
      for (int i = 0; i < s.q_len; ++i) {
        const Window win = window(s, b, i);
        if (win.lo > win.hi) continue;
        const long row = seq * s.q_len + i;
        const int n = win.hi - win.lo + 1;
        const int tap0 = win.lo + s.half_window - (s.q_offset + i);
        CVec<Dim> qi(q + row * D, D), go(gout + row * D, D);
        const auto pr = Eigen::Map<const Eigen::ArrayXf>(probs + row * T + tap0, n);
        const auto wt = Eigen::Map<const Eigen::ArrayXf>(wj + tap0, n);
        // out = Σ p_t w_t v_t: a_t = go·v_t, dp_t = w_t a_t; softmax backward
        // ds = p (dp − Σ p dp).
        auto an = a.head(n);
        auto dn = ds.head(n);
        an.noalias() = rows<Dim>(vb, win, D).lazyProduct(go);
        if (gwj) Eigen::Map<Eigen::ArrayXf>(gwj + tap0, n) += pr * an.array();
        if (gvb) rows<Dim>(gvb, win, D).noalias() += (pr * wt).matrix() * go.transpose();
        dn.array() = wt * an.array();
        const float pdp = (pr * dn.array()).sum();
        dn.array() = pr * (dn.array() - pdp) * scale;
        if (gq) Vec<Dim>(gq + row * D, D).noalias() += rows<Dim>(kb, win, D).transpose().lazyProduct(dn);
        if (gkb) rows<Dim>(gkb, win, D).noalias() += dn * qi.transpose();
      }
    }
  }
}

}  // namespace

void lla_forward(const LlaShape& s, const float* q, const float* k, const float* v,
                 const float* w, float* out, float* probs) {
  if (s.dim == 32) return forward<32>(s, q, k, v, w, out, probs);
  if (s.dim == 64) return forward<64>(s, q, k, v, w, out, probs);
  forward<Eigen::Dynamic>(s, q, k, v, w, out, probs);
}

void lla_backward(const LlaShape& s, const float* q, const float* k, const float* v,
                  const float* w, const float* probs, const float* gout, float* gq, float* gk,
                  float* gv, float* gw) {
  if (s.dim == 32) return backward<32>(s, q, k, v, w, probs, gout, gq, gk, gv, gw);
  if (s.dim == 64) return backward<64>(s, q, k, v, w, probs, gout, gq, gk, gv, gw);
  backward<Eigen::Dynamic>(s, q, k, v, w, probs, gout, gq, gk, gv, gw);
}

}  // namespace dancenet::model::kernels
