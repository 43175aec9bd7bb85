// The registry of parameters by dotted name, what Adam updates and checkpoints save.
//
// The layers that hold these parameters are the model's (dancenet/model/params.hpp: Linear,
// JointLinear, Norm and the Builder that registers and initialises them); they keep Tensor
// handles that share storage with the store's entries, so optimiser steps and checkpoint
// loads (which write in place) reach them.
#pragma once

#include "dancenet/core/tensor.hpp"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace dancenet::core {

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
  void zero_grad();

  // Name → tensor, sorted by name (what safetensors writes).
  std::map<std::string, Tensor> to_map() const;
  // Copies values into the registered parameters (in place, so layer handles stay valid).
  // Every parameter must be present with its exact shape; `strict` also rejects names in
  // `values` that are not parameters. Errors name the parameter and both shapes.
  void load(const std::map<std::string, Tensor>& values, bool strict = true);

 private:
  std::vector<std::pair<std::string, Tensor>> items_;
  std::map<std::string, size_t> index_;
};

}  // namespace dancenet::core
