// Root travel from the supporting foot, and curve slopes from the knots.
#include "dancenet/motion/hermite.hpp"
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/skeleton.hpp"
#include "dancenet/motion/support_foot.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dancenet::motion {
namespace {

// The rest pose gliding forward at 0.5 m/s with the left leg lifted a little: both feet
// slide with the pelvis.
Motion gliding(int frames) {
  Motion m;
  m.skeleton = smpl_skeleton();
  m.fps = 30;
  for (int t = 0; t < frames; ++t) {
    m.root_positions.emplace_back(0, 0.9f, 0.5f * t / m.fps);
    for (int j = 0; j < m.skeleton.joints(); ++j)
      m.local_rotations.push_back(j == 1 ? Eigen::Quaternionf(Eigen::AngleAxisf(-0.2f, Eigen::Vector3f::UnitX()))
                                         : Eigen::Quaternionf::Identity());
  }
  return m;
}

Eigen::Vector3f ankle(const Motion& m, int t, int j) {
  const WorldPose w = forward_kinematics(m);
  return w.positions[size_t(t) * m.skeleton.joints() + j];
}

TEST(SupportFoot, TheStandingFootHoldsAndTheCorrectionLeaksAway) {
  Motion held = gliding(60), leaky = gliding(60);
  root_from_support_foot(held, 0);
  // The right ankle (8) is the lower one and bears the weight: it no longer moves.
  for (int t = 1; t < 60; ++t) EXPECT_LT((ankle(held, t, 8) - ankle(held, 0, 8)).norm(), 1e-5f) << t;
  // Heights are kept.
  for (int t = 0; t < 60; ++t) EXPECT_EQ(held.root_positions[t].y(), 0.9f);
  // With a 1 s leak the body follows the given root over seconds: after 2 s it has
  // travelled most of the way the given root went, but far less than without planting.
  root_from_support_foot(leaky, 1.0);
  const float given = 0.5f * 59 / 30, travelled = leaky.root_positions[59].z() - leaky.root_positions[0].z();
  EXPECT_GT(travelled, 0.5f * given);
  EXPECT_LT(travelled, 0.95f * given);
  EXPECT_LT((ankle(leaky, 1, 8) - ankle(leaky, 0, 8)).norm(), 0.2f * 0.5f / 30);  // held at first
}

TEST(SupportFoot, OtherSkeletonsAreRefused) {
  Motion m;
  m.skeleton.parents = {-1, 0};
  m.skeleton.offsets.assign(2, Eigen::Vector3f::Zero());
  m.skeleton.names = {"a", "b"};
  m.root_positions.assign(2, Eigen::Vector3f::Zero());
  m.local_rotations.assign(4, Eigen::Quaternionf::Identity());
  EXPECT_THROW(root_from_support_foot(m), std::runtime_error);
}

TEST(KnotSlopes, SlopesComeFromTheNeighbouringKnotsAndMatchAcrossKeys) {
  // One parameter over two 0.5 s intervals with knots on a line v = 2t except one bump.
  CurveFit fit;
  for (int i = 0; i < 2; ++i) {
    CurveInterval in{0.5 * i, 0.5 * (i + 1), std::vector<HermiteCurve>(1)};
    HermiteCurve& c = in.curves[0];
    c.p1 = float(2 * in.begin_s), c.p4 = float(2 * in.end_s);
    c.p2 = float(2 * (in.begin_s + 0.5 / 3)), c.p3 = float(2 * (in.begin_s + 1.0 / 3));
    c.s1 = c.s2 = c.s3 = c.s4 = 0;  // eased: the body would stop at every knot
    fit.intervals.push_back(in);
  }
  knot_slopes(fit);
  // On a line every slope is the line's: 2 per second = 1 per unit of a 0.5 s interval.
  for (const CurveInterval& in : fit.intervals)
    for (float s : {in.curves[0].s1, in.curves[0].s2, in.curves[0].s3, in.curves[0].s4}) EXPECT_NEAR(s, 1.0f, 1e-5f);
  // The curve then is the line itself, between knots too.
  for (float u : {0.1f, 0.5f, 0.9f}) EXPECT_NEAR(fit.intervals[1].curves[0](u), 2 * (0.5f + 0.5f * u), 1e-5f);
}

}  // namespace
}  // namespace dancenet::motion
