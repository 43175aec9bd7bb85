// EDGE's PFC: closed-form cases (no acceleration, planted feet, uniform sliding).
#include "dancenet/eval/pfc.hpp"

#include "eval/test_motions.hpp"

#include <gtest/gtest.h>

namespace dancenet::eval {
namespace {

using testing::static_pose;

// Root follows x = c t² (constant acceleration, â ≡ 1); the feet slide at `foot_speed` per frame.
Sequence accelerating(double foot_speed) {
  Sequence s = static_pose(30);
  for (int t = 0; t < 30; ++t) {
    for (int k = 0; k < 3; ++k) s.positions(t, k) += 0.001 * t * t;
    for (int f : {7, 8, 10, 11}) s.positions(t, 3 * f + 2) += foot_speed * t;
  }
  return s;
}

TEST(Pfc, StaticAndUniformMotionScoreZero) {
  EXPECT_EQ(foot_contact_score(static_pose(20)), 0.0);
  Sequence s = static_pose(20);
  for (int t = 0; t < 20; ++t)
    for (int j = 0; j < 24; ++j) s.positions(t, 3 * j) += 0.0625 * t;  // gliding, no acceleration (exact in binary)
  EXPECT_NEAR(foot_contact_score(s), 0.0, 1e-12);
}

TEST(Pfc, PlantedFeetScoreZero) { EXPECT_NEAR(foot_contact_score(accelerating(0.0)), 0.0, 1e-12); }

TEST(Pfc, UniformSlidingScoresSpeedSquared) {
  const double u = 0.004;
  EXPECT_NEAR(foot_contact_score(accelerating(u)), u * u, 1e-12);
  EXPECT_NEAR(physical_foot_contact({accelerating(u), accelerating(0.0)}), 10000 * u * u / 2, 1e-9);
}

TEST(Pfc, UpwardRootAccelerationCountsDownwardDoesNot) {
  // Only the vertical component is clamped: a root falling at constant acceleration gives â ≡ 0
  // → the dance scores 0 however the feet slide.
  Sequence s = static_pose(30);
  for (int t = 0; t < 30; ++t) {
    s.positions(t, 1) -= 0.001 * t * t;
    for (int f : {7, 8, 10, 11}) s.positions(t, 3 * f) += 0.01 * t;
  }
  EXPECT_EQ(foot_contact_score(s), 0.0);
}

TEST(Pfc, BadInputThrows) {
  EXPECT_THROW(foot_contact_score(static_pose(2)), std::runtime_error);
  EXPECT_THROW(physical_foot_contact({}), std::runtime_error);
}

}  // namespace
}  // namespace dancenet::eval
