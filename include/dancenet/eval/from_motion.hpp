// The bridge from the shared Motion type (and motion files) to the eval module's plain data.
#pragma once

#include "dancenet/eval/sequence.hpp"
#include "dancenet/motion/motion.hpp"

#include <string>

namespace dancenet::eval {

// A Sequence of the 24 SMPL joints of `m`: positions by forward kinematics (world, metres),
// parameters the motion module's pose vectors (motion::to_pose_vectors: joint 0's world
// position, the others' minus joint 0's; local rotations xyzw, hemisphere-aligned) of the
// joints that play the SMPL joints, and the motion's fps and beats.
// A motion on another skeleton (BVH) is mapped to SMPL by joint names (motion::smpl_joint_map);
// throws std::runtime_error naming `name` when a SMPL joint has no counterpart.
Sequence sequence_from_motion(const motion::Motion& m, const std::string& name);

}  // namespace dancenet::eval
