// Curve numbers relative to a line drawn through their key poses: the stage-2 targets of the
// "residual_knots" representation (config "train"), the model's own, like its normalisation.
//
// A curve runs from key value a (p1) to b (p4) over u ∈ [0,1] (one beat interval). Two lines
// can be its base:
//   straight  a + u·(b − a), slope b − a;
//   spline    the cubic Hermite from a to b whose end slopes are the key poses' central
//             differences, (b − a₋)/2 at a and (b₊ − a)/2 at b, a₋ and b₊ being the key
//             poses before a and after b (b − a at the song's or window's ends): the
//             Catmull-Rom spline through the key poses alone, with u in beats.
// Relative to its base a curve's inner knot values become p2 − base(u2) and p3 − base(u3),
// and each slope s_i becomes s_i − base′ at its knot (0, u2, u3, 1); the knot times u2, u3
// stay. A model that predicts zeros then draws the base. Predicted in absolute terms, inner
// knots regress to poses typical of the data rather than of the two key poses they join, and
// the body makes an out-and-back excursion inside every beat. The straight base removes the
// excursion but not the pauses: three knots on a line at even times, with the slower slope
// that a turning key pose gets, make the speed peak between each key pose and its neighbouring
// knot and sag between the two inner knots: a second pause inside every beat (docs/train.md). The spline's speed rises and
// falls once per beat, and it passes through a key pose that continues the motion instead of
// braking on it. Both directions are exact inverses (up to float rounding), and a change of
// every number by a constant keeps its squared errors: the transform has unit Jacobian in p2,
// p3 and the slopes.
#pragma once

namespace dancenet::model {

// Which base a stage-2 model's curve numbers are relative to (config "train.residual_knots":
// false or "none", true or "straight", "spline").
enum class KeyLine { kNone, kStraight, kSpline };

// In place on `intervals` rows of curve numbers (channels × 8 each: per channel u2, p2, u3,
// p3, s1..s4, the cache's layout) and the intervals + 1 key poses (`channels` each, 168 for
// SMPL) they join. model::generate applies add_key_line to a residual_knots model's stage-2
// output, so callers see absolute numbers; training applies subtract_key_line to its targets.
// kNone leaves the numbers as they are.
void subtract_key_line(float* curves, const float* key_poses, int intervals, int channels, KeyLine line);
void add_key_line(float* curves, const float* key_poses, int intervals, int channels, KeyLine line);

}  // namespace dancenet::model
