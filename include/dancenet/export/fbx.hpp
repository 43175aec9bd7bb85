// FBX export of a dance, written natively (binary FBX 7.4, no Autodesk SDK): what Maya,
// MotionBuilder, Unity and Unreal import. The same scene as the glTF export, in FBX's terms:
//
//   GlobalSettings  Y up, Z front, X right (right-handed, Maya's Y-up), UnitScaleFactor 1:
//                   centimetres, as Maya expects; every position is written ×100.
//   Model LimbNode  one per joint, named as the skeleton names them, parented as it does,
//                   each with a NodeAttribute "Skeleton". Lcl Translation = rest offset
//                   (the pelvis: its bind position), Lcl Rotation 0 (rest rotations are
//                   identity, so no PreRotation), RotationActive 1, RotationOrder 0 (XYZ).
//   Model Mesh      "body": the capsule body of body_mesh.hpp (one Geometry, normals per
//                   polygon vertex, three materials by side), at the scene root, skinned by a
//                   Deformer "Skin" with one "Cluster" per joint (Indexes, Weights 1,
//                   TransformLink = the joint's bind matrix, Transform = its inverse; the
//                   mesh sits at the origin) and a Pose "BindPose" of every node.
//   Animation       one AnimationStack "dance" with one AnimationLayer: an AnimationCurveNode
//                   "T" on the pelvis's Lcl Translation and an "R" on every joint's Lcl
//                   Rotation, three AnimationCurves each (degrees for rotations, cm for
//                   translation), times in FBX ticks (46186158000 per second).
//     linear    one key per frame, linear interpolation, angles continuous frame to frame.
//     curves    cubic keys with user, broken tangents (KeyAttrFlags 0x8|0x400|0x800; slopes
//               per second in KeyAttrDataFloat, default 1/3 weights, unweighted): the
//               translation carries the pelvis's Hermite tracks exactly (its knots, values
//               and one-sided slopes); rotations are Euler angles of the quaternion curves,
//               keyed at their knots, halved where the angle cubics stray (euler_keys.hpp).
//
// docs/export.md has the layout, the accuracy and what the consumers checked make of it.
#pragma once

#include "dancenet/export/gltf.hpp"
#include "dancenet/motion/motion.hpp"

#include <string>

namespace dancenet::exporter {

// FBX's time unit: ticks per second.
inline constexpr long long kFbxTicksPerSecond = 46186158000LL;

// Writes `motion` to `path` (.fbx), atomically. `options` are the glTF export's: sampling,
// tracks (required for curves), song and tempo (stored as the Document's properties
// "dancenet_song", "dancenet_tempo_bpm", with "dancenet_fps" and "dancenet_sampling") and
// generator (the Creator). Throws
// std::runtime_error naming the path (or the export) on what write_gltf refuses: a missing
// folder, no permission, a full disk, a bad motion, missing or disagreeing tracks.
void write_fbx(const std::string& path, const motion::Motion& motion, const GltfOptions& options = {});

}  // namespace dancenet::exporter
