// Reconstruction error of fitted motion against the original: what `dancenet fit` reports.
#pragma once

#include "dancenet/motion/motion.hpp"

#include <vector>

namespace dancenet::motion {

struct FitError {
  double rot_rms_deg = 0, rot_max_deg = 0;  // local rotation angle error over counted joints × frames
  double pos_rms_cm = 0, pos_max_cm = 0;    // root (joint 0) position error over frames
  int joints_counted = 0, frames = 0;
};

// The joints that actually move: those whose local rotation leaves its frame-0 value by at
// least `threshold_deg` at some frame (static joints — a rig's helper, face and twist bones
// that never turn — would otherwise dilute the RMS with exact zeros).
std::vector<bool> moving_joints(const Motion& motion, float threshold_deg = 0.5f);

// Compares `reconstructed` (frame k) with `original` frame `first_frame + k` on the
// counted joints; both on the same skeleton. Angles are between renormalised quaternions.
FitError fit_error(const Motion& original, int first_frame, const Motion& reconstructed,
                   const std::vector<bool>& counted);

}  // namespace dancenet::motion
