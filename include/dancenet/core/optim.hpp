// Adam (exactly torch.optim.Adam of torch 1.13, Debian's, without weight decay or amsgrad) and the step-wise
// learning-rate schedule (torch's MultiStepLR).
#pragma once

#include "dancenet/core/tensor.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace dancenet::core {

class ParameterStore;

// Double, as Python floats are in torch: the coefficients are formed in double and rounded
// to float once, so the update matches torch's bit for bit where its kernels allow.
struct AdamOptions {
  double lr = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double eps = 1e-8;
};

// Per parameter p with gradient g, at step t (1-based):
//   m ← β1 m + (1 − β1) g            v ← β2 v + (1 − β2) g²
//   p ← p + (−lr / (1 − β1ᵗ)) · m / (sqrt(v) / sqrt(1 − β2ᵗ) + eps)
// in float32, in this order, as torch computes it. Parameters without a gradient are skipped
// (their moments do not move), as in torch.
class Adam {
 public:
  Adam(const ParameterStore& params, AdamOptions options);
  Adam(std::vector<std::pair<std::string, Tensor>> params, AdamOptions options);

  void step();
  // The same update on one contiguous part of the parameters, for a data-parallel step
  // that shards the optimiser (train/sharded_update.hpp). The parameters are taken as one
  // index space, their values in order as core::packed_layout places them (as
  // ParameterStore::pack lays them out, alignment gaps included);
  // `grads` is the gradient of the values [first, first + grads.size()), and only those
  // values and their moments change. Parameters without a grad() are skipped, as in step().
  // The step count advances.
  void step(int64_t first, std::span<const float> grads);
  void zero_grad();
  // torch.nn.utils.clip_grad_norm_ over this optimiser's parameters: when the L2 norm of
  // all gradients together exceeds max_norm, scales them by clip_scale(norm, max_norm).
  // Returns the norm before clipping (non-finite when a gradient is), for NaN guards.
  double clip_grad_norm(double max_norm);
  // What clip_grad_norm scales the gradients by: max_norm / (norm + 1e-6) above max_norm
  // (torch's), else 1.
  static double clip_scale(double norm, double max_norm);
  double lr() const { return options_.lr; }
  void set_lr(double lr) { options_.lr = lr; }
  const AdamOptions& options() const { return options_; }
  int64_t steps() const { return step_; }

  // The length of the index space of step(first, grads), and the two moments in it (zero in
  // the gaps), so that the ranks can gather the parts each one updated.
  int64_t packed_size() const { return exp_avg_.numel(); }
  std::span<float> exp_avg_values() { return {exp_avg_.data(), size_t(exp_avg_.numel())}; }
  std::span<float> exp_avg_sq_values() { return {exp_avg_sq_.data(), size_t(exp_avg_sq_.numel())}; }

  // The moments as named tensors ("<name>.exp_avg", "<name>.exp_avg_sq") plus the step
  // count, for checkpoints; load_state() restores them (shapes and names must match).
  std::vector<std::pair<std::string, Tensor>> state() const;
  void load_state(const std::vector<std::pair<std::string, Tensor>>& state, int64_t steps);

 private:
  struct Slot {
    std::string name;
    Tensor param, exp_avg, exp_avg_sq;  // the moments are views of the blocks below
    int64_t first = 0;                  // where the parameter starts in the index space
  };
  std::vector<Slot> slots_;
  Tensor exp_avg_, exp_avg_sq_;  // every parameter's moments end to end
  AdamOptions options_;
  int64_t step_ = 0;
};

// lr(step) = base_lr · gamma^(number of milestones ≤ step), for step = optimiser steps taken.
struct StepLR {
  double base_lr = 1e-3;
  double gamma = 0.1;
  std::vector<int64_t> milestones;
  double lr_at(int64_t step) const;
};

}  // namespace dancenet::core
