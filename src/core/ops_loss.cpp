// The mean-squared-error loss reduced to a scalar {} (the GAN's BCE is the model's op).
#include "dancenet/core/autograd.hpp"
#include "dancenet/core/ops.hpp"

#include "kernels.hpp"

#include <stdexcept>

namespace dancenet::core {
namespace {

void same_shape(const Tensor& a, const Tensor& b, const char* what) {
  if (a.shape() != b.shape())
    throw ShapeError(std::string(what) + ": shapes " + shape_str(a.shape()) + " and " +
                                shape_str(b.shape()) + " differ");
  if (a.numel() == 0) throw ShapeError(std::string(what) + ": empty input");
}

}  // namespace

// mean((a - b)²) over all elements: [...] × [...] → {}
Tensor mse_loss(const Tensor& a, const Tensor& b) {
  same_shape(a, b, "mse_loss");
  const int64_t n = a.numel();
  const float* pa = a.data();
  const float* pb = b.data();
  double acc = 0;
  for (int64_t i = 0; i < n; ++i) {
    const double e = static_cast<double>(pa[i]) - pb[i];
    acc += e * e;
  }
  Tensor out = Tensor::scalar(static_cast<float>(acc / n));
  if (!needs_grad({&a, &b})) return out;
  // d a = 2 (a - b) / n · g, d b = −d a
  return record(out, "mse_loss", {a, b}, [a, b, n](const Tensor& g, std::vector<Tensor>& grads) {
    const float k = 2.0f * g.item() / static_cast<float>(n);
    const float* pa = a.data();
    const float* pb = b.data();
    float* ga = grads[0].defined() ? grads[0].data() : nullptr;
    float* gb = grads[1].defined() ? grads[1].data() : nullptr;
    for (int64_t i = 0; i < n; ++i) {
      const float e = k * (pa[i] - pb[i]);
      if (ga) ga[i] += e;
      if (gb) gb[i] -= e;
    }
  });
}

}  // namespace dancenet::core
