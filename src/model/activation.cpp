// LeakyReLU / ReLU forward and backward over flat buffers.
#include "dancenet/model/kernels.hpp"

namespace dancenet::model::kernels {

void leaky_relu_forward(long n, float slope, const float* x, float* y) {
  for (long i = 0; i < n; ++i) y[i] = x[i] > 0 ? x[i] : slope * x[i];
}

void leaky_relu_backward(long n, float slope, const float* y, const float* gy, float* gx) {
  for (long i = 0; i < n; ++i) gx[i] += y[i] > 0 ? gy[i] : slope * gy[i];
}

}  // namespace dancenet::model::kernels
