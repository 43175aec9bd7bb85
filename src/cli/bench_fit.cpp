// `dancenet bench fit`: the paper's Hermite fit of a 3-minute 60 fps SMPL dance with a key
// pose every 0.5 s (120 BPM: 360 intervals × 168 curves, 30 frames each). The motion is
// synthetic (each joint turns about its own axis by a sum of two sinusoids): the paper's
// search is exhaustive, so its cost depends on the sizes, not on the content. Target: under
// 1 s. The least-squares and joint methods are timed once beside it, for scale.
#include "cli/bench.hpp"
#include "dancenet/motion/hermite.hpp"
#include "dancenet/motion/pose.hpp"

#include <chrono>

namespace dancenet::cli {
namespace {

using namespace dancenet::motion;

const BenchKind kind{"fit", "Paper-method Hermite fit of a 3-minute 60 fps dance, keys every 0.5 s",
                     [](const BenchOptions& opts) {
                       const Motion m = bench_dance(60, 0.6f, 0.2f, 0.05f);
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
