// Named parameters and the small layer types the networks are built from.
//
// Parameters live in a core::ParameterStore under the reference's dotted names
// ("s1.decoder.layers.0.self_attn.kernel"), in registration order. Layers are plain
// structs of tensor handles into the store, calling the model's fused ops; a Builder registers and initialises them the
// way the reference's init_params does: Linear/per-joint linear W, b ~ U(±1/√fan_in),
// layer norm γ = 1, β = 0, LLA kernel exp(−(o−R)²/(2σ²)). (Values come from our own
// counter-based core::Rng, so they are not torch's numbers; the parity tests load torch's weights.)
#pragma once

#include "dancenet/core/parameter_store.hpp"
#include "dancenet/core/rng.hpp"
#include "dancenet/core/tensor.hpp"

#include <string>
#include <utility>
#include <vector>

namespace dancenet::model {

using core::Shape;
using core::Tensor;

struct Linear {  // weight [out, in], bias [out]
  Tensor weight, bias;
  Tensor operator()(const Tensor& x) const;
  Tensor operator()(const Tensor& x, float act_slope) const;  // fused LeakyReLU (0: ReLU)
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

// Registers parameters under `prefix` in a ParameterStore and initialises them from `rng`.
class Builder {
 public:
  Builder(core::ParameterStore& params, core::Rng& rng, std::string prefix)
      : params_(params), rng_(rng), prefix_(std::move(prefix)) {}
  Builder sub(const std::string& name) const { return Builder(params_, rng_, prefix_ + name + "."); }
  Linear linear(const std::string& name, int in, int out) const;
  JointLinear joint_linear(const std::string& name, int joints, int in, int out) const;
  Norm norm(const std::string& name, const Shape& shape, float eps) const;
  Tensor kernel(const std::string& name, int joints, int half_window, double sigma) const;

 private:
  void uniform(Tensor& t, float bound) const;
  core::ParameterStore& params_;
  core::Rng& rng_;
  std::string prefix_;
};

}  // namespace dancenet::model
