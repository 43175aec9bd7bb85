// Central finite differences against one backward() pass (see gradcheck.hpp).
#include "dancenet/core/gradcheck.hpp"

#include "dancenet/core/autograd.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dancenet::core {

GradCheckResult gradcheck(const std::function<Tensor(const std::vector<Tensor>&)>& f, std::vector<Tensor> inputs,
                          double eps) {
  bool any = false;
  for (const Tensor& t : inputs) any = any || t.requires_grad();
  std::vector<bool> check(inputs.size());
  for (size_t i = 0; i < inputs.size(); ++i) {
    check[i] = !any || inputs[i].requires_grad();
    inputs[i] = inputs[i].clone();
    inputs[i].requires_grad_(check[i]);
  }

  Tensor y = f(inputs);
  if (y.numel() != 1)
    throw ShapeError("gradcheck: f must return one value, got shape " + shape_str(y.shape()));
  y.backward();

  GradCheckResult r;
  NoGradGuard no_grad;
  auto value = [&] { return static_cast<double>(f(inputs).item()); };
  for (size_t i = 0; i < inputs.size(); ++i) {
    if (!check[i]) continue;
    Tensor g = inputs[i].grad();
    float* x = inputs[i].data();
    for (int64_t k = 0; k < inputs[i].numel(); ++k) {
      const float saved = x[k];
      x[k] = static_cast<float>(saved + eps);
      const double hi = static_cast<double>(x[k]);
      const double fp = value();
      x[k] = static_cast<float>(saved - eps);
      const double lo = static_cast<double>(x[k]);
      const double fm = value();
      x[k] = saved;
      const double numeric = (fp - fm) / (hi - lo);  // the float-rounded step, not 2*eps
      const double analytic = g.defined() ? g.data()[k] : 0.0;
      const double abs_err = std::abs(analytic - numeric);
      const double rel = abs_err / std::max({std::abs(analytic), std::abs(numeric), 1.0});
      r.max_abs_error = std::max(r.max_abs_error, abs_err);
      if (rel > r.max_rel_error || (std::isnan(rel) && !std::isnan(r.max_rel_error))) {
        r.max_rel_error = std::isnan(rel) ? INFINITY : rel;
        std::ostringstream s;
        s << "input " << i << " element " << k << ": analytic " << analytic << " numeric " << numeric;
        r.worst = s.str();
      }
    }
  }
  return r;
}

}  // namespace dancenet::core
