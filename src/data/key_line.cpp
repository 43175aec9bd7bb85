// Curve numbers relative to the line between their key poses (see key_line.hpp).
#include "dancenet/data/key_line.hpp"

namespace dancenet::data {
namespace {

// sign −1 subtracts the line, +1 adds it back.
void shift_by_key_line(float* curves, const float* keys, int intervals, float sign) {
  for (int m = 0; m < intervals; ++m)
    for (int c = 0; c < kPoseDim; ++c) {
      const float a = keys[size_t(m) * kPoseDim + c], d = keys[size_t(m + 1) * kPoseDim + c] - a;
      float* k = curves + (size_t(m) * kPoseDim + c) * kCurveParams;  // u2, p2, u3, p3, s1..s4
      k[1] += sign * (a + k[0] * d);
      k[3] += sign * (a + k[2] * d);
      for (int s = 4; s < 8; ++s) k[s] += sign * d;
    }
}

}  // namespace

void subtract_key_line(float* curves, const float* key_poses, int intervals) {
  shift_by_key_line(curves, key_poses, intervals, -1.0f);
}
void add_key_line(float* curves, const float* key_poses, int intervals) {
  shift_by_key_line(curves, key_poses, intervals, 1.0f);
}

}  // namespace dancenet::data
