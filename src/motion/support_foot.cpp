// Root travel from the supporting foot (see support_foot.hpp).
#include "dancenet/motion/support_foot.hpp"

#include "dancenet/motion/kinematics.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace dancenet::motion {

void root_from_support_foot(Motion& m, double leak_s) {
  constexpr int kAnkle[2] = {7, 8};
  constexpr float kSwitch = 0.01f;  // metres the other ankle must be lower by to take the weight
  const int J = m.skeleton.joints(), T = m.frames();
  if (J < 9) throw std::runtime_error("root_from_support_foot: the motion is not on the SMPL skeleton");
  if (T < 2) return;
  std::vector<Eigen::Vector3f> pos(J);
  std::vector<Eigen::Quaternionf> rot(J);
  auto ankles = [&](int t, Eigen::Vector3f out[2]) {  // from the root as given
    forward_kinematics_frame(m.skeleton, m.root_positions[t], &m.local_rotations[size_t(t) * J], pos.data(), rot.data());
    out[0] = pos[kAnkle[0]], out[1] = pos[kAnkle[1]];
  };
  const float keep = leak_s > 0 ? float(std::exp(-1.0 / (leak_s * m.fps))) : 1.0f;
  Eigen::Vector3f prev[2], now[2];
  ankles(0, prev);
  int support = prev[0].y() <= prev[1].y() ? 0 : 1;
  Eigen::Vector3f correction = Eigen::Vector3f::Zero();
  for (int t = 1; t < T; ++t) {
    ankles(t, now);
    // Cancel the supporting ankle's horizontal travel since the last frame; the sum of the
    // cancellations leaks back towards the root as given.
    correction = keep * (correction + Eigen::Vector3f(prev[support].x() - now[support].x(), 0,
                                                      prev[support].z() - now[support].z()));
    if (now[1 - support].y() < now[support].y() - kSwitch) support = 1 - support;
    prev[0] = now[0], prev[1] = now[1];
    m.root_positions[t] += correction;
  }
}

}  // namespace dancenet::motion
