// Numpy-style broadcasting of two shapes over up to 4 dims, as index strides: the output
// index (i0, i1, i2, i3) reads a at sum(ik * a_stride[k]) and b likewise, with stride 0
// along stretched dims. Private to src/core.
#pragma once

#include "dancenet/core/tensor.hpp"

#include <array>
#include <cstdint>

namespace dancenet::core {

struct Broadcast {
  Shape out;                        // the broadcast shape
  std::array<int64_t, 4> dims{};    // out padded on the left with 1s to 4 dims
  std::array<int64_t, 4> sa{}, sb{};// strides of a and b in the padded index space
  bool same = false;                // a, b and out have the same shape (flat loops)
  // The common "trailing" case: one operand has the output's shape, the other's shape is
  // the output's last dims (e.g. [B, L, D] + [D]); its numel is the period, else 0.
  int64_t a_period = 0, b_period = 0;
  int64_t numel = 0;
};

// Throws "<what>: shapes [..] and [..] do not broadcast" when they do not.
Broadcast broadcast_shapes(const Shape& a, const Shape& b, const char* what);

// Calls fn(out_index, a_index, b_index) for every output element in row-major order.
template <class Fn>
inline void for_each_broadcast(const Broadcast& bc, Fn&& fn) {
  int64_t o = 0;
  for (int64_t i0 = 0; i0 < bc.dims[0]; ++i0)
    for (int64_t i1 = 0; i1 < bc.dims[1]; ++i1)
      for (int64_t i2 = 0; i2 < bc.dims[2]; ++i2) {
        int64_t ia = i0 * bc.sa[0] + i1 * bc.sa[1] + i2 * bc.sa[2];
        int64_t ib = i0 * bc.sb[0] + i1 * bc.sb[1] + i2 * bc.sb[2];
        for (int64_t i3 = 0; i3 < bc.dims[3]; ++i3, ++o, ia += bc.sa[3], ib += bc.sb[3]) fn(o, ia, ib);
      }
}

}  // namespace dancenet::core
