// Neural-network building blocks: a registry of parameters by dotted name, and the layers
// Linear, JointLinear (one linear layer per joint) and LayerNorm.
//
// Composition is plain C++: a module is a struct holding its layers, constructed with the
// store and its name prefix, with a forward() that calls its layers; there is no Sequential
// and no module base class. Layers hold Tensor handles that share storage with the store's
// entries, so optimiser steps and checkpoint loads (which write in place) reach them.
#pragma once

#include "dancenet/core/tensor.hpp"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace dancenet::core {

class Rng;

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

// y = x Wᵀ + b; weight [out, in] and bias [out] as PyTorch's nn.Linear, initialised like it:
// U(-1/sqrt(in), 1/sqrt(in)) for both. Registers "<prefix>.weight", "<prefix>.bias".
struct Linear {
  Linear() = default;
  Linear(ParameterStore& store, const std::string& prefix, int64_t in, int64_t out, Rng& rng, bool bias = true);
  Tensor forward(const Tensor& x) const;  // [..., in] → [..., out]
  Tensor weight, bias;
};

// J independent linear layers over joint-major input: weight [J, out, in], bias [J, out],
// each joint initialised like a Linear. Registers "<prefix>.weight", "<prefix>.bias".
struct JointLinear {
  JointLinear() = default;
  JointLinear(ParameterStore& store, const std::string& prefix, int64_t joints, int64_t in, int64_t out, Rng& rng,
              bool bias = true);
  Tensor forward(const Tensor& x) const;  // [J, N, in] → [J, N, out]
  Tensor weight, bias;
};

// Layer norm over the last axis with γ = 1, β = 0 at start. joints == 0: γ, β [D] (shared);
// joints == J: γ, β [J, D], for joint-major input [J, ..., D]. Registers "<prefix>.weight"
// (γ) and "<prefix>.bias" (β), PyTorch's names.
struct LayerNorm {
  LayerNorm() = default;
  LayerNorm(ParameterStore& store, const std::string& prefix, int64_t dim, float eps = 1e-5f, int64_t joints = 0);
  Tensor forward(const Tensor& x) const;
  Tensor weight, bias;
  float eps = 1e-5f;
};

}  // namespace dancenet::core
