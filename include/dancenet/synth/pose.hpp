// Dance poses as animation channels, the way an animator keys them: three Euler angles per
// SMPL joint plus the root's horizontal offset. Channels are interpolated over time (they
// are the synthetic dance's f-curves) and turned into local quaternions at the end.
//
// Angles are degrees, "anatomical": a right-side joint's y and z angles are stored as its
// left twin's would be (mirrored), so the same numbers mean the same movement on either
// side, and mirroring a pose is swapping the sides. Local rotation = Ry(y) · Rz(z) · Rx(x)
// in SMPL axes (+x the body's left, +y up, +z forward), right-side joints with y, z negated.
// Meaning of positive angles (left side): hip x<0 thigh forward, z>0 leg outward; knee
// x>0 bend; ankle x>0 toes down; spine/neck/head x>0 bend forward, y>0 turn left;
// shoulder z>0 arm up, y<0 arm forward, x twist; elbow y<0 bend; collar z>0 shrug.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>

namespace dancenet::synth {

inline constexpr int kSmplJoints = 24;
inline constexpr int kRootX = 3 * kSmplJoints;      // channel: root offset to the left, metres
inline constexpr int kRootZ = 3 * kSmplJoints + 1;  // channel: root offset forward, metres
inline constexpr int kPoseChannels = 3 * kSmplJoints + 2;
using PoseChannels = std::array<float, kPoseChannels>;

// SMPL joint indices (data/smpl_skeleton.json order).
enum SmplJoint : int {
  kPelvis, kLHip, kRHip, kSpine1, kLKnee, kRKnee, kSpine2, kLAnkle, kRAnkle, kSpine3, kLFoot, kRFoot,
  kNeck, kLCollar, kRCollar, kHead, kLShoulder, kRShoulder, kLElbow, kRElbow, kLWrist, kRWrist, kLHand, kRHand
};

// The joint on the other side (itself for the spine, neck, head and pelvis).
int mirror_joint(int joint);
bool is_right_joint(int joint);

// Plausible range of each joint's anatomical angles, degrees (lo, hi per axis x, y, z).
struct JointLimit { Eigen::Vector3f lo, hi; };
const std::array<JointLimit, kSmplJoints>& joint_limits();

// Clamps every angle into its joint's limits.
void clamp_to_limits(PoseChannels& pose);
// True when every angle is within its limits (plus `slack_deg`).
bool within_limits(const PoseChannels& pose, float slack_deg = 0.0f);

// The local (parent-relative) rotation of `joint` in `pose`.
Eigen::Quaternionf joint_rotation(const PoseChannels& pose, int joint);

// The left/right mirror image: sides swapped, the body's own yaw, side bend and the
// root's lateral offset negated.
PoseChannels mirror_pose(const PoseChannels& pose);

}  // namespace dancenet::synth
