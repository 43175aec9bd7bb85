// Layer norm over the last dimension with per-joint affine parameters (J = 1: the
// encoder's ordinary LayerNorm).
#include "dancenet/model/kernels.hpp"

#include "eigen_maps.hpp"

#include <cmath>

namespace dancenet::model::kernels {

void layer_norm_forward(const NormShape& s, const float* x, const float* gamma,
                        const float* beta, float* y, float* mean, float* rstd) {
  const int D = s.dim;
  for (int j = 0; j < s.joints; ++j) {
    const float* g = gamma + long(j) * D;
    const float* be = beta + long(j) * D;
    for (int n = 0; n < s.rows; ++n) {
      const long r = long(j) * s.rows + n;
      const float* xr = x + r * D;
      float* yr = y + r * D;
      const auto X = CVecMap(xr, D).array();
      const float m = X.sum() / D;
      const float var = (X - m).square().sum() / D;
      const float rs = 1.0f / std::sqrt(var + s.eps);
      VecMap(yr, D).array() = (X - m) * rs * CVecMap(g, D).array() + CVecMap(be, D).array();
      if (mean) mean[r] = m;
      if (rstd) rstd[r] = rs;
    }
  }
}

void layer_norm_backward(const NormShape& s, const float* x, const float* gamma,
                         const float* mean, const float* rstd, const float* gy, float* gx,
                         float* ggamma, float* gbeta, Overwrite overwrite) {
  const int D = s.dim;
  // Per row through Eigen arrays, so that the two row sums vectorise (a plain float loop
  // would not: the compiler may not reassociate the additions).
  Eigen::ArrayXf xh(D), d(D);
  for (int j = 0; j < s.joints; ++j) {
    const auto g = CVecMap(gamma + long(j) * D, D).array();
    // γ and β gradients sum over rows: a fresh one ([D] per joint) is zeroed first.
    if (ggamma && overwrite.w) VecMap(ggamma + long(j) * D, D).setZero();
    if (gbeta && overwrite.b) VecMap(gbeta + long(j) * D, D).setZero();
    for (int n = 0; n < s.rows; ++n) {
      const long r = long(j) * s.rows + n;
      const auto dy = CVecMap(gy + r * D, D).array();
      xh = (CVecMap(x + r * D, D).array() - mean[r]) * rstd[r];
      if (ggamma) VecMap(ggamma + long(j) * D, D).array() += dy * xh.transpose();
      if (gbeta) VecMap(gbeta + long(j) * D, D).array() += dy;
      if (gx) {
        d = (dy * g).transpose();  // Σ dy·γ and Σ dy·γ·x̂ over the row
        const float a = d.sum() / D, c = (d * xh).sum() / D;
        auto dx = VecMap(gx + r * D, D).array();
        if (overwrite.x)
          dx = rstd[r] * (d - a - xh * c).transpose();
        else
          dx += rstd[r] * (d - a - xh * c).transpose();
      }
    }
  }
}

}  // namespace dancenet::model::kernels
