// AIST++ kinetic and geometric features: closed-form cases and Bailando's preprocessing.
#include "dancenet/eval/features.hpp"

#include "eval/test_motions.hpp"

#include <gtest/gtest.h>

namespace dancenet::eval {
namespace {

using testing::static_pose;

TEST(KineticFeatures, StaticPoseIsZero) {
  const Eigen::VectorXd f = kinetic_features(static_pose(40));
  ASSERT_EQ(f.size(), 72);
  EXPECT_NEAR(f.norm(), 0, 1e-12);
}

TEST(KineticFeatures, ConstantVelocity) {
  // Every joint moves d per frame along X and e along Y: every windowed velocity is (d, e)/h,
  // so horizontal = (d/h)², vertical = (e/h)², and the acceleration term is 0.
  Sequence s = static_pose(30);
  const double d = 0.02, e = 0.01, h = 1.0 / 30;
  for (int t = 0; t < 30; ++t)
    for (int j = 0; j < 24; ++j) {
      s.positions(t, 3 * j) += d * t;
      s.positions(t, 3 * j + 1) += e * t;
    }
  const Eigen::VectorXd f = kinetic_features(s);
  for (int j = 0; j < 24; ++j) {
    EXPECT_NEAR(f[3 * j], (d / h) * (d / h), 1e-9);
    EXPECT_NEAR(f[3 * j + 1], (e / h) * (e / h), 1e-9);
    EXPECT_NEAR(f[3 * j + 2], 0, 1e-9);
  }
  // The released code's precedence slip (v1 = x(k) − x(k−1)/h) makes the energy term non-zero
  // even for uniform motion, and leaves the velocity terms alone.
  KineticOptions slip;
  slip.acceleration_slip = true;
  const Eigen::VectorXd g = kinetic_features(s, slip);
  EXPECT_GT(g[2], 1.0);
  EXPECT_NEAR(g[0], f[0], 1e-12);
}

TEST(KineticFeatures, ConstantAcceleration) {
  // x(t) = a t²/2 along X: second differences are a per frame², so every windowed
  // acceleration has norm a/h².
  Sequence s = static_pose(20);
  const double a = 0.001, h = 1.0 / 30;
  for (int t = 0; t < 20; ++t)
    for (int j = 0; j < 24; ++j) s.positions(t, 3 * j) += 0.5 * a * t * t;
  const Eigen::VectorXd f = kinetic_features(s);
  EXPECT_NEAR(f[2], a / (h * h), 1e-9);
}

TEST(GeometricFeatures, StaticPoseHasNoMotionFeatures) {
  const Eigen::VectorXd f = geometric_features(static_pose(10));
  ASSERT_EQ(f.size(), 32);
  for (int i : {0, 1, 4, 5, 9, 10, 11, 12, 13, 21, 22, 31}) EXPECT_EQ(f[i], 0.0) << i;  // move/fast features
  for (int i = 0; i < 32; ++i) EXPECT_TRUE(f[i] == 0.0 || f[i] == 1.0) << i;       // constant pose → 0 or 1
}

TEST(GeometricFeatures, FastRootIsDetected) {
  // Feature 31: root speed above 2.3 humerus lengths per second at the features' 120 fps.
  Sequence s = static_pose(11);
  for (int t = 0; t < 11; ++t)
    for (int j = 0; j < 24; ++j) s.positions(t, 3 * j + 2) += (t % 2 ? 0.01 : 0.0);  // 1.2 m/s at 120 fps
  EXPECT_EQ(geometric_features(s)[31], 1.0);
  for (int t = 0; t < 11; ++t)
    for (int j = 0; j < 24; ++j) s.positions(t, 3 * j + 2) = 0.05 * (j % 3) + (t % 2 ? 0.001 : 0.0);
  EXPECT_EQ(geometric_features(s)[31], 0.0);
}

TEST(FeaturePreparation, CropAndZeroStart) {
  Sequence s = static_pose(50);
  s.positions.array() += 3.0;
  FeatureOptions o;
  o.max_frames = 20;
  const Sequence p = prepare_for_features(s, o);
  EXPECT_EQ(p.frames(), 20);
  EXPECT_NEAR((p.positions.block<1, 3>(0, 0).norm()), 0, 1e-12);
  EXPECT_NEAR(p.positions(5, 3) - p.positions(5, 0), s.positions(5, 3) - s.positions(5, 0), 1e-12);
}

TEST(Features, RejectNonSmplAndShortInput) {
  Sequence s = static_pose(10);
  s.joints = 22;
  s.positions.conservativeResize(10, 66);
  EXPECT_THROW(kinetic_features(s), std::runtime_error);
  EXPECT_THROW(geometric_features(s), std::runtime_error);
  EXPECT_THROW(kinetic_features(static_pose(2)), std::runtime_error);
}

}  // namespace
}  // namespace dancenet::eval
