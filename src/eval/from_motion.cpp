// Motion → Sequence: forward kinematics, SMPL joint mapping, DESIGN.md's pose vector.
#include "dancenet/eval/from_motion.hpp"

#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <stdexcept>

namespace dancenet::eval {

Sequence sequence_from_motion(const motion::Motion& m, const std::string& name) {
  const std::vector<int> map = motion::smpl_joint_map(m.skeleton);
  const auto& smpl = motion::smpl_skeleton();
  for (int j = 0; j < 24; ++j)
    if (map.size() != 24 || map[j] < 0)
      throw std::runtime_error("eval: dance '" + name + "': no joint plays SMPL's " + smpl.names[j] +
                               " (the metrics need the 24 SMPL joints)");
  if (m.frames() == 0) throw std::runtime_error("eval: dance '" + name + "': no frames");
  const motion::WorldPose world = motion::forward_kinematics(m);
  const int J = m.skeleton.joints(), T = m.frames();
  Sequence s;
  s.name = name;
  s.fps = m.fps;
  s.joints = 24;
  s.beats = m.beats;
  s.positions.resize(T, 72);
  s.parameters.resize(T, 168);
  for (int t = 0; t < T; ++t) {
    const Eigen::Vector3d pelvis = world.positions[size_t(t) * J + map[0]].cast<double>();
    for (int j = 0; j < 24; ++j) {
      const Eigen::Vector3d p = world.positions[size_t(t) * J + map[j]].cast<double>();
      s.positions.block<1, 3>(t, 3 * j) = p.transpose();
      s.parameters.block<1, 3>(t, 7 * j) = (j == 0 ? p : Eigen::Vector3d(p - pelvis)).transpose();
      Eigen::Vector4d q = m.rotation(t, map[j]).coeffs().cast<double>();  // x, y, z, w
      // Hemisphere alignment: consecutive frames' quaternions have a non-negative dot product.
      if (t > 0 && q.dot(s.parameters.block<1, 4>(t - 1, 7 * j + 3).transpose()) < 0) q = -q;
      s.parameters.block<1, 4>(t, 7 * j + 3) = q.transpose();
    }
  }
  return s;
}

}  // namespace dancenet::eval
