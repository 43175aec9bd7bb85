// Broadcast shape and strides (see broadcast.hpp).
#include "broadcast.hpp"

#include <stdexcept>

namespace dancenet::core {

Broadcast broadcast_shapes(const Shape& a, const Shape& b, const char* what) {
  Broadcast bc;
  auto fail = [&] {
    throw std::invalid_argument(std::string(what) + ": shapes " + shape_str(a) + " and " + shape_str(b) +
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
  return bc;
}

}  // namespace dancenet::core
