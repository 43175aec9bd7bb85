// Named parameters and the small layer types the networks are built from.
//
// A ParamSet holds leaf tensors (requires_grad on) under the reference's dotted names
// ("s1.decoder.layers.0.self_attn.kernel"), in registration order. Layers are plain
// structs of tensor handles into a ParamSet; a Builder registers and initialises them the
// way the reference's init_params does: Linear/per-joint linear W, b ~ U(±1/√fan_in),
// layer norm γ = 1, β = 0, LLA kernel exp(−(o−R)²/(2σ²)). (Values come from our own
// generator, so they are not torch's numbers; the parity tests load torch's weights.)
#pragma once

#include "dancenet/core/tensor.hpp"

#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace dancenet::model {

using core::Shape;
using core::Tensor;

class ParamSet {
 public:
  // A new zero-filled parameter; throws on a duplicate name.
  Tensor add(const std::string& name, const Shape& shape);
  const std::vector<std::pair<std::string, Tensor>>& list() const { return list_; }
  std::vector<Tensor> tensors() const;
  Tensor get(const std::string& name) const;  // throws when absent
  bool contains(const std::string& name) const { return index_.count(name) > 0; }
  int64_t numel() const;
  // Copies values by name. Throws, naming `source`, on a missing name or a shape mismatch;
  // names in `values` that are not parameters here are ignored (a file may hold G and D).
  void load(const std::map<std::string, Tensor>& values, const std::string& source);
  void zero_grad();

 private:
  std::vector<std::pair<std::string, Tensor>> list_;
  std::map<std::string, size_t> index_;
};

struct Linear {  // weight [out, in], bias [out]
  Tensor weight, bias;
  Tensor operator()(const Tensor& x) const;
};
struct JointLinear {  // weight [J, out, in], bias [J, out]
  Tensor weight, bias;
  Tensor operator()(const Tensor& x) const;
};
struct Norm {  // weight/bias [D] or [J, D]
  Tensor weight, bias;
  float eps = 1e-5f;
  Tensor operator()(const Tensor& x) const;
};

// Registers parameters under `prefix` in a ParamSet and initialises them from `rng`.
class Builder {
 public:
  Builder(ParamSet& params, std::mt19937& rng, std::string prefix)
      : params_(params), rng_(rng), prefix_(std::move(prefix)) {}
  Builder sub(const std::string& name) const { return Builder(params_, rng_, prefix_ + name + "."); }
  Linear linear(const std::string& name, int in, int out) const;
  JointLinear joint_linear(const std::string& name, int joints, int in, int out) const;
  Norm norm(const std::string& name, const Shape& shape, float eps) const;
  Tensor kernel(const std::string& name, int joints, int half_window, double sigma) const;

 private:
  void uniform(Tensor& t, float bound) const;
  ParamSet& params_;
  std::mt19937& rng_;
  std::string prefix_;
};

}  // namespace dancenet::model
