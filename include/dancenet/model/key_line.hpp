// Curve numbers relative to the straight line between their key poses: the stage-2 targets
// of the "residual_knots" representation (config "train"), the model's own, like its
// normalisation.
//
// A curve runs from key value a (p1) to b (p4) over u ∈ [0,1]; the line between them is
// a + u·(b − a) with slope b − a. Relative to it, the inner knot values become
// p2 − (a + u2·(b − a)) and p3 − (a + u3·(b − a)), and each slope s_i becomes s_i − (b − a);
// the knot times u2, u3 stay. A model that predicts zeros then draws the straight line
// through the key poses, not a detour: predicted in absolute terms, inner knots regress to
// poses typical of the data rather than of the two key poses they join, and the body makes
// an out-and-back excursion inside every beat (docs/train.md). Both directions are exact
// inverses (up to float rounding), and a change of every number by a constant keeps its
// squared errors: the transform has unit Jacobian in p2, p3 and the slopes.
#pragma once


namespace dancenet::model {

// In place on `intervals` rows of curve numbers (channels × 8 each: per channel u2, p2, u3,
// p3, s1..s4, the cache's layout) and the intervals + 1 key poses (`channels` each, 168 for
// SMPL) they join. model::generate applies add_key_line to a residual_knots model's stage-2
// output, so callers see absolute numbers; training applies subtract_key_line to its targets.
void subtract_key_line(float* curves, const float* key_poses, int intervals, int channels);
void add_key_line(float* curves, const float* key_poses, int intervals, int channels);

}  // namespace dancenet::model
