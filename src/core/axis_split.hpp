// A tensor seen as [outer, n, inner] around one axis: the index arithmetic that the
// reductions and the shape ops over an axis share. Internal to core.
#pragma once

#include "dancenet/core/tensor.hpp"

#include <cstdint>

namespace dancenet::core {

struct AxisSplit {
  int64_t outer = 1, n = 1, inner = 1;
};

inline AxisSplit split_at(const Shape& s, int axis) {
  AxisSplit r;
  for (int i = 0; i < axis; ++i) r.outer *= s[i];
  r.n = s[axis];
  for (size_t i = axis + 1; i < s.size(); ++i) r.inner *= s[i];
  return r;
}

}  // namespace dancenet::core
