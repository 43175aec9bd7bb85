// Curve numbers relative to a line through their key poses: the straight line and the
// Catmull-Rom spline (key_line.hpp).
#include "dancenet/model/key_line.hpp"
#include "dancenet/motion/hermite.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace dancenet::model {
namespace {

constexpr int kPoseDim = 24 * 7, kCurveParams = 8, kCurveDim = kPoseDim * kCurveParams;

// Random key poses and curve numbers with knot times 0.3 and 0.7.
void random_layout(int M, std::vector<float>& keys, std::vector<float>& curves) {
  std::mt19937 gen(4);
  std::normal_distribution<float> n(0.0f, 1.0f);
  keys.resize(size_t(M + 1) * kPoseDim);
  curves.resize(size_t(M) * kCurveDim);
  for (float& k : keys) k = n(gen);
  for (size_t i = 0; i < curves.size(); ++i) curves[i] = i % kCurveParams == 0 ? 0.3f : i % kCurveParams == 2 ? 0.7f : n(gen);
}

// The zero relative numbers of `curves` (knot times kept), made absolute on `line`.
std::vector<float> zero_numbers_on(const std::vector<float>& curves, const std::vector<float>& keys, int M, KeyLine line) {
  std::vector<float> zero(curves.size(), 0.0f);
  for (size_t i = 0; i < zero.size(); ++i) zero[i] = curves[i] * (i % kCurveParams == 0 || i % kCurveParams == 2);
  add_key_line(zero.data(), keys.data(), M, kPoseDim, line);
  return zero;
}

motion::HermiteCurve curve_at(const std::vector<float>& numbers, const std::vector<float>& keys, int m, int c) {
  const float* k = numbers.data() + (size_t(m) * kPoseDim + c) * kCurveParams;
  return {keys[size_t(m) * kPoseDim + c], keys[size_t(m + 1) * kPoseDim + c], k[0], k[1], k[2], k[3], k[4], k[5], k[6], k[7]};
}

TEST(KeyLine, ZerosMeanTheStraightLineAndTheTransformInverts) {
  constexpr int M = 3;
  std::vector<float> keys, curves;
  random_layout(M, keys, curves);
  std::vector<float> back = curves;
  subtract_key_line(back.data(), keys.data(), M, kPoseDim, KeyLine::kStraight);
  add_key_line(back.data(), keys.data(), M, kPoseDim, KeyLine::kStraight);
  for (size_t i = 0; i < curves.size(); ++i) ASSERT_NEAR(back[i], curves[i], 1e-5f) << i;

  // All-zero relative numbers (knot times kept) are the line itself: the Hermite curve they
  // make passes through a + u·(b − a) at every u.
  const std::vector<float> zero = zero_numbers_on(curves, keys, M, KeyLine::kStraight);
  for (int m = 0; m < M; ++m)
    for (int c : {0, 11, 167}) {
      const float a = keys[size_t(m) * kPoseDim + c], b = keys[size_t(m + 1) * kPoseDim + c];
      const motion::HermiteCurve h = curve_at(zero, keys, m, c);
      for (float u : {0.0f, 0.2f, 0.5f, 0.9f, 1.0f}) EXPECT_NEAR(h(u), a + u * (b - a), 1e-5f) << m << " " << c << " " << u;
    }
  // A change of key poses moves the absolute numbers but not their meaning: shifting both
  // key poses by 1 shifts p2, p3 by 1 and leaves the slopes.
  std::vector<float> rel = curves;
  subtract_key_line(rel.data(), keys.data(), M, kPoseDim, KeyLine::kStraight);
  std::vector<float> shifted_keys = keys;
  for (float& k : shifted_keys) k += 1.0f;
  add_key_line(rel.data(), shifted_keys.data(), M, kPoseDim, KeyLine::kStraight);
  for (size_t i = 0; i < curves.size(); ++i) {
    const size_t k = i % kCurveParams;
    EXPECT_NEAR(rel[i], curves[i] + (k == 1 || k == 3 ? 1.0f : 0.0f), 1e-5f) << i;
  }
}

TEST(KeyLine, ZerosOnTheSplineAreTheCatmullRomCurveThroughTheKeyPoses) {
  constexpr int M = 5;
  std::vector<float> keys, curves;
  random_layout(M, keys, curves);
  std::vector<float> back = curves;
  subtract_key_line(back.data(), keys.data(), M, kPoseDim, KeyLine::kSpline);
  add_key_line(back.data(), keys.data(), M, kPoseDim, KeyLine::kSpline);
  for (size_t i = 0; i < curves.size(); ++i) ASSERT_NEAR(back[i], curves[i], 1e-5f) << i;

  // Inside the song each interval is the uniform Catmull-Rom segment through the four key
  // poses around it (its matrix form, written independently of the Hermite basis); the
  // first and last intervals start and end with the key-to-key slope.
  const std::vector<float> zero = zero_numbers_on(curves, keys, M, KeyLine::kSpline);
  for (int m = 0; m < M; ++m)
    for (int c : {0, 11, 167}) {
      auto key = [&](int i) { return keys[size_t(std::clamp(i, 0, M)) * kPoseDim + c]; };
      const motion::HermiteCurve h = curve_at(zero, keys, m, c);
      if (m > 0 && m + 1 < M) {
        const float p0 = key(m - 1), p1 = key(m), p2 = key(m + 1), p3 = key(m + 2);
        for (float u : {0.0f, 0.2f, 0.3f, 0.5f, 0.7f, 0.9f, 1.0f}) {
          const float cr = 0.5f * (2 * p1 + (p2 - p0) * u + (2 * p0 - 5 * p1 + 4 * p2 - p3) * u * u +
                                   (-p0 + 3 * p1 - 3 * p2 + p3) * u * u * u);
          EXPECT_NEAR(h(u), cr, 1e-4f) << m << " " << c << " " << u;
        }
      }
      if (m + 1 < M) {  // one slope per key pose in beats: C1 across the beat
        const motion::HermiteCurve next = curve_at(zero, keys, m + 1, c);
        EXPECT_NEAR(h.s4, next.s1, 1e-5f);
        EXPECT_NEAR(h.s4, 0.5f * (key(m + 2) - key(m)), 1e-5f);
      }
    }
  EXPECT_NEAR(curve_at(zero, keys, 0, 11).s1, keys[kPoseDim + 11] - keys[11], 1e-5f);
}

// Why the spline (key_line.hpp): a joint that turns back at every key pose, with its curves'
// slopes taken through all the knots as generation takes them (motion::knot_slopes). On the
// straight line the speed sags between the inner knots, a pause inside every beat; on the
// spline it peaks there.
TEST(KeyLine, OnTheSplineATurningJointPausesOncePerBeat) {
  constexpr int M = 6;
  std::vector<float> keys(size_t(M + 1) * kPoseDim, 0.0f), curves(size_t(M) * kCurveDim, 0.0f);
  for (int m = 0; m <= M; ++m) keys[size_t(m) * kPoseDim] = float(m % 2);
  for (size_t i = 0; i < curves.size(); ++i) curves[i] = i % kCurveParams == 0 ? 1.0f / 3 : i % kCurveParams == 2 ? 2.0f / 3 : 0;
  for (KeyLine line : {KeyLine::kStraight, KeyLine::kSpline}) {
    const std::vector<float> numbers = zero_numbers_on(curves, keys, M, line);
    motion::CurveFit fit;
    for (int m = 0; m < M; ++m) {
      motion::CurveInterval in{double(m), double(m + 1), {curve_at(numbers, keys, m, 0)}};
      fit.intervals.push_back(in);
    }
    motion::knot_slopes(fit);
    const motion::HermiteCurve& h = fit.intervals[2].curves[0];  // inside the song
    auto speed = [&](float u) { return std::abs(h(u + 1e-3f) - h(u - 1e-3f)) / 2e-3f; };
    if (line == KeyLine::kStraight)
      EXPECT_LT(speed(0.5f), 0.95f * speed(0.2f));
    else
      for (float u : {0.1f, 0.2f, 0.3f, 0.4f}) EXPECT_GT(speed(0.5f), speed(u)) << u;
  }
}

}  // namespace
}  // namespace dancenet::model
