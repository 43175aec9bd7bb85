// LLA, the fused local-window attention of the MoTrans decoder: per query only the ≤ 2R+1
// in-window keys are scored, so memory and time are O(L·window), never O(L²).
#include "dancenet/model/kernels.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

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

inline float dot(const float* a, const float* b, int n) {
  float acc = 0;
  for (int i = 0; i < n; ++i) acc += a[i] * b[i];
  return acc;
}

}  // namespace

void lla_forward(const LlaShape& s, const float* q, const float* k, const float* v,
                 const float* w, float* out, float* probs) {
  const int D = s.dim, T = 2 * s.half_window + 1;
  const float scale = 1.0f / std::sqrt(float(D));
  std::vector<float> p(T);
  for (int j = 0; j < s.joints; ++j) {
    const float* wj = w + long(j) * T;
    for (int b = 0; b < s.batch; ++b) {
      const long seq = long(j) * s.batch + b;
      const float* kb = k + seq * s.k_len * D;
      const float* vb = v + seq * s.k_len * D;
      for (int i = 0; i < s.q_len; ++i) {
        const long row = seq * s.q_len + i;
        const float* qi = q + row * D;
        float* o = out + row * D;
        std::fill(o, o + D, 0.0f);
        float* pr = probs ? probs + row * T : nullptr;
        if (pr) std::fill(pr, pr + T, 0.0f);
        const Window win = window(s, b, i);
        if (win.lo > win.hi) continue;
        const int base = s.half_window - (s.q_offset + i);  // tap = t + base
        float mx = -INFINITY;
        for (int t = win.lo; t <= win.hi; ++t) {
          p[t + base] = dot(qi, kb + long(t) * D, D) * scale;
          mx = std::max(mx, p[t + base]);
        }
        float sum = 0;
        for (int t = win.lo; t <= win.hi; ++t) sum += (p[t + base] = std::exp(p[t + base] - mx));
        const float inv = 1.0f / sum;
        for (int t = win.lo; t <= win.hi; ++t) {
          const float pt = p[t + base] * inv;
          if (pr) pr[t + base] = pt;
          const float c = pt * wj[t + base];
          const float* vt = vb + long(t) * D;
          for (int d = 0; d < D; ++d) o[d] += c * vt[d];
        }
      }
    }
  }
}

void lla_backward(const LlaShape& s, const float* q, const float* k, const float* v,
                  const float* w, const float* probs, const float* gout, float* gq, float* gk,
                  float* gv, float* gw) {
  const int D = s.dim, T = 2 * s.half_window + 1;
  const float scale = 1.0f / std::sqrt(float(D));
  std::vector<float> ds(T);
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
        const float* qi = q + row * D;
        const float* go = gout + row * D;
        const float* pr = probs + row * T;
        const int base = s.half_window - (s.q_offset + i);
        // out = Σ p_t w_t v_t: dp_t = w_t (go·v_t); softmax backward ds = p (dp − Σ p dp).
        float pdp = 0;
        for (int t = win.lo; t <= win.hi; ++t) {
          const int o = t + base;
          const float a = dot(go, vb + long(t) * D, D);
          if (gwj) gwj[o] += pr[o] * a;
          ds[o] = wj[o] * a;
          pdp += pr[o] * ds[o];
          if (gvb) {
            const float c = pr[o] * wj[o];
            float* gvt = gvb + long(t) * D;
            for (int d = 0; d < D; ++d) gvt[d] += c * go[d];
          }
        }
        float* gqi = gq ? gq + row * D : nullptr;
        for (int t = win.lo; t <= win.hi; ++t) {
          const int o = t + base;
          const float g = pr[o] * (ds[o] - pdp) * scale;
          if (gqi) {
            const float* kt = kb + long(t) * D;
            for (int d = 0; d < D; ++d) gqi[d] += g * kt[d];
          }
          if (gkb) {
            float* gkt = gkb + long(t) * D;
            for (int d = 0; d < D; ++d) gkt[d] += g * qi[d];
          }
        }
      }
    }
  }
}

}  // namespace dancenet::model::kernels
