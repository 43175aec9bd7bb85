// Euler-angle keys from quaternion Hermite tracks (euler_keys.hpp): conversion, continuity,
// and adaptive cubic keys.
#include "dancenet/export/euler_keys.hpp"

#include "dancenet/motion/quaternion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dancenet::exporter {
namespace {

// `a` shifted by whole turns to lie within π of `near`.
double nearest_turn(double a, double near) { return a + 2 * M_PI * std::round((near - a) / (2 * M_PI)); }

Eigen::Vector3d nearest_turns(const Eigen::Vector3d& a, const Eigen::Vector3d& near) {
  return {nearest_turn(a[0], near[0]), nearest_turn(a[1], near[1]), nearest_turn(a[2], near[2])};
}

// q̂ = Q/|Q| of the four component tracks at t, and its derivative just before (side < 0)
// or after (side > 0) t: the part of Q' orthogonal to q̂, over |Q|.
struct Unit {
  Eigen::Vector4d q, dq;  // x, y, z, w
};
Unit unit_at(const HermiteTrack* xyzw, double t, int side) {
  Eigen::Vector4d q, dq;
  for (int c = 0; c < 4; ++c) q[c] = xyzw[c].value(t), dq[c] = xyzw[c].slope(t, side);
  const double norm = q.norm();
  if (!(norm > 1e-6)) throw std::runtime_error("rotation curve passes through zero at t = " + std::to_string(t) + " s");
  Unit u;
  u.q = q / norm;
  u.dq = (dq - u.q * u.q.dot(dq)) / norm;
  return u;
}

Eigen::Quaterniond quat(const Eigen::Vector4d& xyzw) { return Eigen::Quaterniond(xyzw[3], xyzw[0], xyzw[1], xyzw[2]); }

// The angles of q̂ near `near`, and their rate along q̂' (central difference; the map is
// smooth away from gimbal lock, so the O(h²) error is ~1e-12).
void angles_and_rate(const Unit& u, const Eigen::Vector3d& near, Eigen::Vector3d& angles, Eigen::Vector3d& rate) {
  constexpr double h = 1e-6;
  angles = quaternion_to_euler_xyz(quat(u.q), near);
  const Eigen::Vector3d plus = quaternion_to_euler_xyz(quat((u.q + h * u.dq).normalized()), angles);
  const Eigen::Vector3d minus = quaternion_to_euler_xyz(quat((u.q - h * u.dq).normalized()), angles);
  rate = (plus - minus) / (2 * h);
}

double hermite(double t0, double t1, double v0, double v1, double m0, double m1, double t) {
  const double h = t1 - t0, s = (t - t0) / h, s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * v0 + h * (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * v1 + h * (s3 - s2) * m1;
}

class Builder {
 public:
  Builder(const HermiteTrack* xyzw, double tolerance) : tol_(tolerance) {
    knots_ = shared_knots(xyzw, 4);
    for (int c = 0; c < 4; ++c) tracks_[c] = xyzw[c].split_at(knots_);
  }

  EulerKeys build() {
    const Unit first = unit_at(tracks_, knots_[0], +1);
    Eigen::Vector3d angles, rate;
    angles_and_rate(first, Eigen::Vector3d::Zero(), angles, rate);
    push(knots_[0], angles, Eigen::Vector3d::Zero(), rate);
    for (size_t i = 1; i < knots_.size(); ++i) refine(knots_[i], i + 1 == knots_.size(), 0);
    return std::move(keys_);
  }

 private:
  void push(double t, const Eigen::Vector3d& v, const Eigen::Vector3d& in, const Eigen::Vector3d& out) {
    keys_.times.push_back(t);
    keys_.values.push_back(v);
    keys_.in_slopes.push_back(in);
    keys_.out_slopes.push_back(out);
  }

  // Appends a key at t after the last key, first splitting the segment while the angle
  // cubics stray from q̂. Each key's angles are taken near the previous key's, and both its
  // slopes are the rates of those same angles (the last key's out-slope is unused: 0).
  void refine(double t, bool last, int depth) {
    const size_t a = keys_.times.size() - 1;
    const double t0 = keys_.times[a];
    const Eigen::Vector3d v0 = keys_.values[a], m0 = keys_.out_slopes[a];
    Eigen::Vector3d v, in;
    angles_and_rate(unit_at(tracks_, t, -1), v0, v, in);
    double err = 0;
    for (int k = 1; k < 8; ++k) {
      const double s = t0 + (t - t0) * k / 8.0;
      Eigen::Vector3d e;
      for (int c = 0; c < 3; ++c) e[c] = hermite(t0, t, v0[c], v[c], m0[c], in[c], s);
      Eigen::Vector4d got = euler_xyz_to_quaternion(e).coeffs(), want = unit_at(tracks_, s, +1).q;
      if (got.dot(want) < 0) got = -got;
      err = std::max(err, (got - want).cwiseAbs().maxCoeff());
    }
    const double mid = 0.5 * (t0 + t);
    if (err > tol_ && depth < 16 && mid > t0 && mid < t) {
      refine(mid, false, depth + 1);
      refine(t, last, depth + 1);
      return;
    }
    keys_.max_error = std::max(keys_.max_error, err);
    Eigen::Vector3d out = Eigen::Vector3d::Zero(), same;
    if (!last) angles_and_rate(unit_at(tracks_, t, +1), v, same, out);
    push(t, v, in, out);
  }

  double tol_;
  std::vector<double> knots_;
  HermiteTrack tracks_[4];
  EulerKeys keys_;
};

}  // namespace

Eigen::Quaterniond euler_xyz_to_quaternion(const Eigen::Vector3d& a) {
  return Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX());
}

Eigen::Vector3d quaternion_to_euler_xyz(const Eigen::Quaterniond& q, const Eigen::Vector3d& near) {
  const Eigen::Vector3d a = motion::euler_xyz(q);  // R = Rz · Ry · Rx
  const Eigen::Vector3d first = nearest_turns(a, near);
  const Eigen::Vector3d second = nearest_turns(Eigen::Vector3d(a[0] + M_PI, M_PI - a[1], a[2] + M_PI), near);
  return (first - near).squaredNorm() <= (second - near).squaredNorm() ? first : second;
}

EulerKeys euler_cubic_keys(const HermiteTrack* xyzw, double tolerance) { return Builder(xyzw, tolerance).build(); }

Eigen::Vector3d euler_at(const EulerKeys& k, int i, double t) {
  Eigen::Vector3d e;
  for (int c = 0; c < 3; ++c)
    e[c] = hermite(k.times[i], k.times[i + 1], k.values[i][c], k.values[i + 1][c], k.out_slopes[i][c],
                   k.in_slopes[i + 1][c], t);
  return e;
}

}  // namespace dancenet::exporter
