// Foot planting: a foot that bears weight stays put while the body moves over it.
#include "dancenet/motion/foot_plant.hpp"

#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/skeleton.hpp"
#include "dancenet/synth/move.hpp"
#include "dancenet/synth/pose.hpp"

#include <gtest/gtest.h>

namespace dancenet::synth {
namespace {

// Standing with slightly bent knees, the pelvis gliding forward at `speed` m/s: without
// planting both feet slide along with it.
motion::Motion gliding(float speed, int frames) {
  motion::Motion m;
  m.skeleton = motion::smpl_skeleton();
  m.fps = 30;
  PoseChannels p{};
  for (int side : {0, 1}) {
    p[3 * (side ? kRHip : kLHip)] = -15;
    p[3 * (side ? kRKnee : kLKnee)] = 30;
    p[3 * (side ? kRAnkle : kLAnkle)] = -15;
  }
  JointRotations r;
  for (int j = 0; j < kMoveJoints; ++j) r[j] = joint_rotation(p, j);
  const float h = floor_height(r);
  for (int t = 0; t < frames; ++t) {
    m.root_positions.emplace_back(0, h, speed * t / m.fps);
    for (int j = 0; j < kMoveJoints; ++j) m.local_rotations.push_back(r[j]);
  }
  return m;
}

TEST(FootPlant, APlantedFootStaysWhereItLandedUntilTheBodyPullsItAlong) {
  // 0.2 m/s for 16 frames carries the pelvis 10 cm: the feet stay for the first 5 cm of it,
  // then follow at 5 cm (the leash), so they move 5 cm instead of 10.
  motion::Motion m = gliding(0.2f, 16);
  const motion::WorldPose before = motion::forward_kinematics(m);
  motion::plant_feet(m);
  const motion::WorldPose w = motion::forward_kinematics(m);
  const int J = m.skeleton.joints(), T = m.frames();
  for (int ankle : {kLAnkle, kRAnkle}) {
    auto at = [&](const motion::WorldPose& p, int t) { return p.positions[size_t(t) * J + ankle]; };
    for (int t = 0; t < 7; ++t) EXPECT_LT((at(w, t) - at(w, 0)).norm(), 0.002f) << "ankle " << ankle << " frame " << t;
    const float moved = (at(w, T - 1) - at(w, 0)).norm(), glided = (at(before, T - 1) - at(before, 0)).norm();
    EXPECT_NEAR(glided, 0.1f, 1e-3f);
    EXPECT_NEAR(moved, glided - 0.05f, 0.01f) << "ankle " << ankle;
    // The ankle's height is kept.
    for (int t = 0; t < T; ++t) EXPECT_NEAR(at(w, t).y(), at(before, t).y(), 1e-3f);
  }
  // The pelvis still moved: the legs, not the root, did the work.
  EXPECT_NEAR(m.root_positions.back().z() - m.root_positions.front().z(), 0.2f * (T - 1) / 30, 1e-5);
}

TEST(FootPlant, AFootInTheAirIsLeftAlone) {
  motion::Motion m = gliding(0.2f, 16);
  for (Eigen::Vector3f& r : m.root_positions) r.y() += 0.3f;  // a long jump: no contact
  const motion::Motion before = m;
  motion::plant_feet(m);
  for (size_t i = 0; i < m.local_rotations.size(); ++i)
    ASSERT_LT(m.local_rotations[i].angularDistance(before.local_rotations[i]), 1e-6f);
}

}  // namespace
}  // namespace dancenet::synth
