// A small stand-in for the model in loop tests: per-step linear regression from the
// music features to the targets with Adam, written out by hand so the loop's behaviour
// (order, schedule, resume, NaN guard) is tested independently of the real model.
#pragma once

#include "dancenet/train/trainee.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace dancenet::train::testing {

class FakeTrainee : public Trainee {
 public:
  FakeTrainee(int stage, int in_dim, int out_dim) : stage_(stage), in_(in_dim), out_(out_dim) {
    w_.assign(size_t(in_) * out_, 0.0f);
    m_ = v_ = w_;
  }
  long nan_at = -1;  // return a NaN loss at this call (0-based), for the guard test
  long calls = 0;

  std::vector<StepOptions> options;  // what the loop asked of each call

  Losses step(const WindowBatch& b, float lr, const StepOptions& o) override {
    options.push_back(o);
    if (calls++ == nan_at) return {std::numeric_limits<double>::quiet_NaN(), 0, 0};
    std::vector<float> grad(w_.size(), 0.0f);
    const double rec = loss(b, &grad);
    t_ += 1;
    const float b1 = 0.9f, b2 = 0.999f;
    for (size_t i = 0; i < w_.size(); ++i) {
      m_[i] = b1 * m_[i] + (1 - b1) * grad[i];
      v_[i] = b2 * v_[i] + (1 - b2) * grad[i] * grad[i];
      const float mh = m_[i] / (1 - std::pow(b1, t_)), vh = v_[i] / (1 - std::pow(b2, t_));
      w_[i] -= lr * mh / (std::sqrt(vh) + 1e-8f);
    }
    return {1.0 + 10 * rec, 1.4 - 0.01 * t_ / (1 + t_), rec};
  }
  double reconstruction_error(const WindowBatch& b) override { return loss(b, nullptr); }
  State state() const override {
    const std::string p = "s" + std::to_string(stage_) + ".fake.";
    return {{p + "w", {{in_, out_}, w_}}, {p + "adam_m", {{in_, out_}, m_}},
            {p + "adam_v", {{in_, out_}, v_}}, {p + "adam_t", {{1}, {t_}}}};
  }
  void load_state(const State& s) override {
    const std::string p = "s" + std::to_string(stage_) + ".fake.";
    auto get = [&](const std::string& n) -> const std::vector<float>& {
      auto it = s.find(p + n);
      if (it == s.end()) throw std::runtime_error("state lacks " + p + n);
      return it->second.values;
    };
    w_ = get("w"), m_ = get("adam_m"), v_ = get("adam_v"), t_ = get("adam_t").at(0);
  }
  const std::vector<float>& weights() const { return w_; }

 private:
  // Masked mean squared error of music·W against the targets, with its gradient.
  double loss(const WindowBatch& b, std::vector<float>* grad) const {
    if (b.in_dim != in_ || b.out_dim * 24 != out_) throw std::runtime_error("fake trainee: batch shape mismatch");
    double sum = 0, n = 0;
    for (size_t r = 0; r < b.mask.size(); ++r) {
      if (!b.mask[r]) continue;
      const float* x = &b.music[r * in_];
      const float* y = &b.target[r * out_];
      for (int o = 0; o < out_; ++o) {
        double p = 0;
        for (int i = 0; i < in_; ++i) p += x[i] * w_[size_t(i) * out_ + o];
        const double e = p - y[o];
        sum += e * e;
        if (grad)
          for (int i = 0; i < in_; ++i) (*grad)[size_t(i) * out_ + o] += static_cast<float>(2 * e * x[i]);
      }
      n += out_;
    }
    if (grad)
      for (float& g : *grad) g = static_cast<float>(g / n);
    return sum / n;
  }
  int stage_, in_, out_;
  std::vector<float> w_, m_, v_;
  float t_ = 0;
};

}  // namespace dancenet::train::testing
