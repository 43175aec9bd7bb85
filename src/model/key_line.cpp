// Curve numbers relative to the line between their key poses (see key_line.hpp).
#include "dancenet/model/key_line.hpp"

#include <cstddef>

namespace dancenet::model {
namespace {

// sign −1 subtracts the line, +1 adds it back.
void shift_by_key_line(float* curves, const float* keys, int intervals, int C, float sign) {
  constexpr int K = 8;  // u2, p2, u3, p3, s1..s4
  for (int m = 0; m < intervals; ++m)
    for (int c = 0; c < C; ++c) {
      const float a = keys[size_t(m) * C + c], d = keys[size_t(m + 1) * C + c] - a;
      float* k = curves + (size_t(m) * C + c) * K;  // u2, p2, u3, p3, s1..s4
      k[1] += sign * (a + k[0] * d);
      k[3] += sign * (a + k[2] * d);
      for (int s = 4; s < 8; ++s) k[s] += sign * d;
    }
}

}  // namespace

void subtract_key_line(float* curves, const float* key_poses, int intervals, int channels) {
  shift_by_key_line(curves, key_poses, intervals, channels, -1.0f);
}
void add_key_line(float* curves, const float* key_poses, int intervals, int channels) {
  shift_by_key_line(curves, key_poses, intervals, channels, 1.0f);
}

}  // namespace dancenet::model
