// Rotations as Euler-angle keys, for formats that animate angles (FBX's Lcl Rotation): the
// XYZ convention, continuity from key to key, and cubic keys that follow a quaternion
// Hermite track as closely as asked.
//
// Convention: FBX's eEulerXYZ (also Blender's 'XYZ'): angles (x, y, z) in radians mean
// R = Rz(z) · Ry(y) · Rx(x), X applied first.
#pragma once

#include "dancenet/export/hermite.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace dancenet::exporter {

Eigen::Quaterniond euler_xyz_to_quaternion(const Eigen::Vector3d& angles);

// The XYZ angles of `q` nearest to `near` (each angle within π of it): of the two angle
// triples that give every rotation, (x, y, z) and (x + π, π − y, z + π), each shifted by
// whole turns, the one closest to `near`. So successive keys stay continuous (no 360° jumps,
// no flips to the other triple) and a curve through them turns the short way.
Eigen::Vector3d quaternion_to_euler_xyz(const Eigen::Quaterniond& q, const Eigen::Vector3d& near);

// Cubic Euler keys of one joint: at each key its time (s), the XYZ angles (rad) and the
// angles' one-sided slopes (rad/s) arriving and leaving. Between keys each angle is the
// cubic Hermite of the two keys' values and slopes (the out-slope of the first, the
// in-slope of the second; what FBX's user/break tangents hold).
struct EulerKeys {
  std::vector<double> times;
  std::vector<Eigen::Vector3d> values, in_slopes, out_slopes;
  double max_error = 0;  // largest quaternion component difference seen at the checks
};

// Keys for the rotation q̂ = Q/|Q| of the component tracks `xyzw` (4 tracks, as
// MotionTracks holds them): at the union of their knots, values and exact one-sided
// derivatives of q̂ turned into angle slopes (through the Euler map's derivative, by a
// central difference of step 1e-6 along q̂'). Euler angles are no linear image of
// quaternions, so a cubic in angles only approaches q̂ between keys: each segment is halved
// (more keys) until the rotation of the angle cubics stays within `tolerance` of q̂
// (largest quaternion component, sign-aligned, at 7 points per segment) or 16 halvings.
// Throws std::runtime_error when Q passes through 0.
EulerKeys euler_cubic_keys(const HermiteTrack* xyzw, double tolerance = 1e-5);

// The cubic Hermite of an EulerKeys segment at t ∈ [times[i], times[i+1]].
Eigen::Vector3d euler_at(const EulerKeys& keys, int i, double t);

}  // namespace dancenet::exporter
