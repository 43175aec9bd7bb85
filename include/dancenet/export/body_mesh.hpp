// A procedural body for a skeleton, so a dance is visible in any viewer: one capsule per
// bone (parent joint → child joint) and a sphere for each head joint, rigidly skinned to the
// bone's parent joint, in the bind pose (rest pose, all local rotations identity, pelvis at
// `bind_root` so the feet rest on y = 0).
//
// The body is split by side, by the joint names' prefix ("L_"/"Left" left, "R_"/"Right"
// right, anything else centre), so viewers and previews can colour left and right apart.
#pragma once

#include "dancenet/motion/motion.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace dancenet::exporter {

enum class BodySide { left = 0, centre = 1, right = 2 };

struct BodyPart {
  BodySide side = BodySide::centre;
  std::vector<Eigen::Vector3f> positions;  // bind pose, metres
  std::vector<Eigen::Vector3f> normals;    // unit, outward
  std::vector<int> joints;                 // the one joint each vertex follows
  std::vector<std::uint32_t> indices;      // triangles, counter-clockwise seen from outside
};

struct BodyMesh {
  std::vector<BodyPart> parts;                   // one per side that has geometry
  Eigen::Vector3f bind_root;                     // pelvis position in the bind pose
  std::vector<Eigen::Vector3f> bind_positions;   // J joint positions in the bind pose
};

// The side a joint name belongs to (see above).
BodySide side_of(const std::string& joint_name);

// The body of `skeleton` (any skeleton satisfying motion.hpp's invariants).
BodyMesh make_body_mesh(const motion::Skeleton& skeleton);

// Base colour (linear RGB) of each side: warm left, cool right, light grey centre.
std::array<float, 3> side_colour(BodySide side);

}  // namespace dancenet::exporter
