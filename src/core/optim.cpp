// Adam and StepLR (see optim.hpp for the exact update).
#include "dancenet/core/optim.hpp"

#include "dancenet/core/parameter_store.hpp"

#include "kernels.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>

namespace dancenet::core {

Adam::Adam(const ParameterStore& params, AdamOptions options) : Adam(params.items(), options) {}

Adam::Adam(std::vector<std::pair<std::string, Tensor>> params, AdamOptions options) : options_(options) {
  for (auto& [name, p] : params) slots_.push_back({name, p, Tensor::zeros(p.shape()), Tensor::zeros(p.shape())});
}

void Adam::step() {
  ++step_;
  const AdamOptions& o = options_;
  const double t = static_cast<double>(step_);
  const float b1 = static_cast<float>(o.beta1), w1 = static_cast<float>(1.0 - o.beta1);
  const float b2 = static_cast<float>(o.beta2);
  const float w2 = static_cast<float>(1.0 - o.beta2), eps = static_cast<float>(o.eps);
  const float neg_step = static_cast<float>(-(o.lr / (1.0 - std::pow(o.beta1, t))));
  const float bc2_sqrt = static_cast<float>(std::sqrt(1.0 - std::pow(o.beta2, t)));
  for (Slot& s : slots_) {
    Tensor g = s.param.grad();
    if (!g.defined()) continue;
    float* p = s.param.data();
    float* m = s.exp_avg.data();
    float* v = s.exp_avg_sq.data();
    const float* pg = g.data();
    // Through Eigen arrays: a plain loop calling std::sqrt is not vectorised (sqrt may set
    // errno), which made this update ~4% of a small-config training step.
    using Arr = Eigen::Map<Eigen::ArrayXf>;
    parallel_chunks(s.param.numel(), [&](int64_t begin, int64_t end) {
      const int64_t n = end - begin;
      Arr M(m + begin, n), V(v + begin, n), P(p + begin, n);
      const Eigen::Map<const Eigen::ArrayXf> G(pg + begin, n);
      M = M * b1 + w1 * G;
      V = V * b2 + w2 * G * G;
      P += neg_step * M / (V.sqrt() / bc2_sqrt + eps);
    });
  }
}

double Adam::clip_grad_norm(double max_norm) {
  double sq = 0;
  for (const Slot& s : slots_) {
    const Tensor g = s.param.grad();
    if (!g.defined()) continue;
    // Vectorised per tensor in float (a few thousand terms each), summed across in double.
    sq += double(Eigen::Map<const Eigen::VectorXf>(g.data(), g.numel()).squaredNorm());
  }
  const double norm = std::sqrt(sq);
  if (!(norm > max_norm) || !std::isfinite(norm)) return norm;
  const float scale = static_cast<float>(max_norm / (norm + 1e-6));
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
