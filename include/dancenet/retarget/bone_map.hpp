// Which node of a character plays each of SMPL's 24 joints.
//
// In order of precedence: a bone-map file the user gives (--bone-map), the VRM humanoid
// extension when the file has one (VRM 0.x "VRM", 1.0 "VRMC_vrm"), and the name rules of
// motion::smpl_joint_map (Mixamo, Ready Player Me, Rigify, Unreal, VRoid, CMU/BVH, Blender
// ".L"/"_L", ...), which the BVH retargeting of data/ shares. Only the skin's joints take part.
// A SMPL joint left unmapped is absorbed by its neighbours (a rig without a chest bends its
// spine at the bones it has); bones mapped to no SMPL joint (twists, fingers, hair, props)
// keep their rest pose relative to their parent.
#pragma once

#include "dancenet/retarget/character.hpp"

#include <array>
#include <string>

namespace dancenet::retarget {

struct BoneMap {
  std::array<int, 24> node;  // per SMPL joint (motion::smpl_skeleton order), a node index or -1
  std::string source;        // how the map was made: "VRM 1.0 humanoid", "bone names", ... (+ " and FILE")
};

// The bone-map file: a JSON object from joint to node name, with SMPL's joint names
// ("L_Elbow") or VRM's human bone names ("leftLowerArm") as keys; null unmaps a joint:
//   {"Pelvis": "root_hips", "leftUpperArm": "arm_upper.L", "Spine2": null}
// Its entries replace those found otherwise. Throws std::runtime_error naming the file for
// unreadable JSON, an unknown joint name, or a bone the character's skin does not have.
//
// After mapping, the essential joints must be there: Pelvis, a spine joint (Spine1, Spine2
// or Spine3), Head, and both legs (hip, knee, ankle) and arms (shoulder, elbow, wrist).
// Otherwise one line names the character, the joints missing and the fix:
//   "avatar.glb: no bone found for Head, L_Wrist (...); name them in a --bone-map FILE.json ..."
BoneMap map_bones(const Character& character, const std::string& bone_map_file = "");

// The VRM human bone name of SMPL joint j ("hips", "leftUpperLeg", ...).
const char* vrm_bone_name(int smpl_joint);

}  // namespace dancenet::retarget
