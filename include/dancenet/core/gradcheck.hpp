// The finite-difference harness every op's gradient is tested with.
//
// gradcheck() compares the analytic gradient (one backward() of f) with central differences
// (f(x + eps) - f(x - eps)) / 2 eps of every input element, the differences taken in double
// from float32 evaluations. The relative error of one element is
//   |analytic - numeric| / max(|analytic|, |numeric|, 1)
// so it is relative for large gradients and absolute for gradients below 1 (where float32
// round-off of f dominates any relative measure).
#pragma once

#include "dancenet/core/tensor.hpp"

#include <functional>
#include <string>
#include <vector>

namespace dancenet::core {

struct GradCheckResult {
  double max_rel_error = 0;  // the largest per-element relative error (definition above)
  double max_abs_error = 0;  // the largest |analytic - numeric|
  std::string worst;         // "input 1 element 7: analytic 0.25 numeric 0.2501"
};

// f maps the inputs to a single-value tensor. Inputs with requires_grad set are checked; when
// none has it set, all are. The inputs are copied (the caller's tensors are left untouched).
GradCheckResult gradcheck(const std::function<Tensor(const std::vector<Tensor>&)>& f,
                          std::vector<Tensor> inputs, double eps = 1e-3);

}  // namespace dancenet::core
