// Shape ops that move values: transpose of two axes, concat, narrow (slice along any axis;
// split is built on it) and index_select. Each backward routes gradients back along the
// same index map its forward used.
#include "dancenet/core/autograd.hpp"
#include "dancenet/core/ops.hpp"

#include "kernels.hpp"

#include <array>
#include <cstring>
#include <stdexcept>

#include "axis_split.hpp"

namespace dancenet::core {
namespace {

// Visits the output of a two-axis transpose in row-major order with the matching input
// offset: fn(out_index, in_index).
template <class Fn>
void for_each_transposed(const Shape& in_shape, int a0, int a1, Fn&& fn) {
  std::array<int64_t, 4> dims{1, 1, 1, 1}, in_stride{0, 0, 0, 0};
  const int nd = static_cast<int>(in_shape.size());
  const int pad = 4 - nd;
  std::array<int64_t, 4> stride{};
  int64_t s = 1;
  for (int k = nd - 1; k >= 0; --k) {
    stride[k] = s;
    s *= in_shape[k];
  }
  for (int k = 0; k < nd; ++k) {
    const int src = k == a0 ? a1 : k == a1 ? a0 : k;  // output axis k reads input axis src
    dims[pad + k] = in_shape[src];
    in_stride[pad + k] = stride[src];
  }
  int64_t o = 0;
  for (int64_t i0 = 0; i0 < dims[0]; ++i0)
    for (int64_t i1 = 0; i1 < dims[1]; ++i1)
      for (int64_t i2 = 0; i2 < dims[2]; ++i2) {
        int64_t base = i0 * in_stride[0] + i1 * in_stride[1] + i2 * in_stride[2];
        for (int64_t i3 = 0; i3 < dims[3]; ++i3, ++o) fn(o, base + i3 * in_stride[3]);
      }
}

}  // namespace

// [.., a, .., b, ..] → [.., b, .., a, ..]
Tensor transpose(const Tensor& x, int axis0, int axis1) {
  const int a0 = normalize_axis(axis0, x.shape(), "transpose");
  const int a1 = normalize_axis(axis1, x.shape(), "transpose");
  Shape shape = x.shape();
  std::swap(shape[a0], shape[a1]);
  Tensor out = Tensor::empty(shape);
  const float* px = x.data();
  float* po = out.data();
  for_each_transposed(x.shape(), a0, a1, [&](int64_t o, int64_t i) { po[o] = px[i]; });
  if (!needs_grad({&x})) return out;
  return record(out, "transpose", {x}, [shape = x.shape(), a0, a1](const Tensor& g, std::vector<Tensor>& grads) {
    const float* pg = g.data();
    float* gx = grads[0].data();
    for_each_transposed(shape, a0, a1, [&](int64_t o, int64_t i) { gx[i] += pg[o]; });
  });
}

// [.., n_k, ..] for each part → [.., Σ n_k, ..]; all other dims equal.
Tensor concat(const std::vector<Tensor>& parts, int axis_in) {
  if (parts.empty()) throw ShapeError("concat: no tensors");
  const Shape& first = parts[0].shape();
  const int axis = normalize_axis(axis_in, first, "concat");
  auto mismatch = [&] {
    std::string msg = "concat: along axis " + std::to_string(axis_in) + " the other dims must match, got";
    for (const Tensor& p : parts) msg += " " + shape_str(p.shape());
    throw ShapeError(msg);
  };
  Shape shape = first;
  shape[axis] = 0;
  for (const Tensor& p : parts) {
    Shape s = p.shape();
    if (s.size() != first.size()) mismatch();
    shape[axis] += s[axis];
    s[axis] = first[axis];
    if (s != first) mismatch();
  }
  Tensor out = Tensor::empty(shape);
  const AxisSplit o = split_at(shape, axis);
  std::vector<int64_t> offsets;  // each part's start along the axis
  int64_t at = 0;
  for (const Tensor& p : parts) {
    const AxisSplit s = split_at(p.shape(), axis);
    const int64_t run = s.n * s.inner;
    const float* src = p.data();
    float* dst = out.data() + at * o.inner;
    for (int64_t r = 0; r < o.outer; ++r) std::memcpy(dst + r * o.n * o.inner, src + r * run, sizeof(float) * run);
    offsets.push_back(at);
    at += s.n;
  }
  bool any = false;
  for (const Tensor& p : parts) any = any || needs_grad({&p});
  if (!any) return out;
  std::vector<int64_t> sizes;
  for (const Tensor& p : parts) sizes.push_back(p.shape()[axis]);
  return record(out, "concat", parts, [o, offsets, sizes](const Tensor& g, std::vector<Tensor>& grads) {
    for (size_t k = 0; k < grads.size(); ++k) {
      if (!grads[k].defined()) continue;
      const int64_t run = sizes[k] * o.inner;
      float* gp = grads[k].data();
      const float* src = g.data() + offsets[k] * o.inner;
      for (int64_t r = 0; r < o.outer; ++r)
        for (int64_t i = 0; i < run; ++i) gp[r * run + i] += src[r * o.n * o.inner + i];
    }
  });
}

// [.., n, ..] → [.., length, ..]: indices [start, start + length) of `axis` (a copy).
Tensor narrow(const Tensor& x, int axis_in, int64_t start, int64_t length) {
  const int axis = normalize_axis(axis_in, x.shape(), "narrow");
  const AxisSplit s = split_at(x.shape(), axis);
  if (start < 0 || length < 0 || start + length > s.n)
    throw ShapeError("narrow: [" + std::to_string(start) + ", " + std::to_string(start + length) +
                                ") out of range for axis " + std::to_string(axis_in) + " of shape " +
                                shape_str(x.shape()));
  Shape shape = x.shape();
  shape[axis] = length;
  Tensor out = Tensor::empty(shape);
  const int64_t run = length * s.inner;
  for (int64_t r = 0; r < s.outer; ++r)
    std::memcpy(out.data() + r * run, x.data() + (r * s.n + start) * s.inner, sizeof(float) * run);
  if (!needs_grad({&x})) return out;
  return record(out, "narrow", {x}, [s, start, run](const Tensor& g, std::vector<Tensor>& grads) {
    const float* pg = g.data();
    float* gx = grads[0].data();
    for (int64_t r = 0; r < s.outer; ++r) {
      float* dst = gx + (r * s.n + start) * s.inner;
      for (int64_t i = 0; i < run; ++i) dst[i] += pg[r * run + i];
    }
  });
}

std::vector<Tensor> split(const Tensor& x, const std::vector<int64_t>& sizes, int axis) {
  const int a = normalize_axis(axis, x.shape(), "split");
  int64_t total = 0;
  for (int64_t n : sizes) total += n;
  if (total != x.shape()[a])
    throw ShapeError("split: sizes add up to " + std::to_string(total) + ", axis " + std::to_string(axis) +
                                " of shape " + shape_str(x.shape()) + " has " + std::to_string(x.shape()[a]));
  std::vector<Tensor> out;
  int64_t at = 0;
  for (int64_t n : sizes) {
    out.push_back(narrow(x, a, at, n));
    at += n;
  }
  return out;
}

// [.., n, ..] → [.., indices.size(), ..]: out[.., k, ..] = x[.., indices[k], ..].
Tensor index_select(const Tensor& x, int axis_in, const std::vector<int64_t>& indices) {
  const int axis = normalize_axis(axis_in, x.shape(), "index_select");
  const AxisSplit s = split_at(x.shape(), axis);
  for (int64_t i : indices)
    if (i < 0 || i >= s.n)
      throw ShapeError("index_select: index " + std::to_string(i) + " out of range for axis " +
                                  std::to_string(axis_in) + " of shape " + shape_str(x.shape()));
  Shape shape = x.shape();
  const int64_t m = static_cast<int64_t>(indices.size());
  shape[axis] = m;
  Tensor out = Tensor::empty(shape);
  for (int64_t r = 0; r < s.outer; ++r)
    for (int64_t k = 0; k < m; ++k)
      std::memcpy(out.data() + (r * m + k) * s.inner, x.data() + (r * s.n + indices[k]) * s.inner,
                  sizeof(float) * s.inner);
  if (!needs_grad({&x})) return out;
  // Repeated indices add up; the loop order is fixed, so sums are deterministic.
  return record(out, "index_select", {x}, [s, indices, m](const Tensor& g, std::vector<Tensor>& grads) {
    const float* pg = g.data();
    float* gx = grads[0].data();
    for (int64_t r = 0; r < s.outer; ++r)
      for (int64_t k = 0; k < m; ++k) {
        float* dst = gx + (r * s.n + indices[k]) * s.inner;
        const float* src = pg + (r * m + k) * s.inner;
        for (int64_t i = 0; i < s.inner; ++i) dst[i] += src[i];
      }
  });
}

}  // namespace dancenet::core
