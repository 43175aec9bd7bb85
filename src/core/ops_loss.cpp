// Losses reduced to a scalar mean: MSE and binary cross-entropy with logits.
#include "dancenet/core/autograd.hpp"
#include "dancenet/core/ops.hpp"

#include "kernels.hpp"

#include <cmath>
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

// mean(max(z, 0) − z t + log(1 + exp(−|z|))), the stable form of
// −[t log σ(z) + (1 − t) log(1 − σ(z))]: [...] × [...] → {}
Tensor bce_with_logits(const Tensor& logits, const Tensor& target) {
  same_shape(logits, target, "bce_with_logits");
  const int64_t n = logits.numel();
  const float* pz = logits.data();
  const float* pt = target.data();
  double acc = 0;
  for (int64_t i = 0; i < n; ++i) {
    const float z = pz[i];
    acc += std::max(z, 0.0f) - z * pt[i] + std::log1p(std::exp(-std::abs(z)));
  }
  Tensor out = Tensor::scalar(static_cast<float>(acc / n));
  if (!needs_grad({&logits, &target})) return out;
  // d z = (σ(z) − t) / n · g, d t = −z / n · g
  return record(out, "bce_with_logits", {logits, target},
                [logits, target, n](const Tensor& g, std::vector<Tensor>& grads) {
                  const float k = g.item() / static_cast<float>(n);
                  const float* pz = logits.data();
                  const float* pt = target.data();
                  float* gz = grads[0].defined() ? grads[0].data() : nullptr;
                  float* gt = grads[1].defined() ? grads[1].data() : nullptr;
                  for (int64_t i = 0; i < n; ++i) {
                    const float z = pz[i];
                    // σ(z) without overflow for large |z|
                    const float e = std::exp(-std::abs(z));
                    const float sig = z >= 0 ? 1.0f / (1.0f + e) : e / (1.0f + e);
                    if (gz) gz[i] += k * (sig - pt[i]);
                    if (gt) gt[i] -= k * z;
                  }
                });
}

}  // namespace dancenet::core
