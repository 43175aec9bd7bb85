// World-rotation transfer onto SMPL (see retarget.hpp).
#include "dancenet/data/retarget.hpp"

#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/quaternion.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <algorithm>
#include <stdexcept>

namespace dancenet::data {

motion::Motion retarget_to_smpl(const motion::Motion& source, const std::string& what) {
  const motion::Skeleton& smpl = motion::smpl_skeleton();
  if (source.skeleton.names == smpl.names) return source;
  const std::vector<int> map = motion::smpl_joint_map(source.skeleton);
  const int found = static_cast<int>(std::count_if(map.begin(), map.end(), [](int i) { return i >= 0; }));
  if (map.empty() || map[0] < 0 || found < 12)
    throw std::runtime_error(what + ": only " + std::to_string(found) +
                             " of the 24 SMPL joints (pelvis first) were recognised in the skeleton's joint names");
  const motion::WorldPose src = motion::forward_kinematics(source);
  const int T = source.frames(), Js = source.skeleton.joints(), J = smpl.joints();
  std::vector<Eigen::Quaternionf> world(size_t(T) * J);
  motion::Motion out;
  out.skeleton = smpl;
  out.fps = source.fps;
  out.beats = source.beats;
  out.root_positions.resize(T);
  for (int t = 0; t < T; ++t) {
    for (int j = 0; j < J; ++j) {
      const int p = smpl.parents[j];
      world[size_t(t) * J + j] = map[j] >= 0 ? src.rotations[size_t(t) * Js + map[j]]
                                             : (p >= 0 ? world[size_t(t) * J + p] : Eigen::Quaternionf::Identity());
    }
    out.root_positions[t] = src.positions[size_t(t) * Js + map[0]];
  }
  out.local_rotations = motion::world_to_local(smpl, world);
  for (auto& q : out.local_rotations) q = motion::qnormalise(q);
  return out;
}

}  // namespace dancenet::data
