// Piecewise cubic Hermite tracks: the exact, generic form in which motion curves reach the
// glTF exporter's `curves` sampling mode.
//
// A track is one scalar channel (say, the x component of the pelvis position, or the w
// component of one joint's local rotation) as a function of time in seconds. It is given by
// strictly increasing knot times, the value at each knot, and the slope (units per second)
// arriving at (`in_slopes`) and leaving (`out_slopes`) each knot. Between two knots the track
// is the unique cubic with those end values and end slopes. The value is continuous; the
// slope may jump at a knot (where two of the model's beat intervals meet, for instance).
//
// The model's stage-2 curves (docs/design.md, "Curves") are 4-knot Hermite splines per beat
// interval and per pose parameter, in normalised time u ∈ [0, 1]; `append_interval` appends
// one of them to a track, so a whole dance becomes one track per pose parameter.
#pragma once

#include "dancenet/motion/hermite.hpp"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace dancenet::exporter {

struct HermiteTrack {
  std::vector<double> times;       // K strictly increasing knot times, seconds
  std::vector<double> values;      // K values
  std::vector<double> in_slopes;   // K slopes arriving at each knot (units/s); [0] unused
  std::vector<double> out_slopes;  // K slopes leaving each knot (units/s); [K-1] unused

  int knots() const { return static_cast<int>(times.size()); }

  // The track at time t (clamped to the first/last knot's value outside [t_0, t_K-1]).
  double value(double t) const;

  // dvalue/dt just before t (`side` < 0) or just after t (`side` > 0). At a knot these are
  // its in- and out-slope; inside a segment both are the cubic's derivative; outside the
  // knot range the track is constant, so the slope there is 0.
  double slope(double t, int side) const;

  // The same curve with knots also at `at` (ascending; duplicates and existing knots are
  // merged): a segment is split into two cubics that together are exactly the original one
  // (a cubic is fixed by its end values and slopes, so a new knot carries the value and
  // derivative of the old cubic there). Times outside the knot range become knots of the
  // constant extension (value of the end knot, slopes 0). Linear in knots + times.
  // Throws std::runtime_error when `at` is not ascending.
  HermiteTrack split_at(const std::vector<double>& at) const;

  // Checks the invariants above (equal lengths, at least 1 knot, strictly increasing finite
  // times, finite values and slopes); throws std::runtime_error naming `what` otherwise.
  void validate(const char* what) const;
};

// Appends one interval spline (docs/design.md, "Curves") to `track`: the interval spans
// [t0, t1] seconds; its knots sit at normalised times u = (0, u2, u3, 1) with values
// p[0..3] and slopes s[0..3] in units per unit of u (the model's parametrisation), so they
// are divided by (t1 - t0) here. When the track already ends at t0 (the previous
// interval), the shared knot keeps the previous interval's in-slope and takes this one's
// out-slope; its values must agree to 1e-6 (they are the same key pose), else
// std::runtime_error. Requires 0 < u2 < u3 < 1.
void append_interval(HermiteTrack& track, double t0, double t1, double u2, double u3,
                     const std::array<double, 4>& p, const std::array<double, 4>& s);

// The sorted union of `n` tracks' knot times, so that every track, split there (split_at),
// is one cubic per segment between them. A single time gets a second one a second later:
// animation formats want two keys even for a held pose.
std::vector<double> shared_knots(const HermiteTrack* tracks, int n);

// The same track with every knot time rounded to float precision (glTF stores times as
// 32-bit floats). Knots that collapse onto one float are merged: the first one's value and
// in-slope, the last one's out-slope. The curve moves by at most one float ulp in time.
HermiteTrack round_times_to_float(const HermiteTrack& track);

// The keyframes of one glTF CUBICSPLINE channel built from `n` component tracks (3 for a
// translation, 4 for a rotation xyzw): key times (float-representable, seconds) and the
// output in the spec's layout, per key the in-tangent, the value and the out-tangent (n
// numbers each, tangents in units per second).
//
// Keys sit at the union of the components' knot times (rounded to float), so no component
// has a knot strictly inside a key segment and each segment is one cubic per component:
// translations are carried exactly (values, one-sided slopes at each key).
// Rotations (`unit_quaternion`): glTF requires unit key values, but component-wise curves
// Q(t) are not unit between key poses; what the motion uses is q̂ = Q/|Q|. So the keys carry
// q̂ and its exact one-sided derivatives (Q' − q̂(q̂·Q'))/|Q|, and a segment is split in half
// (a split of Q is exact) until the spec's normalised cubic stays within `tolerance` of q̂
// (largest component difference, checked at 7 points per segment); `max_error` reports the
// largest difference seen at those points. Throws std::runtime_error when Q passes through 0.
struct CubicKeys {
  std::vector<float> times;
  std::vector<float> output;  // K × 3 × n
  double max_error = 0;
};
CubicKeys cubic_spline_keys(const HermiteTrack* components, int n, bool unit_quaternion,
                            double tolerance = 1e-5);

// One whole motion as Hermite tracks: pelvis world position and each joint's local rotation
// quaternion, component by component (x, y, z for positions; x, y, z, w for rotations; the
// components need not share knots). Rotations are normalised after evaluation.
struct MotionTracks {
  std::array<HermiteTrack, 3> root_position;                // metres
  std::vector<std::array<HermiteTrack, 4>> local_rotation;  // J joints, xyzw
};

// The tracks of the motion module's curves (fit_curves, or the model's stage 2): pose
// parameters 0..2 (pelvis position) and 7j+3..7j+6 (joint j's rotation xyzw) of every
// interval, appended with append_interval. Times count from the first interval's start, as
// motion::curves_to_motion's frames do, so the tracks line up with that motion. Throws
// std::runtime_error when the parameter count is not 7·joints, intervals do not follow
// each other, or a parameter jumps where two intervals meet.
MotionTracks tracks_from_curves(const motion::CurveFit& fit, int joints);

}  // namespace dancenet::exporter
