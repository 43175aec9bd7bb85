// The 4-knot cubic Hermite curves of DanceNet3D (docs/design.md, "Curves"; the paper's eq. 1–2):
// evaluation, the glTF-ready segment decomposition, fitting to motion, and turning fitted
// curves back into motion.
//
// One curve covers one interval between two key poses and one pose-vector parameter, in
// normalised time u ∈ [0,1]. Knots k1=(0,p1), k2=(u2,p2), k3=(u3,p3), k4=(1,p4) with
// slopes s1..s4 (dp/du, per unit of u, so a slope per second is s/interval_seconds). Between
// consecutive knots (ua,pa,sa) and (ub,pb,sb), with h = ub−ua and τ = (u−ua)/h:
//   p(u) = h00(τ)·pa + h10(τ)·h·sa + h01(τ)·pb + h11(τ)·h·sb
// with the cubic Hermite basis h00 = 2τ³−3τ²+1, h10 = τ³−2τ²+τ, h01 = −2τ³+3τ², h11 = τ³−τ².
// p1, p4 are the key poses; the 8 numbers a model predicts are (u2,p2,u3,p3,s1,s2,s3,s4),
// 0 < u2 < u3 < 1.
#pragma once

#include "dancenet/motion/motion.hpp"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace dancenet::motion {

struct HermiteCurve {
  float p1 = 0, p4 = 0;                                  // key values at u = 0 and u = 1
  float u2 = 1.0f / 3, p2 = 0, u3 = 2.0f / 3, p3 = 0;    // inner knots
  float s1 = 0, s2 = 0, s3 = 0, s4 = 0;                  // slopes dp/du at the 4 knots
  float operator()(float u) const;                       // u is clamped to [0,1]
  std::array<float, 8> params() const { return {u2, p2, u3, p3, s1, s2, s3, s4}; }
};

// The curves of one interval, one per pose-vector parameter (168 for SMPL).
struct CurveInterval {
  double begin_s = 0, end_s = 0;  // the key poses' times, seconds from the motion's start
  std::vector<HermiteCurve> curves;
};

// Fitted curves of a whole motion: consecutive intervals share their key times.
struct CurveFit {
  std::vector<CurveInterval> intervals;
  int parameters() const { return intervals.empty() ? 0 : static_cast<int>(intervals[0].curves.size()); }
};

// Evaluates every curve of an interval at the normalised times u[0..n): out is n × C
// (row-major, out[i*C + c]), one pass over the curves per time, no allocation.
void evaluate_interval(const CurveInterval& interval, const float* u, int n, float* out);

// One cubic Hermite segment in seconds: value v0 at t0 with slope m0 (per second), value v1
// at t1 with slope m1. A 4-knot curve is 3 segments; glTF CUBICSPLINE keyframes take
// tangents = slope × segment duration.
struct HermiteSegment {
  double t0, t1;
  float v0, v1, m0, m1;
};
std::array<HermiteSegment, 3> hermite_segments(const HermiteCurve& curve, double begin_s, double end_s);

// How curves are fitted to frames (see docs/motion.md for the measured errors):
// - kPaper: the paper's fit. Knot values are the frames' values, slopes are central finite
//   differences from the neighbouring frames (one-sided at the motion's ends), and k2, k3
//   are the pair of in-between frames with the least squared error over the interval,
//   searched exhaustively (segment errors are shared between pairs, and the basis weights
//   across the curves, so nothing is computed twice).
// - kLeastSquares: the same exhaustive search of (k2, k3) frame pairs, but for each pair
//   p2, p3 and all four slopes are the least-squares optimum over the interval's frames
//   (the curve is linear in them; a tiny ridge towards the paper's values keeps short
//   intervals well-posed). Same 8 numbers per curve, never worse than kPaper on the frames.
// - kContinuous: kLeastSquares, then u2, u3 leave the frame grid: a pattern search per
//   curve (steps from half a frame down to 1/16 frame) re-solving the least-squares values
//   and slopes at each trial. Never worse than kLeastSquares on the frames.
// - kJoint: kContinuous, then the key values are refitted too: per curve, the key value
//   shared by two intervals (p4 of one = p1 of the next) and every interval's p2, p3, s1..s4
//   are one least-squares problem over all frames (banded, solved in O(frames)), the knots
//   searched again around their place for the new key values, and the values solved once
//   more. The key poses (p1, p4) are then fitted values, no longer the key frames (a
//   quaternion key is no longer exactly unit; curves_to_motion renormalises). Never worse
//   than kContinuous over the frames from the first key to the last.
// - kThirds: knots fixed at u2 = 1/3, u3 = 2/3, values and slopes the least-squares optimum
//   over the frames (the same ridge). A little less exact than kLeastSquares, but every
//   number is a smooth, unique function of the motion (the searched methods' knots jump
//   between frame pairs that fit almost equally well), which makes these the targets a
//   network can learn: `prepare` writes them by default.
// kJoint comes last so the older methods keep their numbers (prepare keys its cache on them).
enum class FitMethod { kPaper, kLeastSquares, kContinuous, kThirds, kJoint };
inline constexpr FitMethod kAllFitMethods[] = {FitMethod::kPaper, FitMethod::kLeastSquares, FitMethod::kContinuous,
                                               FitMethod::kJoint, FitMethod::kThirds};
const char* fit_method_name(FitMethod method);  // "paper", "lsq", "continuous", "joint", "thirds"
// The inverse of fit_method_name; throws std::invalid_argument naming the accepted names.
FitMethod parse_fit_method(const std::string& name);

// Fits curves to pose vectors (T × C, one frame per row, e.g. to_pose_vectors) between
// the key frames `keys` (strictly increasing frame indices, each interval at least 3
// frames long so it has two in-between frames; see key_frames). Throws otherwise.
CurveFit fit_curves(const Eigen::MatrixXf& poses, float fps, const std::vector<int>& keys, FitMethod method);

// Key frames from key times in seconds: each time rounds to the nearest frame; times
// outside the motion, and those closer than `min_gap` frames to the previous kept key, are
// dropped.
std::vector<int> key_frames(const std::vector<double>& times_s, float fps, int frames, int min_gap = 3);

// The curves evaluated at `fps` from the first key time to the last (frame k at
// begin + k/fps), T × C.
Eigen::MatrixXf evaluate_curves(const CurveFit& fit, float fps);

// Replaces every slope by the Catmull-Rom slope of the knot values around it: at each knot,
// (next value − previous value) / (next time − previous time) in seconds, one-sided at the
// motion's two ends, the same on both sides of a key pose (so the curves are C1 across
// intervals). Knot times and values are kept. For predicted curves: a model trained on mean
// squared error shrinks the slopes it predicts towards zero, which makes the body slow into
// every knot (three times a beat); slopes taken from its knots keep the motion flowing.
// Only parameters [first, first + count) when count ≥ 0.
void knot_slopes(CurveFit& fit, int first = 0, int count = -1);

// Refits parameters [first, first + count) of `fit` to the frames `poses` (T × C, frame k at
// the fit's first key time + k/fps, as evaluate_curves lays them out), holding every knot
// time. Per parameter, the key values, the slope at each key (one slope per second shared by
// the two intervals that meet there, so the curve stays C1) and each interval's p2, p3, s2, s3
// are one least-squares problem over all frames (block tridiagonal, O(frames)); a tiny ridge
// towards the current numbers decides what the frames leave free. For motion corrected frame
// by frame (feet planted by IK): the curves then carry the correction between their knots,
// not only at them. Throws std::invalid_argument when `poses` has another parameter count.
void refit_curves(CurveFit& fit, const Eigen::MatrixXf& poses, float fps, int first, int count);

// Fitted curves → motion on `skeleton` (C must be 7·J): evaluate at fps, renormalise the
// quaternions. The motion starts at the first key time.
Motion curves_to_motion(const CurveFit& fit, const Skeleton& skeleton, float fps);

}  // namespace dancenet::motion
