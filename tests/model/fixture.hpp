// Test helper: comparing tensors with the parity tolerance.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace dancenet::model::testing {

struct Comparison {
  double max_abs = 0, worst_rel = 0;  // worst |a−b| / |ref| among elements over the abs floor
  int64_t bad = 0;                    // elements with |a−b| > max(rel·|ref|, abs_floor)
};

inline Comparison compare(const float* a, const float* ref, int64_t n, double rel = 1e-4, double abs_floor = 1e-6) {
  Comparison c;
  for (int64_t i = 0; i < n; ++i) {
    const double d = std::abs(double(a[i]) - ref[i]);
    c.max_abs = std::max(c.max_abs, d);
    if (d > abs_floor) c.worst_rel = std::max(c.worst_rel, d / std::max(std::abs(double(ref[i])), 1e-30));
    if (d > std::max(rel * std::abs(double(ref[i])), abs_floor)) ++c.bad;
  }
  return c;
}

}  // namespace dancenet::model::testing
