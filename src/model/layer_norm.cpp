// Layer norm over the last dimension with per-joint affine parameters (J = 1: the
// encoder's ordinary LayerNorm).
#include "dancenet/model/kernels.hpp"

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
      float m = 0;
      for (int i = 0; i < D; ++i) m += xr[i];
      m /= D;
      float var = 0;
      for (int i = 0; i < D; ++i) var += (xr[i] - m) * (xr[i] - m);
      const float rs = 1.0f / std::sqrt(var / D + s.eps);
      for (int i = 0; i < D; ++i) yr[i] = (xr[i] - m) * rs * g[i] + be[i];
      if (mean) mean[r] = m;
      if (rstd) rstd[r] = rs;
    }
  }
}

void layer_norm_backward(const NormShape& s, const float* x, const float* gamma,
                         const float* mean, const float* rstd, const float* gy, float* gx,
                         float* ggamma, float* gbeta) {
  const int D = s.dim;
  for (int j = 0; j < s.joints; ++j) {
    const float* g = gamma + long(j) * D;
    for (int n = 0; n < s.rows; ++n) {
      const long r = long(j) * s.rows + n;
      const float* xr = x + r * D;
      const float* gyr = gy + r * D;
      const float m = mean[r], rs = rstd[r];
      float sum_g = 0, sum_gx = 0;  // Σ dy·γ and Σ dy·γ·x̂
      for (int i = 0; i < D; ++i) {
        const float xh = (xr[i] - m) * rs;
        const float d = gyr[i] * g[i];
        sum_g += d;
        sum_gx += d * xh;
        if (ggamma) ggamma[long(j) * D + i] += gyr[i] * xh;
        if (gbeta) gbeta[long(j) * D + i] += gyr[i];
      }
      if (gx) {
        float* gxr = gx + r * D;
        const float a = sum_g / D, c = sum_gx / D;
        for (int i = 0; i < D; ++i) {
          const float xh = (xr[i] - m) * rs;
          gxr[i] += rs * (gyr[i] * g[i] - a - xh * c);
        }
      }
    }
  }
}

}  // namespace dancenet::model::kernels
