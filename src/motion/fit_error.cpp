// Rotation and root-position reconstruction errors (degrees, centimetres).
#include "dancenet/motion/fit_error.hpp"

#include "dancenet/motion/quaternion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dancenet::motion {

std::vector<bool> moving_joints(const Motion& m, float threshold_deg) {
  const int J = m.skeleton.joints();
  std::vector<bool> moving(J, false);
  const float thr = threshold_deg * 3.14159265f / 180.0f;
  for (int t = 1; t < m.frames(); ++t)
    for (int j = 0; j < J; ++j)
      if (!moving[j] && angle_between(m.rotation(t, j), m.rotation(0, j)) >= thr) moving[j] = true;
  return moving;
}

FitError fit_error(const Motion& o, int first, const Motion& r, const std::vector<bool>& counted) {
  const int J = o.skeleton.joints();
  if (r.skeleton.joints() != J || static_cast<int>(counted.size()) != J)
    throw std::runtime_error("fit_error: skeletons differ");
  if (first < 0 || first + r.frames() > o.frames())
    throw std::runtime_error("fit_error: the reconstruction runs past the original's frames");
  FitError e;
  e.frames = r.frames();
  e.joints_counted = static_cast<int>(std::count(counted.begin(), counted.end(), true));
  double rot2 = 0, pos2 = 0;
  for (int k = 0; k < r.frames(); ++k) {
    const double d = (r.root_positions[k] - o.root_positions[first + k]).norm() * 100.0;
    pos2 += d * d;
    e.pos_max_cm = std::max(e.pos_max_cm, d);
    for (int j = 0; j < J; ++j) {
      if (!counted[j]) continue;
      const double a = angle_between(r.rotation(k, j), o.rotation(first + k, j)) * 180.0 / 3.14159265358979;
      rot2 += a * a;
      e.rot_max_deg = std::max(e.rot_max_deg, a);
    }
  }
  if (e.frames > 0) e.pos_rms_cm = std::sqrt(pos2 / e.frames);
  if (e.frames > 0 && e.joints_counted > 0) e.rot_rms_deg = std::sqrt(rot2 / (double(e.frames) * e.joints_counted));
  return e;
}

}  // namespace dancenet::motion
