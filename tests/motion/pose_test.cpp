// Pose vectors (DESIGN.md layout) and 30 ⇄ 60 fps resampling.
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/pose.hpp"
#include "dancenet/motion/skeleton.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

namespace dancenet::motion {
namespace {

TEST(PoseVector, LayoutIsJointMajorPositionsThenQuaternions) {
  Motion m = testing::smooth_motion(smpl_skeleton(), 30, 30, 1);
  // Flip signs to test hemisphere alignment: the rotation is the same, the stored sign not.
  for (int t = 1; t < 30; t += 2) m.rotation(t, 5).coeffs() *= -1;
  const Eigen::MatrixXf p = to_pose_vectors(m);
  ASSERT_EQ(p.rows(), 30);
  ASSERT_EQ(p.cols(), 168);
  const WorldPose w = forward_kinematics(m);
  for (int t = 0; t < 30; ++t) {
    EXPECT_LT((p.block<1, 3>(t, 0).transpose() - m.root_positions[t]).norm(), 1e-6f);
    const Eigen::Vector3f rel = w.positions[t * 24 + 20] - w.positions[t * 24];
    EXPECT_LT((p.block<1, 3>(t, 7 * 20).transpose() - rel).norm(), 1e-6f);
    const Eigen::Vector4f q = p.block<1, 4>(t, 7 * 5 + 3).transpose();
    EXPECT_NEAR(std::abs(q.dot(m.rotation(t, 5).coeffs())), 1.0f, 1e-5f);
    if (t > 0) {
      for (int j = 0; j < 24; ++j)
        EXPECT_GT((p.block<1, 4>(t, 7 * j + 3).dot(p.block<1, 4>(t - 1, 7 * j + 3))), 0) << t << " " << j;
    }
  }
  EXPECT_GE(p(0, 3 + 3), 0);  // frame 0: w >= 0
}

TEST(PoseVector, RoundTripsToTheSameMotion) {
  const Motion m = testing::smooth_motion(smpl_skeleton(), 40, 60, 2, 2.5f);
  const Motion r = from_pose_vectors(to_pose_vectors(m), m.skeleton, 60);
  ASSERT_EQ(r.frames(), 40);
  for (int t = 0; t < 40; ++t) {
    EXPECT_LT((r.root_positions[t] - m.root_positions[t]).norm(), 1e-6f);
    for (int j = 0; j < 24; ++j) EXPECT_LT(angle_between(r.rotation(t, j), m.rotation(t, j)), 1e-5f);
  }
  EXPECT_THROW(from_pose_vectors(Eigen::MatrixXf::Zero(3, 167), m.skeleton, 30), std::runtime_error);
  Eigen::MatrixXf bad = to_pose_vectors(m);
  bad(3, 10) = std::nanf("");
  EXPECT_THROW(from_pose_vectors(bad, m.skeleton, 30), std::runtime_error);
}

TEST(Resample, ThirtyToSixtyAndBack) {
  const Motion m = testing::smooth_motion(smpl_skeleton(), 61, 30, 3);
  const Motion up = resample(m, 60);
  ASSERT_EQ(up.frames(), 121);
  EXPECT_EQ(up.fps, 60.0f);
  // Even frames are the originals; odd frames are the slerp midpoints.
  for (int t = 0; t < 61; ++t)
    for (int j = 0; j < 24; ++j) EXPECT_LT(angle_between(up.rotation(2 * t, j), m.rotation(t, j)), 1e-5f);
  EXPECT_LT(angle_between(up.rotation(7, 4), qslerp(m.rotation(3, 4), m.rotation(4, 4), 0.5f)), 1e-5f);
  const Motion back = resample(up, 30);
  ASSERT_EQ(back.frames(), 61);
  for (int t = 0; t < 61; ++t) {
    EXPECT_LT((back.root_positions[t] - m.root_positions[t]).norm(), 1e-6f);
    for (int j = 0; j < 24; ++j) EXPECT_LT(angle_between(back.rotation(t, j), m.rotation(t, j)), 1e-5f);
  }
  // 60 → 30 → 60 of smooth motion: the dropped frames come back within a small tolerance.
  const Motion fine = testing::smooth_motion(smpl_skeleton(), 121, 60, 4);
  const Motion again = resample(resample(fine, 30), 60);
  float worst = 0;
  for (int t = 0; t < 121; ++t)
    for (int j = 0; j < 24; ++j) worst = std::max(worst, angle_between(again.rotation(t, j), fine.rotation(t, j)));
  EXPECT_LT(worst, 0.02f);  // radians, ≈1.1°, at up to ~8 rad/s
}

TEST(Slice, KeepsFramesAndShiftsBeats) {
  Motion m = testing::smooth_motion(smpl_skeleton(), 20, 10, 5);
  m.beats = {0.2, 0.5, 1.5};
  const Motion s = slice_frames(m, 3, 10);
  EXPECT_EQ(s.frames(), 10);
  EXPECT_EQ(s.rotation(0, 7).coeffs(), m.rotation(3, 7).coeffs());
  ASSERT_EQ(s.beats.size(), 1u);
  EXPECT_NEAR(s.beats[0], 0.2, 1e-9);
  EXPECT_THROW(slice_frames(m, 15, 10), std::runtime_error);
}

}  // namespace
}  // namespace dancenet::motion
