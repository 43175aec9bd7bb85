// Pose channels → rotations, joint limits and mirroring for the synthetic dance.
#include "dancenet/synth/pose.hpp"

#include <algorithm>

namespace dancenet::synth {

int mirror_joint(int j) {
  static const int m[kSmplJoints] = {0, 2, 1, 3, 5, 4, 6, 8, 7, 9, 11, 10,
                                     12, 14, 13, 15, 17, 16, 19, 18, 21, 20, 23, 22};
  return m[j];
}

bool is_right_joint(int j) { return mirror_joint(j) < j; }

const std::array<JointLimit, kSmplJoints>& joint_limits() {
  // Ranges of motion in the spirit of clinical tables (hip flexion ~120°, knee ~140°,
  // shoulder elevation ~180° from hanging), narrowed to what a dancer uses comfortably.
  using V = Eigen::Vector3f;
  static const JointLimit pelvis{V(-25, -60, -20), V(35, 60, 20)};
  static const JointLimit hip{V(-110, -40, -25), V(40, 50, 70)};
  static const JointLimit spine{V(-20, -25, -20), V(35, 25, 20)};
  static const JointLimit knee{V(0, -5, -5), V(140, 5, 5)};
  static const JointLimit ankle{V(-45, -25, -25), V(50, 25, 25)};
  static const JointLimit foot{V(-40, -10, -10), V(30, 10, 10)};
  static const JointLimit neck{V(-35, -45, -30), V(45, 45, 30)};
  static const JointLimit collar{V(-20, -25, -15), V(20, 25, 30)};
  static const JointLimit head{V(-35, -50, -30), V(40, 50, 30)};
  static const JointLimit shoulder{V(-90, -110, -85), V(90, 50, 95)};
  static const JointLimit elbow{V(-70, -150, -10), V(70, 0, 10)};
  static const JointLimit wrist{V(-60, -60, -45), V(60, 60, 45)};
  static const JointLimit hand{V(-20, -30, -20), V(20, 30, 20)};
  static const std::array<JointLimit, kSmplJoints> limits = {
      pelvis, hip, hip, spine, knee, knee, spine, ankle, ankle, spine, foot, foot,
      neck, collar, collar, head, shoulder, shoulder, elbow, elbow, wrist, wrist, hand, hand};
  return limits;
}

void clamp_to_limits(PoseChannels& pose) {
  const auto& lim = joint_limits();
  for (int j = 0; j < kSmplJoints; ++j)
    for (int a = 0; a < 3; ++a) pose[3 * j + a] = std::clamp(pose[3 * j + a], lim[j].lo[a], lim[j].hi[a]);
}

bool within_limits(const PoseChannels& pose, float slack) {
  const auto& lim = joint_limits();
  for (int j = 0; j < kSmplJoints; ++j)
    for (int a = 0; a < 3; ++a)
      if (!(pose[3 * j + a] >= lim[j].lo[a] - slack && pose[3 * j + a] <= lim[j].hi[a] + slack)) return false;
  return true;
}

Eigen::Quaternionf joint_rotation(const PoseChannels& pose, int j) {
  constexpr float kDeg = 3.14159265358979f / 180.0f;
  const float sign = is_right_joint(j) ? -1.0f : 1.0f;
  const float x = pose[3 * j] * kDeg, y = sign * pose[3 * j + 1] * kDeg, z = sign * pose[3 * j + 2] * kDeg;
  return Eigen::Quaternionf(Eigen::AngleAxisf(y, Eigen::Vector3f::UnitY())) *
         Eigen::Quaternionf(Eigen::AngleAxisf(z, Eigen::Vector3f::UnitZ())) *
         Eigen::Quaternionf(Eigen::AngleAxisf(x, Eigen::Vector3f::UnitX()));
}

PoseChannels mirror_pose(const PoseChannels& pose) {
  PoseChannels m = pose;
  for (int j = 0; j < kSmplJoints; ++j) {
    const int o = mirror_joint(j);
    for (int a = 0; a < 3; ++a) m[3 * j + a] = pose[3 * o + a];
    if (o == j) {  // a centre joint mirrors onto itself: its yaw and side bend flip
      m[3 * j + 1] = -pose[3 * j + 1];
      m[3 * j + 2] = -pose[3 * j + 2];
    }
  }
  m[kRootX] = -pose[kRootX];
  return m;
}

}  // namespace dancenet::synth
