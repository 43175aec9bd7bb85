// Layer norm over the last dimension with per-joint affine parameters (J = 1: the
// encoder's ordinary LayerNorm).
#include "dancenet/model/kernels.hpp"

#include "eigen_maps.hpp"

#include <cmath>

namespace dancenet::model::kernels {
namespace {

// Rows are short (the decoder's D = 32 or 64 per joint), so the kernels are compiled for
// those sizes too: with the length fixed, Eigen unrolls each row's reductions instead of
// running its general loops with their set-up and remainder handling per row.
template <int Dim>
using Row = Eigen::Map<Eigen::Array<float, 1, Dim>>;
template <int Dim>
using CRow = Eigen::Map<const Eigen::Array<float, 1, Dim>>;

template <int Dim>
void forward(const NormShape& s, const float* x, const float* gamma, const float* beta, float* y,
             float* mean, float* rstd) {
  const int D = s.dim;
  for (int j = 0; j < s.joints; ++j) {
    const CRow<Dim> g(gamma + long(j) * D, D), be(beta + long(j) * D, D);
    for (int n = 0; n < s.rows; ++n) {
      const long r = long(j) * s.rows + n;
      const CRow<Dim> X(x + r * D, D);
      const float m = X.sum() / D;
      const float var = (X - m).square().sum() / D;
      const float rs = 1.0f / std::sqrt(var + s.eps);
      Row<Dim>(y + r * D, D) = (X - m) * rs * g + be;
      if (mean) mean[r] = m;
      if (rstd) rstd[r] = rs;
    }
  }
}

template <int Dim>
void backward(const NormShape& s, const float* x, const float* gamma, const float* mean,
              const float* rstd, const float* gy, float* gx, float* ggamma, float* gbeta,
              Overwrite overwrite) {
  const int D = s.dim;
  // Through Eigen arrays, so that the two row sums vectorise (a plain float loop would
  // not: the compiler may not reassociate the additions).
  Eigen::Array<float, 1, Dim> xh(D), d(D);
  for (int j = 0; j < s.joints; ++j) {
    const CRow<Dim> g(gamma + long(j) * D, D);
    // γ and β gradients sum over rows: a fresh one ([D] per joint) is zeroed first.
    if (ggamma && overwrite.w) Row<Dim>(ggamma + long(j) * D, D).setZero();
    if (gbeta && overwrite.b) Row<Dim>(gbeta + long(j) * D, D).setZero();
    for (int n = 0; n < s.rows; ++n) {
      const long r = long(j) * s.rows + n;
      const CRow<Dim> dy(gy + r * D, D);
      xh = (CRow<Dim>(x + r * D, D) - mean[r]) * rstd[r];
      if (ggamma) Row<Dim>(ggamma + long(j) * D, D) += dy * xh;
      if (gbeta) Row<Dim>(gbeta + long(j) * D, D) += dy;
      if (gx) {
        d = dy * g;  // Σ dy·γ and Σ dy·γ·x̂ over the row
        const float a = d.sum() / D, c = (d * xh).sum() / D;
        Row<Dim> dx(gx + r * D, D);
        if (overwrite.x)
          dx = rstd[r] * (d - a - xh * c);
        else
          dx += rstd[r] * (d - a - xh * c);
      }
    }
  }
}

}  // namespace

void layer_norm_forward(const NormShape& s, const float* x, const float* gamma,
                        const float* beta, float* y, float* mean, float* rstd) {
  if (s.dim == 32) return forward<32>(s, x, gamma, beta, y, mean, rstd);
  if (s.dim == 64) return forward<64>(s, x, gamma, beta, y, mean, rstd);
  forward<Eigen::Dynamic>(s, x, gamma, beta, y, mean, rstd);
}

void layer_norm_backward(const NormShape& s, const float* x, const float* gamma,
                         const float* mean, const float* rstd, const float* gy, float* gx,
                         float* ggamma, float* gbeta, Overwrite overwrite) {
  if (s.dim == 32) return backward<32>(s, x, gamma, mean, rstd, gy, gx, ggamma, gbeta, overwrite);
  if (s.dim == 64) return backward<64>(s, x, gamma, mean, rstd, gy, gx, ggamma, gbeta, overwrite);
  backward<Eigen::Dynamic>(s, x, gamma, mean, rstd, gy, gx, ggamma, gbeta, overwrite);
}

}  // namespace dancenet::model::kernels
