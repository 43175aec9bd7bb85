// Forward kinematics over the kinematic tree (parents come before children, so one pass
// in index order suffices) and the world → local inverse for rotations.
#include "dancenet/motion/kinematics.hpp"

#include <stdexcept>

namespace dancenet::motion {

void forward_kinematics_frame(const Skeleton& s, const Eigen::Vector3f& root,
                              const Eigen::Quaternionf* local, Eigen::Vector3f* pos,
                              Eigen::Quaternionf* rot) {
  pos[0] = root;
  rot[0] = local[0];
  for (int j = 1; j < s.joints(); ++j) {
    const int p = s.parents[j];
    rot[j] = rot[p] * local[j];
    pos[j] = pos[p] + rot[p] * s.offsets[j];
  }
}

WorldPose forward_kinematics(const Motion& m) {
  const int J = m.skeleton.joints(), T = m.frames();
  if (m.local_rotations.size() != static_cast<size_t>(T) * J)
    throw std::runtime_error("forward_kinematics: motion has " + std::to_string(m.local_rotations.size()) +
                             " rotations, expected frames×joints = " + std::to_string(size_t(T) * J));
  WorldPose w;
  w.positions.resize(size_t(T) * J);
  w.rotations.resize(size_t(T) * J);
  for (int t = 0; t < T; ++t)
    forward_kinematics_frame(m.skeleton, m.root_positions[t], &m.local_rotations[size_t(t) * J],
                             &w.positions[size_t(t) * J], &w.rotations[size_t(t) * J]);
  return w;
}

std::vector<Eigen::Quaternionf> world_to_local(const Skeleton& s, const std::vector<Eigen::Quaternionf>& world) {
  const int J = s.joints();
  if (world.size() % J != 0) throw std::runtime_error("world_to_local: rotation count is not a multiple of the joint count");
  std::vector<Eigen::Quaternionf> local(world.size());
  for (size_t base = 0; base < world.size(); base += J) {
    local[base] = world[base];
    for (int j = 1; j < J; ++j) local[base + j] = world[base + s.parents[j]].conjugate() * world[base + j];
  }
  return local;
}

}  // namespace dancenet::motion
