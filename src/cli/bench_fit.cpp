// `dancenet bench fit`: the paper's Hermite fit of a 3-minute 60 fps SMPL dance with a key
// pose every 0.5 s (120 BPM: 360 intervals × 168 curves, 30 frames each). The motion is
// synthetic (each joint turns about its own axis by a sum of two sinusoids): the paper's
// search is exhaustive, so its cost depends on the sizes, not on the content. Target: under
// 1 s. The least-squares and joint methods are timed once beside it, for scale.
#include "cli/bench.hpp"
#include "dancenet/motion/hermite.hpp"
#include "dancenet/motion/pose.hpp"
#include "dancenet/motion/quaternion.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <chrono>
#include <cmath>

namespace dancenet::cli {
namespace {

using namespace dancenet::motion;

Motion three_minute_dance() {
  Motion m;
  m.skeleton = smpl_skeleton();
  m.fps = 60;
  const int T = 180 * 60, J = m.skeleton.joints();
  for (int t = 0; t < T; ++t) {
    const float s = t / 60.0f;
    m.root_positions.emplace_back(0.3f * std::sin(0.5f * s), 0.9f + 0.05f * std::sin(12.566f * s), 0.3f * std::cos(0.4f * s));
    for (int j = 0; j < J; ++j) {
      const Eigen::Vector3f axis = Eigen::Vector3f(std::sin(j + 1.0f), std::cos(2.0f * j), 0.5f).normalized();
      const float angle = 0.6f * std::sin(6.283f * (0.5f + 0.07f * j) * s + j) + 0.2f * std::sin(25.1f * s + 2.0f * j);
      m.local_rotations.push_back(from_axis_angle(axis * angle));
    }
  }
  return m;
}

const BenchKind kind{"fit", "Paper-method Hermite fit of a 3-minute 60 fps dance, keys every 0.5 s",
                     [](const BenchOptions& opts) {
                       const Motion m = three_minute_dance();
                       const Eigen::MatrixXf poses = to_pose_vectors(m);
                       std::vector<int> keys;
                       for (int k = 0; k < m.frames(); k += 30) keys.push_back(k);
                       BenchResult r;
                       r.cpp_ms = time_median_ms(opts.repeats, [&] { fit_curves(poses, m.fps, keys, FitMethod::kPaper); });
                       auto once_ms = [&](FitMethod method) {
                         const auto t0 = std::chrono::steady_clock::now();
                         fit_curves(poses, m.fps, keys, method);
                         return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
                       };
                       const double lsq_ms = once_ms(FitMethod::kLeastSquares), joint_ms = once_ms(FitMethod::kJoint);
                       r.details = {{"frames", m.frames()},
                                    {"intervals", keys.size() - 1},
                                    {"curves_per_interval", poses.cols()},
                                    {"lsq_ms", lsq_ms},
                                    {"joint_ms", joint_ms}};
                       return r;
                     }};

}  // namespace
}  // namespace dancenet::cli
