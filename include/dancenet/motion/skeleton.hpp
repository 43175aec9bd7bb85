// Loading and checking skeletons: the SMPL 24-joint skeleton this program ships
// (data/smpl_skeleton.json) and any skeleton in the same JSON form.
#pragma once

#include <array>

#include "dancenet/motion/motion.hpp"

#include <string>

namespace dancenet::motion {

// Reads {"joints": [J names], "parents": [J ints, -1 for the root], "offsets": [J×3 metres]}.
// Throws std::runtime_error naming the file on missing fields, wrong lengths, non-finite
// offsets, duplicate names, or parents that do not come before their children.
Skeleton load_skeleton(const std::string& json_path);

// The SMPL skeleton the project ships (data/smpl_skeleton.json, core::resource_path),
// loaded once on first use.
const Skeleton& smpl_skeleton();

// The 15 main SMPL joints the motion statistics and move energies use: pelvis, hips, knees,
// ankles, Spine3, head, shoulders, elbows, wrists (pelvis first).
inline constexpr std::array<int, 15> kSmplMainJoints = {0, 1, 2, 4, 5, 7, 8, 9, 15, 16, 17, 18, 19, 20, 21};

// Checks the invariants of motion.hpp (parents[0] == -1, 0 <= parents[j] < j for j > 0,
// one name and one finite offset per joint, unique names); `what` names the source in the
// error message.
void validate_skeleton(const Skeleton& skeleton, const std::string& what);

// The children of each joint, in index order.
std::vector<std::vector<int>> children(const Skeleton& skeleton);

}  // namespace dancenet::motion
