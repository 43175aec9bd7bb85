// EDGE's physical foot contact score (see pfc.hpp).
#include "dancenet/eval/pfc.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dancenet::eval {

double foot_contact_score(const Sequence& s) {
  check_positions(s, 3, "PFC");
  check_smpl(s, "PFC");
  const int n = s.frames() - 2;
  const double dt = 1.0 / s.fps;
  std::vector<double> acc(n);
  for (int t = 0; t < n; ++t) {
    Eigen::Vector3d a = (s.position(t + 2, 0) - 2.0 * s.position(t + 1, 0) + s.position(t, 0)) / (dt * dt);
    a.y() = std::max(a.y(), 0.0);
    acc[t] = a.norm();
  }
  const double peak = *std::max_element(acc.begin(), acc.end());
  if (!(peak > 0)) return 0.0;
  auto horizontal = [&](int t, int j) {
    const Eigen::Vector3d d = s.position(t + 2, j) - s.position(t + 1, j);
    return std::hypot(d.x(), d.z());
  };
  double sum = 0;
  for (int t = 0; t < n; ++t) {
    const double left = std::min(horizontal(t, 7), horizontal(t, 10));
    const double right = std::min(horizontal(t, 8), horizontal(t, 11));
    sum += left * right * acc[t] / peak;
  }
  return sum / n;
}

double physical_foot_contact(const std::vector<Sequence>& dances) {
  if (dances.empty()) throw std::runtime_error("PFC: no dances");
  double sum = 0;
  for (const auto& d : dances) sum += foot_contact_score(d);
  return 10000.0 * sum / double(dances.size());
}

}  // namespace dancenet::eval
