// Adam and StepLR (see optim.hpp for the exact update).
#include "dancenet/core/optim.hpp"

#include "dancenet/core/parameter_store.hpp"

#include "kernels.hpp"
#include "tensor_impl.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>

namespace dancenet::core {

Adam::Adam(const ParameterStore& params, AdamOptions options) : Adam(params.items(), options) {}

Adam::Adam(std::vector<std::pair<std::string, Tensor>> params, AdamOptions options) : options_(options) {
  const PackedLayout layout = packed_layout(params);
  exp_avg_ = Tensor::zeros({layout.size});
  exp_avg_sq_ = Tensor::zeros({layout.size});
  for (size_t i = 0; i < params.size(); ++i) {
    const auto& [name, p] = params[i];
    const int64_t first = layout.starts[i], n = p.numel();
    slots_.push_back({name, p, exp_avg_.slice(first, first + n).reshape(p.shape()),
                      exp_avg_sq_.slice(first, first + n).reshape(p.shape()), first});
  }
}

namespace {

// A packed store's armed gradient slice that no backward wrote holds stale numbers
// (ParameterStore::settle_grads turns it into "no gradient").
const Tensor& written(const Tensor& g, const std::string& name) {
  if (g.defined() && g.impl()->fresh)
    throw std::logic_error("Adam: the gradient of '" + name +
                           "' was armed but never written; call ParameterStore::settle_grads() after backward");
  return g;
}

// The update's float coefficients at step t (1-based), formed in double and rounded once.
struct Coefficients {
  float b1, w1, b2, w2, eps, neg_step, bc2_sqrt;
};
Coefficients coefficients(const AdamOptions& o, int64_t step) {
  const double t = static_cast<double>(step);
  return {static_cast<float>(o.beta1),
          static_cast<float>(1.0 - o.beta1),
          static_cast<float>(o.beta2),
          static_cast<float>(1.0 - o.beta2),
          static_cast<float>(o.eps),
          static_cast<float>(-(o.lr / (1.0 - std::pow(o.beta1, t)))),
          static_cast<float>(std::sqrt(1.0 - std::pow(o.beta2, t)))};
}

// The update of n values: parameters p, moments m and v, gradients g.
void adam_update(float* p, float* m, float* v, const float* g, int64_t n, const Coefficients& c) {
  // Through Eigen arrays: a plain loop calling std::sqrt is not vectorised (sqrt may set
  // errno), which made this update ~4% of a small-config training step.
  using Arr = Eigen::Map<Eigen::ArrayXf>;
  parallel_chunks(n, [&](int64_t begin, int64_t end) {
    const int64_t k = end - begin;
    Arr M(m + begin, k), V(v + begin, k), P(p + begin, k);
    const Eigen::Map<const Eigen::ArrayXf> G(g + begin, k);
    M = M * c.b1 + c.w1 * G;
    V = V * c.b2 + c.w2 * G * G;
    P += c.neg_step * M / (V.sqrt() / c.bc2_sqrt + c.eps);
  });
}

}  // namespace

void Adam::step() {
  const Coefficients c = coefficients(options_, ++step_);
  for (Slot& s : slots_) {
    const Tensor g = written(s.param.grad(), s.name);
    if (!g.defined()) continue;
    adam_update(s.param.data(), s.exp_avg.data(), s.exp_avg_sq.data(), g.data(), s.param.numel(), c);
  }
}

void Adam::step(int64_t first, std::span<const float> grads) {
  const int64_t end = first + int64_t(grads.size());
  if (first < 0 || end > packed_size())
    throw std::out_of_range("Adam::step: values [" + std::to_string(first) + ", " + std::to_string(end) +
                            ") are outside the packed parameters' " + std::to_string(packed_size()));
  const Coefficients c = coefficients(options_, ++step_);
  for (Slot& s : slots_) {
    const int64_t lo = std::max(first, s.first), hi = std::min(end, s.first + s.param.numel());
    if (lo >= hi || !written(s.param.grad(), s.name).defined()) continue;
    const int64_t at = lo - s.first;
    adam_update(s.param.data() + at, s.exp_avg.data() + at, s.exp_avg_sq.data() + at, grads.data() + (lo - first),
                hi - lo, c);
  }
}

double Adam::clip_scale(double norm, double max_norm) { return norm > max_norm ? max_norm / (norm + 1e-6) : 1.0; }

double Adam::clip_grad_norm(double max_norm) {
  double sq = 0;
  for (const Slot& s : slots_) {
    const Tensor g = written(s.param.grad(), s.name);
    if (!g.defined()) continue;
    // Vectorised per tensor in float (a few thousand terms each), summed across in double.
    sq += double(Eigen::Map<const Eigen::VectorXf>(g.data(), g.numel()).squaredNorm());
  }
  const double norm = std::sqrt(sq);
  if (!(norm > max_norm) || !std::isfinite(norm)) return norm;
  const float scale = static_cast<float>(clip_scale(norm, max_norm));
  for (Slot& s : slots_) {
    Tensor g = s.param.grad();
    if (!g.defined()) continue;
    Eigen::Map<Eigen::VectorXf>(g.data(), g.numel()) *= scale;
  }
  return norm;
}

void Adam::zero_grad() {
  for (Slot& s : slots_) s.param.zero_grad();
}

std::vector<std::pair<std::string, Tensor>> Adam::state() const {
  std::vector<std::pair<std::string, Tensor>> out;
  for (const Slot& s : slots_) {
    out.emplace_back(s.name + ".exp_avg", s.exp_avg);
    out.emplace_back(s.name + ".exp_avg_sq", s.exp_avg_sq);
  }
  return out;
}

void Adam::load_state(const std::vector<std::pair<std::string, Tensor>>& state, int64_t steps) {
  std::map<std::string, Tensor> by_name(state.begin(), state.end());
  for (const Slot& s : slots_)
    for (const char* k : {".exp_avg", ".exp_avg_sq"}) {
      auto it = by_name.find(s.name + k);
      if (it == by_name.end()) throw std::runtime_error("Adam state: '" + s.name + k + "' missing");
      if (it->second.shape() != s.param.shape())
        throw std::runtime_error("Adam state: '" + s.name + k + "' has shape " + shape_str(it->second.shape()) +
                                 ", parameter has " + shape_str(s.param.shape()));
    }
  for (Slot& s : slots_) {
    std::memcpy(s.exp_avg.data(), by_name.at(s.name + ".exp_avg").data(), sizeof(float) * s.param.numel());
    std::memcpy(s.exp_avg_sq.data(), by_name.at(s.name + ".exp_avg_sq").data(), sizeof(float) * s.param.numel());
  }
  step_ = steps;
}

double StepLR::lr_at(int64_t step) const {
  double lr = base_lr;
  for (int64_t m : milestones)
    if (step >= m) lr *= gamma;
  return lr;
}

}  // namespace dancenet::core
