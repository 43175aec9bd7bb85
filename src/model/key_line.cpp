// Curve numbers relative to a line through their key poses (see key_line.hpp).
#include "dancenet/model/key_line.hpp"

#include <cstddef>

namespace dancenet::model {
namespace {

// The base's value and slope at u of the cubic Hermite from a to b with end slopes ta, tb.
struct Base {
  float a, b, ta, tb;
  float value(float u) const {
    const float u2 = u * u, u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * a + (u3 - 2 * u2 + u) * ta + (-2 * u3 + 3 * u2) * b + (u3 - u2) * tb;
  }
  float slope(float u) const {
    const float u2 = u * u;
    return (6 * u2 - 6 * u) * (a - b) + (3 * u2 - 4 * u + 1) * ta + (3 * u2 - 2 * u) * tb;
  }
};

// sign −1 subtracts the base, +1 adds it back.
void shift_by_key_line(float* curves, const float* keys, int intervals, int C, KeyLine line, float sign) {
  constexpr int K = 8;  // u2, p2, u3, p3, s1..s4
  if (line == KeyLine::kNone) return;
  for (int m = 0; m < intervals; ++m)
    for (int c = 0; c < C; ++c) {
      const float a = keys[size_t(m) * C + c], b = keys[size_t(m + 1) * C + c], d = b - a;
      float* k = curves + (size_t(m) * C + c) * K;  // u2, p2, u3, p3, s1..s4
      if (line == KeyLine::kStraight) {  // the spline with ta = tb = d, in its own exact terms
        k[1] += sign * (a + k[0] * d);
        k[3] += sign * (a + k[2] * d);
        for (int s = 4; s < 8; ++s) k[s] += sign * d;
        continue;
      }
      const float ta = m > 0 ? 0.5f * (b - keys[size_t(m - 1) * C + c]) : d;
      const float tb = m + 1 < intervals ? 0.5f * (keys[size_t(m + 2) * C + c] - a) : d;
      const Base base{a, b, ta, tb};
      const float u2 = k[0], u3 = k[2];  // knot times stay: read before anything moves
      k[1] += sign * base.value(u2);
      k[3] += sign * base.value(u3);
      k[4] += sign * ta;
      k[5] += sign * base.slope(u2);
      k[6] += sign * base.slope(u3);
      k[7] += sign * tb;
    }
}

}  // namespace

void subtract_key_line(float* curves, const float* key_poses, int intervals, int channels, KeyLine line) {
  shift_by_key_line(curves, key_poses, intervals, channels, line, -1.0f);
}
void add_key_line(float* curves, const float* key_poses, int intervals, int channels, KeyLine line) {
  shift_by_key_line(curves, key_poses, intervals, channels, line, 1.0f);
}

}  // namespace dancenet::model
