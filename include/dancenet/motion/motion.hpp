// The motion types every module shares: a skeleton and a motion on it.
//
// Conventions (docs/design.md, "Representations"): right-handed, +Y up, metres; quaternions are
// Eigen::Quaternionf (stored x,y,z,w), unit length; joints are ordered so that a parent
// comes before its children (parents[j] < j, parents[0] == -1).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace dancenet::motion {

struct Skeleton {
  std::vector<std::string> names;         // J joint names
  std::vector<int> parents;               // J parent indices, -1 for the root
  std::vector<Eigen::Vector3f> offsets;   // J rest offsets from the parent, metres

  int joints() const { return static_cast<int>(parents.size()); }
  int index(const std::string& name) const;  // -1 when absent
};

// A motion: frames at a fixed rate, driven by the root position and local rotations.
struct Motion {
  Skeleton skeleton;
  float fps = 30.0f;
  std::vector<Eigen::Vector3f> root_positions;      // T world positions of joint 0
  std::vector<Eigen::Quaternionf> local_rotations;  // T×J, row t*J + j, parent-relative
  std::vector<double> beats;                        // music beat times, seconds (may be empty)

  int frames() const { return static_cast<int>(root_positions.size()); }
  const Eigen::Quaternionf& rotation(int t, int j) const {
    return local_rotations[static_cast<size_t>(t) * skeleton.joints() + j];
  }
  Eigen::Quaternionf& rotation(int t, int j) {
    return local_rotations[static_cast<size_t>(t) * skeleton.joints() + j];
  }
  double duration() const { return frames() > 0 ? (frames() - 1) / double(fps) : 0.0; }
};

}  // namespace dancenet::motion
