// Unit-quaternion utilities (Eigen::Quaternionf, stored x,y,z,w; Hamilton product, so
// (a*b) rotates by b first, then a). Angles are radians unless a name says degrees.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace dancenet::motion {

// a*b: rotate by b, then by a.
Eigen::Quaternionf qmul(const Eigen::Quaternionf& a, const Eigen::Quaternionf& b);
// The conjugate (the inverse, for a unit quaternion).
Eigen::Quaternionf qconj(const Eigen::Quaternionf& q);
// q scaled to unit length; the identity when q is (near) zero or not finite.
Eigen::Quaternionf qnormalise(const Eigen::Quaternionf& q);
// Spherical interpolation from a (t=0) to b (t=1) along the shorter arc.
Eigen::Quaternionf qslerp(const Eigen::Quaternionf& a, const Eigen::Quaternionf& b, float t);

// Axis-angle vector (unit axis × angle in radians; SMPL's convention) → quaternion. Small
// angles use the series expansion, so the zero vector gives the identity exactly.
Eigen::Quaternionf from_axis_angle(const Eigen::Vector3f& axis_angle);
// Quaternion → axis-angle vector with angle in [0, π].
Eigen::Vector3f to_axis_angle(const Eigen::Quaternionf& q);
// Rotation matrix (orthonormal, det +1) ⇄ unit quaternion (w >= 0 from the matrix).
Eigen::Quaternionf from_matrix(const Eigen::Matrix3f& r);
Eigen::Matrix3f to_matrix(const Eigen::Quaternionf& q);

// The Euler angles (x, y, z) in radians with R = Rz(z)·Ry(y)·Rx(x), y in [−π/2, π/2]; at
// gimbal lock (|y| = π/2, where only x ∓ z is defined) x = 0. In double: asin is
// ill-conditioned near ±90°, where float rounding would cost ~0.05°. The one decomposition
// the BVH writer (ZYX channels) and the FBX writer (XYZ order) share.
Eigen::Vector3d euler_xyz(const Eigen::Quaterniond& q);

// The angle in radians between two rotations, in [0, π] (q and −q are the same rotation).
float angle_between(const Eigen::Quaternionf& a, const Eigen::Quaternionf& b);

// Hemisphere alignment over time: flips the sign of q[t*stride + j] (for every j < stride)
// when its dot product with frame t−1's is negative, so consecutive frames of each joint
// lie in the same hemisphere (the sign is free for a rotation but not for interpolating
// its components). `q` holds T×stride quaternions, row t*stride + j.
void align_hemispheres(std::vector<Eigen::Quaternionf>& q, int stride);

}  // namespace dancenet::motion
