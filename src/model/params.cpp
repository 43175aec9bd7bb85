// The small layer types and their initialisation.
#include "dancenet/model/params.hpp"

#include "dancenet/model/ops.hpp"

#include <cmath>

namespace dancenet::model {

Tensor Linear::operator()(const Tensor& x) const { return ops::linear(x, weight, bias); }
Tensor JointLinear::operator()(const Tensor& x) const { return ops::joint_linear(x, weight, bias); }
Tensor Norm::operator()(const Tensor& x) const { return ops::layer_norm(x, weight, bias, eps); }

void Builder::uniform(Tensor& t, float bound) const {
  rng_.fill_uniform(t.data(), t.numel(), -bound, bound);
}

Linear Builder::linear(const std::string& name, int in, int out) const {
  Linear l{params_.add(prefix_ + name + ".weight", Tensor::zeros({out, in})), params_.add(prefix_ + name + ".bias", Tensor::zeros({out}))};
  uniform(l.weight, 1.0f / std::sqrt(float(in)));
  uniform(l.bias, 1.0f / std::sqrt(float(in)));
  return l;
}

JointLinear Builder::joint_linear(const std::string& name, int joints, int in, int out) const {
  JointLinear l{params_.add(prefix_ + name + ".weight", Tensor::zeros({joints, out, in})),
                params_.add(prefix_ + name + ".bias", Tensor::zeros({joints, out}))};
  uniform(l.weight, 1.0f / std::sqrt(float(in)));
  uniform(l.bias, 1.0f / std::sqrt(float(in)));
  return l;
}

Norm Builder::norm(const std::string& name, const Shape& shape, float eps) const {
  return Norm{params_.add(prefix_ + name + ".weight", Tensor::ones(shape)), params_.add(prefix_ + name + ".bias", Tensor::zeros(shape)), eps};
}

Tensor Builder::kernel(const std::string& name, int joints, int half_window, double sigma) const {
  const int T = 2 * half_window + 1;
  Tensor k = params_.add(prefix_ + name, Tensor::zeros({joints, T}));
  for (int j = 0; j < joints; ++j)
    for (int o = 0; o < T; ++o) {
      const double d = o - half_window;
      k.data()[j * T + o] = float(std::exp(-d * d / (2 * sigma * sigma)));
    }
  return k;
}

}  // namespace dancenet::model
