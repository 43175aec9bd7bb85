// Putting a dance on another skeleton (BVH mocap: CMU, Mixamo, Bandai, ...) onto the SMPL
// skeleton the model trains on.
//
// The simple transfer that training pairs need, not a general retargeter: each SMPL joint
// takes the WORLD rotation of the source joint motion::smpl_joint_map names for it (a joint
// with no counterpart takes its parent's, i.e. a zero local rotation), the pelvis takes the
// source root's position, and the local rotations follow from the world ones. That is
// right when the source's rest pose is a T-pose with bones pointing as SMPL's do (most
// mocap BVH); an A-pose rest shows up as arms held lower by the rest-pose difference.
// docs/data.md lists what was checked.
#pragma once

#include "dancenet/motion/motion.hpp"

#include <string>


namespace dancenet::data {

// Throws std::runtime_error naming `what` when the pelvis or fewer than 12 of the 24 SMPL
// joints are found in the source skeleton. A motion already on 24 SMPL-named joints is
// returned unchanged.
motion::Motion retarget_to_smpl(const motion::Motion& source, const std::string& what);

}  // namespace dancenet::data
