// Broadcast shape and strides (see broadcast.hpp).
#include "broadcast.hpp"

#include <stdexcept>

namespace dancenet::core {

Broadcast broadcast_shapes(const Shape& a, const Shape& b, const char* what) {
  Broadcast bc;
  auto fail = [&] {
    throw ShapeError(std::string(what) + ": shapes " + shape_str(a) + " and " + shape_str(b) +
                                " do not broadcast");
  };
  if (a.size() > kMaxDims || b.size() > kMaxDims) fail();
  bc.same = a == b;
  std::array<int64_t, 4> pa{1, 1, 1, 1}, pb{1, 1, 1, 1};
  for (size_t i = 0; i < a.size(); ++i) pa[4 - a.size() + i] = a[i];
  for (size_t i = 0; i < b.size(); ++i) pb[4 - b.size() + i] = b[i];
  const size_t nd = std::max(a.size(), b.size());
  int64_t stride_a = 1, stride_b = 1;
  for (int k = 3; k >= 0; --k) {
    if (pa[k] != pb[k] && pa[k] != 1 && pb[k] != 1) fail();
    bc.dims[k] = pa[k] == 1 ? pb[k] : pa[k];
    bc.sa[k] = pa[k] == 1 ? 0 : stride_a;
    bc.sb[k] = pb[k] == 1 ? 0 : stride_b;
    stride_a *= pa[k];
    stride_b *= pb[k];
  }
  bc.out.assign(bc.dims.begin() + (4 - nd), bc.dims.end());
  bc.numel = bc.dims[0] * bc.dims[1] * bc.dims[2] * bc.dims[3];
  // Trailing-suffix operands (leading 1s dropped) get a flat periodic loop.
  auto period = [&](const Shape& part) -> int64_t {
    size_t lead = 0;
    while (lead < part.size() && part[lead] == 1) ++lead;
    const size_t k = part.size() - lead;
    if (k > bc.out.size()) return 0;
    int64_t n = 1;
    for (size_t i = 0; i < k; ++i) {
      if (part[lead + i] != bc.out[bc.out.size() - k + i]) return 0;
      n *= part[lead + i];
    }
    return n;
  };
  if (!bc.same && bc.numel > 0) {
    if (a == bc.out) bc.b_period = period(b);
    if (b == bc.out) bc.a_period = period(a);
  }
  return bc;
}

}  // namespace dancenet::core
