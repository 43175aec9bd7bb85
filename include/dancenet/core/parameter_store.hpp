// The registry of parameters by dotted name, what Adam updates and checkpoints save.
//
// The layers that hold these parameters are the model's (dancenet/model/params.hpp: Linear,
// JointLinear, Norm and the Builder that registers and initialises them); they keep Tensor
// handles that share storage with the store's entries, so optimiser steps and checkpoint
// loads (which write in place) reach them.
#pragma once

#include "dancenet/core/tensor.hpp"

#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace dancenet::core {

// Where parameters of these sizes lie when packed (ParameterStore::pack, Adam's moments):
// end to end in order, each starting at a multiple of 16 floats, so every parameter keeps
// the 64-byte alignment its own storage would have; `size`, the packed length, is a
// multiple of 16 too, so blocks placed end to end (one per rank) stay aligned. The gaps
// hold nothing and their gradients are zero.
struct PackedLayout {
  std::vector<int64_t> starts;
  int64_t size = 0;
};
PackedLayout packed_layout(const std::vector<int64_t>& numels);
PackedLayout packed_layout(const std::vector<std::pair<std::string, Tensor>>& params);

// Parameters by dotted name ("s1.encoder.layers.0.fc1.weight"), iterated in the order they
// were added (construction order, which is deterministic).
class ParameterStore {
 public:
  // Registers `value` as a parameter (requires_grad on) and returns its handle. Throws if
  // the name is taken or empty.
  Tensor add(const std::string& name, Tensor value);
  bool contains(const std::string& name) const;
  // Throws "parameter 'name' not found" when missing.
  const Tensor& at(const std::string& name) const;
  const std::vector<std::pair<std::string, Tensor>>& items() const { return items_; }
  std::vector<Tensor> tensors() const;
  size_t size() const { return items_.size(); }
  int64_t numel() const;  // total number of parameter values
  // Drops every gradient (grad() becomes undefined); once packed, arms every parameter's
  // gradient slice instead, as a new uninitialised buffer that the next backward pass
  // writes or accumulates into exactly as into one it allocated.
  void zero_grad();

  // Packing, for data-parallel training (train/sharded_update.hpp): moves the values into
  // one contiguous block, in items() order as packed_layout() places them, and gives each
  // parameter a slice of a second block for its gradient, so the ranks can sum, split and gather each as one
  // array, with no copying in or out. Layers' handles stay valid (they share the
  // parameters' records); the values are unchanged. Throws std::logic_error when a
  // parameter has a view (it would go on reading the old storage). Packing twice is a no-op.
  void pack();
  // The length of the packed blocks (numel() and the alignment gaps).
  int64_t packed_size() const;
  // The same into memory the caller owns and keeps alive as long as the store (packed_size()
  // floats each; e.g. memory shared with other processes). With copy_values false the values
  // are taken to be in `values` already (another process copied the same ones there).
  void pack(std::span<float> values, std::span<float> grads, bool copy_values);
  bool packed() const { return value_block_.defined(); }
  // The blocks (empty before pack()).
  std::span<float> packed_values() { return block_span(value_block_); }
  std::span<float> packed_grads() { return block_span(grad_block_); }
  // Throws std::logic_error, naming it, when a parameter shares its storage with a view
  // (what pack() refuses), so that callers can check before they allocate.
  void require_packable() const;
  // After a backward pass into a packed store: every parameter's gradient is its slice of
  // packed_grads() (one held elsewhere, e.g. after Tensor::zero_grad, is copied in), and
  // the slices no gradient reached are zeroed, their parameters' grad() left undefined, as
  // in a store that is not packed. Until then an armed slice no backward reached holds
  // whatever it held: optimisers refuse such a gradient.
  void settle_grads();
  // Packed, after settle_grads: which parameters have a gradient (items() order).
  std::vector<bool> with_grads() const;
  // Packed: gives each parameter `which` marks and that has no gradient its (zero) slice as
  // gradient, e.g. one that only another rank's backward reached, so that an optimiser
  // steps it with the gradient summed over the ranks, as one process would.
  void add_grads(const std::vector<bool>& which);

  // Name → tensor, sorted by name (what safetensors writes).
  std::map<std::string, Tensor> to_map() const;
  // Copies values into the registered parameters (in place, so layer handles stay valid).
  // Every parameter must be present with its exact shape; `strict` also rejects names in
  // `values` that are not parameters. Errors name the parameter and both shapes.
  void load(const std::map<std::string, Tensor>& values, bool strict = true);

 private:
  std::vector<std::pair<std::string, Tensor>> items_;
  std::map<std::string, size_t> index_;
  void pack_into(Tensor values, Tensor grads, bool copy_values);
  Tensor grad_slice(size_t i) const;  // packed: parameter i's slice of the gradient block, as a tensor
  static std::span<float> block_span(Tensor& block) {
    return block.defined() ? std::span<float>(block.data(), size_t(block.numel())) : std::span<float>();
  }
  Tensor value_block_, grad_block_;  // packed: one 1-D tensor each
  std::vector<int64_t> starts_;      // packed: packed_layout(items_).starts, cached for every step's zero_grad
};

}  // namespace dancenet::core
