// Motion → Sequence: forward kinematics, SMPL joint mapping, the motion module's pose vectors.
#include "dancenet/eval/from_motion.hpp"

#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/pose.hpp"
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
  const Eigen::MatrixXf poses = motion::to_pose_vectors(m);
  const int J = m.skeleton.joints(), T = m.frames();
  Sequence s;
  s.name = name;
  s.fps = m.fps;
  s.joints = 24;
  s.beats = m.beats;
  s.positions.resize(T, 72);
  s.parameters.resize(T, 168);
  for (int j = 0; j < 24; ++j) {
    s.parameters.middleCols<7>(7 * j) = poses.middleCols<7>(7 * map[j]).cast<double>();
    for (int t = 0; t < T; ++t)
      s.positions.block<1, 3>(t, 3 * j) = world.positions[size_t(t) * J + map[j]].cast<double>().transpose();
  }
  return s;
}

}  // namespace dancenet::eval
