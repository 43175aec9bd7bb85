// Reductions: sum and mean over one axis or over everything. Each output element is summed
// by one thread in a fixed order, so results do not depend on the thread count.
#include "dancenet/core/autograd.hpp"
#include "dancenet/core/ops.hpp"

#include "kernels.hpp"

#include <cstring>

#include "axis_split.hpp"

namespace dancenet::core {
namespace {

Tensor reduce_axis(const Tensor& a, int axis_in, bool keepdim, bool average, const char* name) {
  const int axis = normalize_axis(axis_in, a.shape(), name);
  const AxisSplit s = split_at(a.shape(), axis);
  Shape shape = a.shape();
  if (keepdim)
    shape[axis] = 1;
  else
    shape.erase(shape.begin() + axis);
  Tensor out = Tensor::zeros(shape);
  const float scale = average ? 1.0f / static_cast<float>(s.n) : 1.0f;
  const float* pa = a.data();
  float* po = out.data();
  parallel_for(s.outer, s.n * s.inner, [&](int64_t o) {
    float* dst = po + o * s.inner;
    for (int64_t k = 0; k < s.n; ++k) {
      const float* src = pa + (o * s.n + k) * s.inner;
      for (int64_t i = 0; i < s.inner; ++i) dst[i] += src[i];
    }
    if (average)
      for (int64_t i = 0; i < s.inner; ++i) dst[i] *= scale;
  });
  if (!needs_grad({&a})) return out;
  // d a[o, k, i] += d out[o, i] * scale
  return record(out, name, {a}, [s, scale](const Tensor& g, std::vector<Tensor>& grads) {
    const float* pg = g.data();
    float* ga = grads[0].data();
    parallel_for(s.outer, s.n * s.inner, [&](int64_t o) {
      const float* src = pg + o * s.inner;
      for (int64_t k = 0; k < s.n; ++k) {
        float* dst = ga + (o * s.n + k) * s.inner;
        for (int64_t i = 0; i < s.inner; ++i) dst[i] += src[i] * scale;
      }
    });
  });
}

// Sum of all values in double, over fixed blocks (so any thread count gives the same bits).
double total(const float* p, int64_t n) {
  constexpr int64_t kBlock = 4096;
  const int64_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<double> part(blocks, 0.0);
  parallel_for(blocks, kBlock, [&](int64_t b) {
    double acc = 0;
    for (int64_t i = b * kBlock, e = std::min(n, (b + 1) * kBlock); i < e; ++i) acc += p[i];
    part[b] = acc;
  });
  double t = 0;
  for (double v : part) t += v;
  return t;
}

Tensor reduce_all(const Tensor& a, bool average, const char* name) {
  const int64_t n = a.numel();
  const double scale = average ? 1.0 / static_cast<double>(n) : 1.0;
  Tensor out = Tensor::scalar(static_cast<float>(total(a.data(), n) * scale));
  if (!needs_grad({&a})) return out;
  // d a[i] += d out * scale
  return record(out, name, {a}, [scale](const Tensor& g, std::vector<Tensor>& grads) {
    const float v = g.data()[0] * static_cast<float>(scale);
    float* ga = grads[0].data();
    const int64_t n = grads[0].numel();
    parallel_chunks(n, [&](int64_t s, int64_t e) {
      for (int64_t i = s; i < e; ++i) ga[i] += v;
    });
  });
}

}  // namespace

Tensor sum(const Tensor& a, int axis, bool keepdim) { return reduce_axis(a, axis, keepdim, false, "sum"); }
Tensor mean(const Tensor& a, int axis, bool keepdim) { return reduce_axis(a, axis, keepdim, true, "mean"); }
Tensor sum_all(const Tensor& a) { return reduce_all(a, false, "sum_all"); }
Tensor mean_all(const Tensor& a) { return reduce_all(a, true, "mean_all"); }

}  // namespace dancenet::core
