// The synthetic 3-minute SMPL dance that the benchmarks needing a motion share (bench.hpp).
#include "cli/bench.hpp"

#include "dancenet/motion/quaternion.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <cmath>

namespace dancenet::cli {

motion::Motion bench_dance(float fps, float swing, float flutter, float bounce) {
  motion::Motion m;
  m.skeleton = motion::smpl_skeleton();
  m.fps = fps;
  const int T = int(180 * fps), J = m.skeleton.joints();
  for (int t = 0; t < T; ++t) {
    const float s = t / fps;
    m.root_positions.emplace_back(0.3f * std::sin(0.5f * s), 0.9f + bounce * std::sin(12.566f * s), 0.3f * std::cos(0.4f * s));
    for (int j = 0; j < J; ++j) {
      const Eigen::Vector3f axis = Eigen::Vector3f(std::sin(j + 1.0f), std::cos(2.0f * j), 0.5f).normalized();
      float angle = swing * std::sin(6.283f * (0.5f + 0.07f * j) * s + j);
      if (flutter != 0) angle += flutter * std::sin(25.1f * s + 2.0f * j);
      m.local_rotations.push_back(motion::from_axis_angle(axis * angle));
    }
  }
  return m;
}

}  // namespace dancenet::cli
