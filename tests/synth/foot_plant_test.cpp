// Foot planting: a foot that bears weight stays put while the body moves over it.
#include "dancenet/motion/foot_plant.hpp"

#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/skeleton.hpp"
#include "dancenet/synth/move.hpp"
#include "dancenet/synth/pose.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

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

// The horizontal offset of each ankle from where the motion put it, per frame: what planting did.
std::vector<Eigen::Vector2f> correction(const motion::Motion& before, const motion::Motion& after, int ankle) {
  const motion::WorldPose a = motion::forward_kinematics(before), b = motion::forward_kinematics(after);
  const int J = before.skeleton.joints();
  std::vector<Eigen::Vector2f> out;
  for (int t = 0; t < before.frames(); ++t) {
    const Eigen::Vector3f d = b.positions[size_t(t) * J + ankle] - a.positions[size_t(t) * J + ankle];
    out.emplace_back(d.x(), d.z());
  }
  return out;
}

// How fast the correction changes at most after frame `from`, m/s.
float fastest_change(const std::vector<Eigen::Vector2f>& c, int from) {
  float v = 0;
  for (size_t t = from; t + 1 < c.size(); ++t) v = std::max(v, (c[t + 1] - c[t]).norm() * 30);
  return v;
}

// The pelvis glides 19 cm and stops; the feet, held on a 10 cm leash, are left 10 cm behind.
// Then it hops (5 cm up for `hop` frames: the contact ends) and lands again, still. Returns the
// horizontal corrections of the left ankle planted without and with a soft release.
std::array<std::vector<Eigen::Vector2f>, 2> hop_and_land(int hop) {
  motion::Motion m = gliding(0.3f, 60);
  for (int t = 20; t < 60; ++t) m.root_positions[t].z() = m.root_positions[19].z();
  for (int t = 20; t < 20 + hop; ++t) m.root_positions[t].y() += 0.05f;
  motion::FootPlantOptions hard;
  hard.leash = 0.10f;
  motion::FootPlantOptions soft = hard;
  soft.release_speed = 0.25f;
  motion::Motion a = m, b = m;
  motion::plant_feet(a, hard);
  motion::plant_feet(b, soft);
  return {correction(m, a, kLAnkle), correction(m, b, kLAnkle)};
}

TEST(FootPlant, ASoftReleaseClosesTheGapSmoothly) {
  const auto [hard, soft] = hop_and_land(20);
  EXPECT_NEAR(hard[19].norm(), 0.10f, 0.01f);  // the gap at the release
  EXPECT_NEAR(soft[19].norm(), 0.10f, 0.01f);
  // A linear 5-frame blend closes 10 cm at 0.6 m/s; the soft one, smoothstep over 0.4 s,
  // peaks at 1.5 × 0.25 m/s.
  EXPECT_GT(fastest_change(hard, 19), 0.55f);
  EXPECT_LT(fastest_change(soft, 19), 0.40f);
  // Smoothstep starts and ends at rest: 6 × 10 cm / 0.4² = 3.75 m/s² at most (a linear blend
  // of the same length jumps to its speed at once: 7.5 m/s² in a frame).
  float jolt = 0;
  for (size_t t = 19; t + 1 < soft.size(); ++t) jolt = std::max(jolt, (soft[t + 1] - 2 * soft[t] + soft[t - 1]).norm() * 900);
  EXPECT_LT(jolt, 5.0f);
  EXPECT_LT(soft.back().norm(), 1e-3f);  // and the foot is back under the body in the end
}

TEST(FootPlant, ABlendOutIntoTheNextContactMovesTheFootOnContinuously) {
  // A 6-frame hop: the soft release's blend out still runs when the next contact blends in.
  // The ankle then goes from one hold to the other without a jump (taking the stronger of the
  // two holds alone would move it 5 cm in one frame, 1.7 m/s).
  const auto [hard, soft] = hop_and_land(6);
  EXPECT_LT(fastest_change(soft, 19), 0.70f);
  EXPECT_LT(soft.back().norm(), 1e-3f);
}

TEST(FootPlant, ReachLetsAFootSlideRatherThanLockTheLegStraight) {
  // Held for good (a 1 m leash) while the pelvis glides 30 cm: the leg would have to straighten.
  motion::Motion m = gliding(0.3f, 31);
  motion::FootPlantOptions o;
  o.leash = 1.0f;
  motion::Motion held = m, reached = m;
  motion::plant_feet(held, o);
  o.reach = 0.985f;
  motion::plant_feet(reached, o);
  auto straightest = [](const motion::Motion& x) {  // the largest hip–ankle distance / leg length
    const motion::WorldPose w = motion::forward_kinematics(x);
    const int J = x.skeleton.joints();
    float most = 0;
    for (int t = 0; t < x.frames(); ++t)
      for (auto [h, k, a] : {std::array{kLHip, kLKnee, kLAnkle}, std::array{kRHip, kRKnee, kRAnkle}}) {
        auto P = [&](int j) { return w.positions[size_t(t) * J + j]; };
        most = std::max(most, (P(a) - P(h)).norm() / ((P(k) - P(h)).norm() + (P(a) - P(k)).norm()));
      }
    return most;
  };
  EXPECT_GT(straightest(held), 0.999f);
  EXPECT_LT(straightest(reached), 0.986f);
  // The foot still holds until the leg reaches that far, then slides.
  const std::vector<Eigen::Vector2f> c = correction(m, reached, kLAnkle);
  EXPECT_NEAR(c[3].norm(), 0.03f, 0.005f);
  EXPECT_LT(c.back().norm(), correction(m, held, kLAnkle).back().norm() - 0.05f);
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
