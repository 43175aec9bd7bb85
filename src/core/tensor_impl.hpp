// Internals behind the Tensor handle: the shared storage, the per-tensor record (shape,
// data pointer into the storage, grad), and the autograd node. Private to src/core.
#pragma once

#include "dancenet/core/autograd.hpp"
#include "dancenet/core/tensor.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace dancenet::core {

// One heap block of floats, 64-byte aligned (AVX-512 loads, Eigen's aligned maps), or
// memory someone else owns and frees (a parameter store packed into shared memory).
struct Storage {
  explicit Storage(int64_t n);  // uninitialised
  Storage(float* external, int64_t n) : ptr(external), size(n), owned(false) {}
  ~Storage();
  Storage(const Storage&) = delete;
  Storage& operator=(const Storage&) = delete;
  float* ptr = nullptr;
  int64_t size = 0;
  bool owned = true;
};

struct Node {
  const char* op = "leaf";
  std::vector<Tensor> inputs;  // cleared when the graph is freed
  BackwardFn backward;         // cleared when the graph is freed
  FirstGrad first = FirstGrad::zeroed;  // how backward takes not-yet-written gradients
  bool released = false;       // backward has run through this node
  uint64_t visit = 0;          // topological-sort epoch mark
  // Tears down long chains iteratively (no recursion depth proportional to graph length).
  ~Node();
};

struct TensorImpl {
  std::shared_ptr<Storage> storage;
  float* data = nullptr;  // into storage (views point inside their base's block)
  Shape shape;
  int64_t numel = 0;
  bool requires_grad = false;  // leaves only; a tensor with a node requires grad implicitly
  std::unique_ptr<Node> node;  // the op that produced this tensor (null for leaves)
  Tensor grad;                 // accumulated gradient (leaves keep it; intermediates drop it)
  bool fresh = false;          // as a gradient buffer: allocated, no contribution written yet
};

// A new tensor of `shape` over fresh (uninitialised) storage.
std::shared_ptr<TensorImpl> make_impl(const Shape& shape);
// A new tensor record over `base`'s storage starting at `data`, with `shape`.
std::shared_ptr<TensorImpl> make_view_impl(const TensorImpl& base, float* data, const Shape& shape);

}  // namespace dancenet::core
