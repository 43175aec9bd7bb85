// The pose-vector representation (docs/design.md) and frame-rate conversion.
//
// A pose vector holds 7 numbers per joint, joint-major: [px,py,pz,qx,qy,qz,qw]. Joint 0's
// position is its world position; every other joint's is its world position minus joint
// 0's. Rotations are the LOCAL (parent-relative) unit quaternions, hemisphere-aligned over
// time (consecutive frames of a joint have a positive dot product; frame 0 has w >= 0).
// For SMPL that is 24×7 = 168 numbers per frame.
#pragma once

#include "dancenet/motion/motion.hpp"

#include <Eigen/Core>

namespace dancenet::motion {

constexpr int kPoseStride = 7;  // numbers per joint in a pose vector

// Motion → T × (7·J) matrix, one frame per row.
Eigen::MatrixXf to_pose_vectors(const Motion& motion);

// Pose vectors → motion on `skeleton` at `fps`: joint 0's position drives the root and the
// rotations are renormalised (the other joints' positions are auxiliary and ignored).
// Throws when the column count is not 7·J or a value is not finite.
Motion from_pose_vectors(const Eigen::MatrixXf& poses, const Skeleton& skeleton, float fps);

// The same motion at another frame rate (e.g. 30 ⇄ 60): frame k is at time k/fps, from 0
// to the last whole frame within the duration; root positions interpolate linearly,
// rotations by slerp. Beats are kept.
Motion resample(const Motion& motion, float fps);

// Frames [first, first+count) of a motion (beats shifted by first/fps, those outside
// dropped).
Motion slice_frames(const Motion& motion, int first, int count);

}  // namespace dancenet::motion
