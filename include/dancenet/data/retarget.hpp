// Putting a dance on another skeleton (BVH mocap: CMU/DAZ, Reallusion CC, Mixamo, Bandai,
// ...) onto the SMPL skeleton the model trains on, taking the source's rest pose into
// account.
//
// Joints are paired by name (motion::smpl_joint_map). A BVH rest pose (all rotations zero)
// is whatever its OFFSETs draw: a T-pose, an A-pose, or a rig whose bones point along other
// axes than SMPL's. So each mapped SMPL joint j gets a constant rest correction C_j that
// carries SMPL's rest bones onto the source's rest bones:
//   - primary direction: from j to its next mapped SMPL descendant along its bone chain
//     (the Pelvis and Spine3 use Spine1 and Neck) — SMPL's vs the source's, from the OFFSETs;
//   - a second direction fixes the twist about that bone: the body's left-right axis
//     (R_Hip→L_Hip for pelvis, spine and legs; R_Shoulder→L_Shoulder for Spine3, neck and
//     head) or its up axis (Pelvis→Neck for collars and arms). C_j maps SMPL's (primary,
//     second) frame onto the source's exactly along the primary and as closely as possible
//     for the second; a missing or (near) parallel second direction leaves the shortest
//     rotation. A mapped joint with no mapped descendant (Head, hands, toes) takes its
//     nearest mapped ancestor's correction.
// Per frame, with world rotations: R_smpl(j,t) = R_src(drv[j],t) · C_j, so at the source's
// rest pose SMPL's bones point where the source's do, and afterwards every mapped bone turns
// with its source joint. The driver drv[j] is map[j], or, when the source has extra joints
// between map[j] and the next mapped joint (Reallusion's NeckTwist02 between NeckTwist01 and
// Head), the last of them, whose rotation carries the bone's final stretch (not for the
// pelvis, whose legs hang from it). An unmapped SMPL joint keeps a zero local rotation. Local rotations
// follow (motion::world_to_local). The root takes the source pelvis's world position scaled
// by SMPL's leg length over the source's (hip→knee→ankle at rest, both legs; 1 when the legs
// are not mapped), so feet stay on a floor at y = 0.
//
// Limits: a source bone that bends at several extra joints between two mapped ones is
// followed only through one rotation; a rig whose spine and legs hang from two different
// rotating root joints (Reallusion's Hip and Pelvis) has SMPL's spine base follow the legs'
// one; SMPL's fixed branch
// offsets (pelvis→hips, Spine3→collars) keep SMPL's proportions, not the source's. Measured
// figures: docs/data.md.
#pragma once

#include "dancenet/motion/motion.hpp"

#include <string>
#include <vector>

namespace dancenet::data {

// Throws std::runtime_error naming `what` when the pelvis or fewer than 12 of the 24 SMPL
// joints are found in the source skeleton. A motion already on 24 SMPL-named joints is
// returned unchanged. Fps and beats are kept.
motion::Motion retarget_to_smpl(const motion::Motion& source, const std::string& what);

// The constant rest corrections C_j (24, world frame) that retarget_to_smpl uses for
// `source` with joint map `map` (motion::smpl_joint_map); identity for unmapped joints.
std::vector<Eigen::Quaternionf> rest_corrections(const motion::Skeleton& source, const std::vector<int>& map);

// The next SMPL joint along j's bone chain that `map` maps (the one rest_corrections aligns
// j's bone with: Spine1 onwards for the pelvis, Neck for Spine3, else the only child), or -1.
int next_mapped_joint(const std::vector<int>& map, int j);

}  // namespace dancenet::data
