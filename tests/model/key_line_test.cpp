// Curve numbers relative to the line between their key poses.
#include "dancenet/model/key_line.hpp"
#include "dancenet/motion/hermite.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace dancenet::model {
namespace {

constexpr int kPoseDim = 24 * 7, kCurveParams = 8, kCurveDim = kPoseDim * kCurveParams;

TEST(KeyLine, ZerosMeanTheStraightLineAndTheTransformInverts) {
  constexpr int M = 3;
  std::mt19937 gen(4);
  std::normal_distribution<float> n(0.0f, 1.0f);
  std::vector<float> keys(size_t(M + 1) * kPoseDim), curves(size_t(M) * kCurveDim);
  for (float& k : keys) k = n(gen);
  for (size_t i = 0; i < curves.size(); ++i) curves[i] = i % kCurveParams == 0 ? 0.3f : i % kCurveParams == 2 ? 0.7f : n(gen);
  std::vector<float> back = curves;
  subtract_key_line(back.data(), keys.data(), M, kPoseDim);
  add_key_line(back.data(), keys.data(), M, kPoseDim);
  for (size_t i = 0; i < curves.size(); ++i) ASSERT_NEAR(back[i], curves[i], 1e-5f) << i;

  // All-zero relative numbers (knot times kept) are the line itself: the Hermite curve they
  // make passes through a + u·(b − a) at every u.
  std::vector<float> zero(curves.size(), 0.0f);
  for (size_t i = 0; i < zero.size(); ++i) zero[i] = curves[i] * (i % kCurveParams == 0 || i % kCurveParams == 2);
  add_key_line(zero.data(), keys.data(), M, kPoseDim);
  for (int m = 0; m < M; ++m)
    for (int c : {0, 11, 167}) {
      const float a = keys[size_t(m) * kPoseDim + c], b = keys[size_t(m + 1) * kPoseDim + c];
      const float* k = zero.data() + (size_t(m) * kPoseDim + c) * kCurveParams;
      motion::HermiteCurve h{a, b, k[0], k[1], k[2], k[3], k[4], k[5], k[6], k[7]};
      for (float u : {0.0f, 0.2f, 0.5f, 0.9f, 1.0f}) EXPECT_NEAR(h(u), a + u * (b - a), 1e-5f) << m << " " << c << " " << u;
    }
  // A change of key poses moves the absolute numbers but not their meaning: shifting both
  // key poses by 1 shifts p2, p3 by 1 and leaves the slopes.
  std::vector<float> rel = curves;
  subtract_key_line(rel.data(), keys.data(), M, kPoseDim);
  std::vector<float> shifted_keys = keys;
  for (float& k : shifted_keys) k += 1.0f;
  add_key_line(rel.data(), shifted_keys.data(), M, kPoseDim);
  for (size_t i = 0; i < curves.size(); ++i) {
    const size_t k = i % kCurveParams;
    EXPECT_NEAR(rel[i], curves[i] + (k == 1 || k == 3 ? 1.0f : 0.0f), 1e-5f) << i;
  }
}

}  // namespace
}  // namespace dancenet::model
