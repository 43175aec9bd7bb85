// Putting a dance of the SMPL skeleton onto a character's own skeleton, whatever its rest
// pose, bone axes, proportions and units.
//
// Bones are matched by direction in world space, not by local rotation: for each mapped SMPL
// joint j with node n, the constant correction C_j (data::rest_corrections, the same one the
// BVH import uses) turns SMPL's rest bone — from j to its next mapped joint, with the body's
// left-right or up axis fixing the twist about it — onto the character's rest bone. Per frame
// the node's world rotation is
//   W_n(t) = R_j(t) · C_j⁻¹ · W_n(rest),
// so its bone points where SMPL's points and twists as SMPL's twists, whether the character
// stands in a T- or an A-pose and whatever roll its bones have. Nodes mapped to no SMPL joint
// keep their rest rotation relative to their parent. A SMPL joint without a node (a rig with
// no chest) is absorbed: the mapped joint below it turns further, so that its bone points
// along SMPL's from it to the next mapped joint.
//
// The root: the midpoint of the character's hip joints goes where SMPL's goes, scaled by s,
// the character's leg length (hip → knee → ankle, both legs, world units at rest) over SMPL's,
// plus the offset that puts it, posed like SMPL's rest pose, with its ankles at their own rest
// height (its floor and place kept); the hips node follows from its rotation. The feet: where
// SMPL's foot bears weight (motion::foot_targets' contact weights, ramped in and out), the
// character's ankle is pulled by two-bone leg IK to SMPL's ankle mapped the same way (at the
// character's own ankle height), the foot keeping its world orientation: where SMPL's foot is
// planted the character's is, on its floor. The ankle is kept under SMPL's, not at the
// character's own stance width, so that it holds still when the body turns on it; a rig with
// a wider or narrower pelvis than SMPL's (scaled) splays its legs a little there (docs/retarget.md).
#pragma once

#include "dancenet/motion/foot_plant.hpp"
#include "dancenet/motion/motion.hpp"
#include "dancenet/retarget/bone_map.hpp"
#include "dancenet/retarget/character.hpp"

#include <vector>

namespace dancenet::retarget {

struct RetargetOptions {
  bool plant_feet = true;            // leg IK on SMPL's foot contacts
  motion::FootPlantOptions feet;     // how contacts are found on the SMPL dance
};

// The dance on the character's nodes, as an animation's channels.
struct CharacterAnimation {
  float fps = 30;
  int frames = 0;
  std::vector<int> nodes;                          // the animated nodes (the mapped ones)
  std::vector<Eigen::Quaternionf> rotations;       // frames × nodes.size(), local, row t·N + i
  int root_node = -1;                              // the hips node, whose translation moves
  std::vector<Eigen::Vector3f> root_translations;  // frames, local (its parent's frame)
  float scale = 1;                                 // s: character leg length / SMPL's
};

// `dance` must be on the SMPL skeleton (data::retarget_to_smpl brings other skeletons there).
// Throws std::runtime_error for a dance that is not, or that has no frames.
CharacterAnimation retarget_motion(const motion::Motion& dance, const Character& character, const BoneMap& map,
                                   const RetargetOptions& options = {});

}  // namespace dancenet::retarget
