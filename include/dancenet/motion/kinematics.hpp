// Forward kinematics (root position + local rotations → world positions and rotations)
// and its inverse for rotations (world rotations → local).
#pragma once

#include "dancenet/motion/motion.hpp"

#include <vector>

namespace dancenet::motion {

// World positions (metres) and world rotations of every joint of every frame, rows t*J + j.
struct WorldPose {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Quaternionf> rotations;
};

// For each frame: joint 0 sits at root_positions[t] with rotation local[0] (offsets[0] is
// not added); a child c of p has rotation world[p]*local[c] and position
// pos[p] + world[p]*offsets[c]. Local rotations are used as stored (callers normalise).
WorldPose forward_kinematics(const Motion& motion);

// One frame of forward kinematics: `local` holds J rotations, outputs are resized to J.
void forward_kinematics_frame(const Skeleton& skeleton, const Eigen::Vector3f& root_position,
                              const Eigen::Quaternionf* local, Eigen::Vector3f* positions,
                              Eigen::Quaternionf* rotations);

// Inverse of FK for rotations: local[c] = conj(world[p]) * world[c], local[0] = world[0].
// `world` holds T×J rotations (rows t*J + j); so does the result.
std::vector<Eigen::Quaternionf> world_to_local(const Skeleton& skeleton,
                                               const std::vector<Eigen::Quaternionf>& world);

}  // namespace dancenet::motion
