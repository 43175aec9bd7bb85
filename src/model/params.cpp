// ParamSet, the small layer types and their initialisation.
#include "dancenet/model/params.hpp"

#include "dancenet/model/ops.hpp"

#include <cmath>
#include <stdexcept>

namespace dancenet::model {

Tensor ParamSet::add(const std::string& name, const Shape& shape) {
  if (index_.count(name)) throw std::runtime_error("parameter " + name + " registered twice");
  Tensor t = Tensor::zeros(shape);
  t.requires_grad_(true);
  index_[name] = list_.size();
  list_.emplace_back(name, t);
  return t;
}

std::vector<Tensor> ParamSet::tensors() const {
  std::vector<Tensor> out;
  for (const auto& [n, t] : list_) out.push_back(t);
  return out;
}

Tensor ParamSet::get(const std::string& name) const {
  auto it = index_.find(name);
  if (it == index_.end()) throw std::runtime_error("no parameter named " + name);
  return list_[it->second].second;
}

int64_t ParamSet::numel() const {
  int64_t n = 0;
  for (const auto& [name, t] : list_) n += t.numel();
  return n;
}

void ParamSet::load(const std::map<std::string, Tensor>& values, const std::string& source) {
  for (auto& [name, t] : list_) {
    auto it = values.find(name);
    if (it == values.end()) throw std::runtime_error(source + ": missing parameter " + name);
    if (it->second.shape() != t.shape())
      throw std::runtime_error(source + ": parameter " + name + " has shape " + core::shape_str(it->second.shape()) +
                               ", the model needs " + core::shape_str(t.shape()));
    const float* src = it->second.data();
    float* dst = t.data();
    for (int64_t i = 0; i < t.numel(); ++i) {
      if (!std::isfinite(src[i])) throw std::runtime_error(source + ": parameter " + name + " holds NaN or Inf");
      dst[i] = src[i];
    }
  }
}

void ParamSet::zero_grad() {
  for (auto& [name, t] : list_) t.zero_grad();
}

Tensor Linear::operator()(const Tensor& x) const { return ops::linear(x, weight, bias); }
Tensor JointLinear::operator()(const Tensor& x) const { return ops::joint_linear(x, weight, bias); }
Tensor Norm::operator()(const Tensor& x) const { return ops::layer_norm(x, weight, bias, eps); }

void Builder::uniform(Tensor& t, float bound) const {
  std::uniform_real_distribution<float> d(-bound, bound);
  float* p = t.data();
  for (int64_t i = 0; i < t.numel(); ++i) p[i] = d(rng_);
}

Linear Builder::linear(const std::string& name, int in, int out) const {
  Linear l{params_.add(prefix_ + name + ".weight", {out, in}), params_.add(prefix_ + name + ".bias", {out})};
  uniform(l.weight, 1.0f / std::sqrt(float(in)));
  uniform(l.bias, 1.0f / std::sqrt(float(in)));
  return l;
}

JointLinear Builder::joint_linear(const std::string& name, int joints, int in, int out) const {
  JointLinear l{params_.add(prefix_ + name + ".weight", {joints, out, in}),
                params_.add(prefix_ + name + ".bias", {joints, out})};
  uniform(l.weight, 1.0f / std::sqrt(float(in)));
  uniform(l.bias, 1.0f / std::sqrt(float(in)));
  return l;
}

Norm Builder::norm(const std::string& name, const Shape& shape, float eps) const {
  Norm n{params_.add(prefix_ + name + ".weight", shape), params_.add(prefix_ + name + ".bias", shape), eps};
  float* g = n.weight.data();
  for (int64_t i = 0; i < n.weight.numel(); ++i) g[i] = 1.0f;
  return n;
}

Tensor Builder::kernel(const std::string& name, int joints, int half_window, double sigma) const {
  const int T = 2 * half_window + 1;
  Tensor k = params_.add(prefix_ + name, {joints, T});
  for (int j = 0; j < joints; ++j)
    for (int o = 0; o < T; ++o) {
      const double d = o - half_window;
      k.data()[j * T + o] = float(std::exp(-d * d / (2 * sigma * sigma)));
    }
  return k;
}

}  // namespace dancenet::model
