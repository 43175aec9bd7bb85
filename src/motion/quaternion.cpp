// Unit-quaternion utilities; Eigen does the algebra, these add the conventions
// (shortest-arc slerp, SMPL axis-angle, hemisphere alignment).
#include "dancenet/motion/quaternion.hpp"

#include <algorithm>
#include <cmath>

namespace dancenet::motion {

Eigen::Quaternionf qmul(const Eigen::Quaternionf& a, const Eigen::Quaternionf& b) { return a * b; }

Eigen::Quaternionf qconj(const Eigen::Quaternionf& q) { return q.conjugate(); }

Eigen::Quaternionf qnormalise(const Eigen::Quaternionf& q) {
  const float n = q.norm();
  if (!(n > 1e-12f) || !std::isfinite(n)) return Eigen::Quaternionf::Identity();
  return Eigen::Quaternionf(q.coeffs() / n);
}

Eigen::Quaternionf qslerp(const Eigen::Quaternionf& a, const Eigen::Quaternionf& b, float t) {
  Eigen::Quaternionf bb = a.dot(b) < 0 ? Eigen::Quaternionf(-b.coeffs()) : b;
  const float d = std::clamp(a.dot(bb), -1.0f, 1.0f);
  if (d > 0.9995f) return qnormalise(Eigen::Quaternionf(a.coeffs() + t * (bb.coeffs() - a.coeffs())));
  const float th = std::acos(d), s = std::sin(th);
  return Eigen::Quaternionf((std::sin((1 - t) * th) / s) * a.coeffs() + (std::sin(t * th) / s) * bb.coeffs());
}

Eigen::Quaternionf from_axis_angle(const Eigen::Vector3f& v) {
  const float th = v.norm();
  float k;  // sin(th/2)/th
  if (th < 1e-4f) {
    k = 0.5f - th * th / 48.0f;
  } else {
    k = std::sin(0.5f * th) / th;
  }
  return Eigen::Quaternionf(std::cos(0.5f * th), k * v.x(), k * v.y(), k * v.z());
}

Eigen::Vector3f to_axis_angle(const Eigen::Quaternionf& q0) {
  Eigen::Quaternionf q = qnormalise(q0);
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const float s = q.vec().norm();
  const float th = 2.0f * std::atan2(s, q.w());
  if (s < 1e-7f) return 2.0f * q.vec();  // th ≈ 2s
  return q.vec() * (th / s);
}

Eigen::Quaternionf from_matrix(const Eigen::Matrix3f& r) {
  Eigen::Quaternionf q(r);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q;
}

Eigen::Matrix3f to_matrix(const Eigen::Quaternionf& q) { return qnormalise(q).toRotationMatrix(); }

Eigen::Vector3d euler_xyz(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  const double sy = std::clamp(-r(2, 0), -1.0, 1.0);
  if (std::abs(sy) < 0.9999999) return {std::atan2(r(2, 1), r(2, 2)), std::asin(sy), std::atan2(r(1, 0), r(0, 0))};
  return {0.0, std::copysign(M_PI / 2, sy), std::atan2(-r(0, 1), r(1, 1))};
}

float angle_between(const Eigen::Quaternionf& a, const Eigen::Quaternionf& b) {
  // atan2 of the relative rotation's parts: acos(dot) loses everything below ~1e-3 rad in float.
  const Eigen::Quaternionf r = qnormalise(a).conjugate() * qnormalise(b);
  return 2.0f * std::atan2(r.vec().norm(), std::abs(r.w()));
}

void align_hemispheres(std::vector<Eigen::Quaternionf>& q, int stride) {
  for (size_t i = stride; i < q.size(); ++i)
    if (q[i].dot(q[i - stride]) < 0) q[i].coeffs() = -q[i].coeffs();
}

}  // namespace dancenet::motion
