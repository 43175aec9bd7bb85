// LeakyReLU over raw buffers, the one definition the model's kernels share: applied in place
// after a product, and its backward read from the activation's OUTPUT (slope ≥ 0, so the
// output has the input's sign and the pre-activation need not be kept). Private to src/model.
#pragma once

namespace dancenet::model::kernels {

// y = y > 0 ? y : slope·y over n floats.
inline void leaky_relu_inplace(float* y, long n, float slope) {
  for (long i = 0; i < n; ++i) y[i] = y[i] > 0 ? y[i] : slope * y[i];
}

// d = gy ⊙ LeakyReLU'(·), the derivative read from the output y; n floats each.
inline void leaky_relu_backward(const float* y, const float* gy, float* d, long n, float slope) {
  for (long i = 0; i < n; ++i) d[i] = y[i] > 0 ? gy[i] : slope * gy[i];
}

}  // namespace dancenet::model::kernels
