// The Tensor handle of dancenet's core: a float32, row-major, contiguous array of up to
// four dimensions, with the autograd bookkeeping (requires_grad, grad, producing node).
//
// A Tensor is a cheap handle: copying it shares the same array (like a PyTorch tensor or
// a shared_ptr). Views made by reshape() and slice() share storage with their base and
// record themselves in the autograd graph, so gradients flow back through them.
// Math on tensors lives in ops.hpp; how ops record gradients lives in autograd.hpp.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace dancenet::core {

using Shape = std::vector<int64_t>;  // up to 4 dims, row-major, contiguous

inline constexpr int kMaxDims = 4;

// The one exception type for tensors of the wrong shape, thrown by every op of core and of
// the model ("op: what is wrong"). A std::runtime_error, as all bad input is.
struct ShapeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// "[2, 3, 4]", for error messages.
std::string shape_str(const Shape& shape);
// Product of the dims (1 for a scalar shape {}); throws on a negative dim or > kMaxDims dims.
int64_t shape_numel(const Shape& shape);

struct TensorImpl;  // defined in autograd.hpp's companion internals (src/core)

class Tensor {
 public:
  Tensor();  // undefined: defined() == false

  // New tensors (requires_grad off). empty() leaves the values uninitialised.
  static Tensor empty(const Shape& shape);
  static Tensor zeros(const Shape& shape);
  static Tensor ones(const Shape& shape);
  static Tensor full(const Shape& shape, float value);
  static Tensor scalar(float value);  // shape {}
  // Takes `values` (row-major); throws if its size does not match the shape.
  static Tensor from_vector(std::vector<float> values, const Shape& shape);

  bool defined() const { return impl_ != nullptr; }
  const Shape& shape() const;
  int ndim() const;
  int64_t dim(int axis) const;  // negative axes count from the end; throws when out of range
  int64_t numel() const;
  float* data();
  const float* data() const;
  float item() const;                    // the single value of a one-element tensor
  std::vector<float> to_vector() const;  // a copy of the values

  // Autograd. requires_grad_ is only allowed on leaves (tensors no op produced).
  bool requires_grad() const;
  Tensor& requires_grad_(bool on = true);
  Tensor grad() const;  // undefined until backward() reaches this leaf
  void zero_grad();     // drops the accumulated gradient (grad() becomes undefined)
  // Reverse-mode pass from this one-element tensor (d self / d self = 1): accumulates into
  // the grad() of every leaf it depends on, then frees the graph. Throws if not a scalar.
  void backward();

  // Views: share storage with this tensor, record themselves for autograd.
  Tensor reshape(const Shape& shape) const;        // one dim may be -1 (inferred)
  Tensor slice(int64_t begin, int64_t end) const;  // rows [begin, end) of axis 0
  Tensor detach() const;                           // same storage, no graph, no grad
  Tensor clone() const;                            // a fresh copy of the values, no graph

  const char* op() const;  // the producing op's name ("leaf" for leaves)
  bool is_leaf() const;

  // Internals, for ops and autograd (src/core). Not for model code.
  explicit Tensor(std::shared_ptr<TensorImpl> impl) : impl_(std::move(impl)) {}
  TensorImpl* impl() const { return impl_.get(); }
  const std::shared_ptr<TensorImpl>& impl_ptr() const { return impl_; }

 private:
  std::shared_ptr<TensorImpl> impl_;
};

// Normalises a possibly negative axis for an `ndim`-dimensional tensor; throws
// "<what>: axis A out of range for shape [..]" when out of range.
int normalize_axis(int axis, const Shape& shape, const char* what);

}  // namespace dancenet::core
