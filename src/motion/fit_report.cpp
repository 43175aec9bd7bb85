// fit_report: every fit method at a motion's key times and its error (fit_report.hpp).
#include "dancenet/motion/fit_report.hpp"

#include "dancenet/motion/fit_error.hpp"
#include "dancenet/motion/hermite.hpp"
#include "dancenet/motion/pose.hpp"

#include <chrono>
#include <stdexcept>

namespace dancenet::motion {

nlohmann::json fit_report(const Motion& motion, const std::string& name, int start_frame, const FitKeys& k) {
  if (start_frame < 0 || start_frame >= motion.frames())
    throw std::runtime_error(name + ": --start-frame " + std::to_string(start_frame) + " is past its " +
                             std::to_string(motion.frames()) + " frames");
  const Motion m = slice_frames(motion, start_frame, motion.frames() - start_frame);
  if (!k.music.empty() && k.times.size() < 2) throw std::runtime_error(k.music + ": fewer than 2 beats found in the music");
  std::vector<double> times = k.times;
  if (times.empty() && k.interval > 0)
    for (double t = 0; t <= m.duration() + 1e-9; t += k.interval) times.push_back(t);
  const std::vector<int> keys = key_frames(times, m.fps, m.frames());
  if (keys.size() < 2)
    throw std::runtime_error(name + ": fewer than 2 key times fall inside the motion (" + std::to_string(m.frames()) +
                             " frames at " + std::to_string(m.fps) + " fps)");
  const Eigen::MatrixXf poses = to_pose_vectors(m);
  const std::vector<bool> counted = moving_joints(m);
  nlohmann::json methods = nlohmann::json::object();
  for (FitMethod method : kAllFitMethods) {
    const auto t0 = std::chrono::steady_clock::now();
    const CurveFit fit = fit_curves(poses, m.fps, keys, method);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const FitError e = fit_error(m, keys.front(), curves_to_motion(fit, m.skeleton, m.fps), counted);
    methods[fit_method_name(method)] = {{"rot_rms_deg", e.rot_rms_deg}, {"rot_max_deg", e.rot_max_deg},
                                        {"pos_rms_cm", e.pos_rms_cm},   {"pos_max_cm", e.pos_max_cm},
                                        {"seconds", seconds}};
  }
  int moving = 0;
  for (bool c : counted) moving += c;
  return {{"frames", m.frames()}, {"fps", m.fps},
          {"intervals", keys.size() - 1}, {"joints", m.skeleton.joints()},
          {"moving_joints", moving}, {"methods", methods}};
}

}  // namespace dancenet::motion
