// The Tensor handle: construction, accessors, views (reshape, slice), detach/clone.
#include "dancenet/core/tensor.hpp"

#include "allocator.hpp"
#include "tensor_impl.hpp"

#include <cstdlib>
#include <cstring>
#include <new>
#include <sstream>
#include <stdexcept>

namespace dancenet::core {

std::string shape_str(const Shape& shape) {
  std::ostringstream s;
  s << '[';
  for (size_t i = 0; i < shape.size(); ++i) s << (i ? ", " : "") << shape[i];
  s << ']';
  return s.str();
}

int64_t shape_numel(const Shape& shape) {
  if (shape.size() > kMaxDims)
    throw ShapeError("tensor: shape " + shape_str(shape) + " has more than 4 dims");
  int64_t n = 1;
  for (int64_t d : shape) {
    if (d < 0) throw ShapeError("tensor: negative dim in shape " + shape_str(shape));
    n *= d;
  }
  return n;
}

int normalize_axis(int axis, const Shape& shape, const char* what) {
  const int nd = static_cast<int>(shape.size());
  const int a = axis < 0 ? axis + nd : axis;
  if (a < 0 || a >= nd)
    throw ShapeError(std::string(what) + ": axis " + std::to_string(axis) + " out of range for shape " +
                                shape_str(shape));
  return a;
}

Storage::Storage(int64_t n) : size(n) {
  ptr = static_cast<float*>(storage_alloc(static_cast<size_t>(n) * sizeof(float)));
}

Storage::~Storage() {
  if (owned) storage_free(ptr, static_cast<size_t>(size) * sizeof(float));
}

std::shared_ptr<TensorImpl> make_impl(const Shape& shape) {
  auto impl = std::make_shared<TensorImpl>();
  impl->numel = shape_numel(shape);
  impl->shape = shape;
  impl->storage = std::make_shared<Storage>(impl->numel);
  impl->data = impl->storage->ptr;
  return impl;
}

std::shared_ptr<TensorImpl> make_view_impl(const TensorImpl& base, float* data, const Shape& shape) {
  auto impl = std::make_shared<TensorImpl>();
  impl->numel = shape_numel(shape);
  impl->shape = shape;
  impl->storage = base.storage;
  impl->data = data;
  return impl;
}

namespace {
TensorImpl& need(const std::shared_ptr<TensorImpl>& impl, const char* what) {
  if (!impl) throw std::logic_error(std::string("tensor: ") + what + " on an undefined tensor");
  return *impl;
}
}  // namespace

Tensor::Tensor() = default;

Tensor Tensor::empty(const Shape& shape) { return Tensor(make_impl(shape)); }

Tensor Tensor::full(const Shape& shape, float value) {
  Tensor t = empty(shape);
  std::fill(t.data(), t.data() + t.numel(), value);
  return t;
}

Tensor Tensor::zeros(const Shape& shape) {
  Tensor t = empty(shape);
  std::memset(t.data(), 0, sizeof(float) * t.numel());
  return t;
}

Tensor Tensor::ones(const Shape& shape) { return full(shape, 1.0f); }
Tensor Tensor::scalar(float value) { return full({}, value); }

Tensor Tensor::from_vector(std::vector<float> values, const Shape& shape) {
  const int64_t n = shape_numel(shape);
  if (static_cast<int64_t>(values.size()) != n)
    throw ShapeError("Tensor::from_vector: " + std::to_string(values.size()) + " values for shape " +
                                shape_str(shape));
  Tensor t = empty(shape);
  std::memcpy(t.data(), values.data(), sizeof(float) * n);
  return t;
}

const Shape& Tensor::shape() const { return need(impl_, "shape()").shape; }
int Tensor::ndim() const { return static_cast<int>(shape().size()); }
int64_t Tensor::dim(int axis) const { return shape()[normalize_axis(axis, shape(), "Tensor::dim")]; }
int64_t Tensor::numel() const { return need(impl_, "numel()").numel; }
float* Tensor::data() { return need(impl_, "data()").data; }
const float* Tensor::data() const { return need(impl_, "data()").data; }

float Tensor::item() const {
  if (numel() != 1)
    throw ShapeError("Tensor::item: tensor of shape " + shape_str(shape()) + " is not a single value");
  return impl_->data[0];
}

std::vector<float> Tensor::to_vector() const { return std::vector<float>(data(), data() + numel()); }

bool Tensor::requires_grad() const {
  const TensorImpl& t = need(impl_, "requires_grad()");
  return t.requires_grad || t.node != nullptr;
}

Tensor& Tensor::requires_grad_(bool on) {
  TensorImpl& t = need(impl_, "requires_grad_()");
  if (t.node)
    throw std::logic_error(std::string("Tensor::requires_grad_: only leaves can change it; this "
                                       "tensor comes from op '") +
                           t.node->op + "'");
  t.requires_grad = on;
  return *this;
}

Tensor Tensor::grad() const { return need(impl_, "grad()").grad; }
void Tensor::zero_grad() { need(impl_, "zero_grad()").grad = Tensor(); }

const char* Tensor::op() const {
  const TensorImpl& t = need(impl_, "op()");
  return t.node ? t.node->op : "leaf";
}

bool Tensor::is_leaf() const { return need(impl_, "is_leaf()").node == nullptr; }

Tensor Tensor::detach() const {
  const TensorImpl& t = need(impl_, "detach()");
  return Tensor(make_view_impl(t, t.data, t.shape));
}

Tensor Tensor::clone() const {
  Tensor c = empty(shape());
  std::memcpy(c.data(), data(), sizeof(float) * numel());
  return c;
}

Tensor Tensor::reshape(const Shape& shape_in) const {
  const TensorImpl& t = need(impl_, "reshape()");
  Shape shape = shape_in;
  int infer = -1;
  int64_t known = 1;
  for (size_t i = 0; i < shape.size(); ++i) {
    if (shape[i] == -1) {
      if (infer >= 0) throw ShapeError("reshape: more than one -1 in " + shape_str(shape_in));
      infer = static_cast<int>(i);
    } else {
      if (shape[i] < 0) throw ShapeError("reshape: bad shape " + shape_str(shape_in));
      known *= shape[i];
    }
  }
  if (infer >= 0) {
    if (known == 0 || t.numel % known != 0)
      throw ShapeError("reshape: cannot reshape " + shape_str(t.shape) + " to " + shape_str(shape_in));
    shape[infer] = t.numel / known;
  }
  if (shape_numel(shape) != t.numel)
    throw ShapeError("reshape: cannot reshape " + shape_str(t.shape) + " (" + std::to_string(t.numel) +
                                " values) to " + shape_str(shape_in));
  Tensor out(make_view_impl(t, t.data, shape));
  if (!needs_grad({this})) return out;
  // d in = d out, read in the input's shape (same values, same order).
  return record(out, "reshape", {*this}, [](const Tensor& g, std::vector<Tensor>& grads) {
    float* gi = grads[0].data();
    const float* go = g.data();
    for (int64_t i = 0, n = g.numel(); i < n; ++i) gi[i] += go[i];
  });
}

Tensor Tensor::slice(int64_t begin, int64_t end) const {
  const TensorImpl& t = need(impl_, "slice()");
  if (t.shape.empty()) throw ShapeError("slice: cannot slice a scalar");
  const int64_t rows = t.shape[0];
  if (begin < 0 || end < begin || end > rows)
    throw ShapeError("slice: rows [" + std::to_string(begin) + ", " + std::to_string(end) +
                                ") out of range for shape " + shape_str(t.shape));
  const int64_t row = rows ? t.numel / rows : 0;
  Shape shape = t.shape;
  shape[0] = end - begin;
  Tensor out(make_view_impl(t, t.data + begin * row, shape));
  if (!needs_grad({this})) return out;
  // [rows, ...] → [end-begin, ...]: d in[begin:end] += d out.
  return record(out, "slice", {*this}, [begin, row](const Tensor& g, std::vector<Tensor>& grads) {
    float* gi = grads[0].data() + begin * row;
    const float* go = g.data();
    for (int64_t i = 0, n = g.numel(); i < n; ++i) gi[i] += go[i];
  });
}

}  // namespace dancenet::core
