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
// no chest) is absorbed: the nodes around it follow their own joints.
//
// The root: the hips node's world position is s·p_pelvis(t) + δ, s the character's leg length
// (hip → knee → ankle, both legs, world units at rest) over SMPL's, δ the offset that puts the
// character standing at rest where SMPL stands at rest (floor and place kept). The feet: where
// SMPL's foot bears weight (motion::foot_targets' contact weights, ramped in and out), the
// character's ankle is pulled by two-bone leg IK to SMPL's ankle mapped the same way (lifted
// to the character's own rest ankle height), the foot keeping its world orientation; so where
// SMPL's foot is planted the character's is, on its floor, whatever its hip width or leg
// proportions. (SMPL's own ankle, not plant_feet's held target: a dance whose foot slides a
// little keeps its bone directions rather than bending the leg away from them.)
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
