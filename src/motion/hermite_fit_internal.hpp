// Pieces of the Hermite fit shared by its two source files (hermite_fit.cpp: the per-interval
// methods; hermite_joint.cpp: the key values refitted across intervals). Work is in frame
// units inside an interval of N frames; stored slopes are per unit of u (× N).
#pragma once

#include "dancenet/motion/hermite.hpp"

#include <Eigen/Core>

#include <vector>

namespace dancenet::motion::detail {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The cubic Hermite basis at τ of a segment of length len (hermite.hpp's formula).
struct Basis {
  float h00, h10, h01, h11;  // h10, h11 already multiplied by the segment length
};
inline Basis basis(float tau, float len) {
  const float t2 = tau * tau, t3 = t2 * tau;
  return {2 * t3 - 3 * t2 + 1, (t3 - 2 * t2 + tau) * len, -2 * t3 + 3 * t2, (t3 - t2) * len};
}

// For knots at u2 = ui, u3 = uj of an N-frame interval: the design matrix A ((N−1) × 6) of
// the in-between frames over θ = (p2, p3, s1, s2, s3, s4), and the weights c1, c4 of the key
// values p1 and p4 in those frames.
void lsq_design(int N, float ui, float uj, Eigen::MatrixXf& A, Eigen::VectorXf& c1, Eigen::VectorXf& c4);
// The same for n samples at any normalised times u[0..n) of the interval (refit_curves).
void lsq_design(const float* u, int n, float ui, float uj, Eigen::MatrixXf& A, Eigen::VectorXf& c1, Eigen::VectorXf& c4);

// The ridge weight for a design A: tiny relative to AᵀA, so it only decides the directions
// the frames leave free (short intervals have fewer in-between frames than unknowns).
double ridge_weight(double trace_AtA);

// Moves u2, u3 of one curve off the frame grid (a pattern search down to 1/16 frame),
// re-solving θ by least squares at each trial with the curve's own p1, p4 held; `x` holds the
// interval's N+1 frame values of that curve. Never raises the error over the in-between frames.
void refine_knots(int N, const Eigen::VectorXf& x, HermiteCurve& h);

// Refits curve `c` of `fit` across all its intervals with every knot time held: the key
// values (p4 of one interval = p1 of the next) and each interval's θ are one least-squares
// problem over all frames from the first key to the last (docs/motion.md, "joint").
void refit_key_values(const RowMatrix& x, const std::vector<int>& keys, int c, CurveFit& fit);

}  // namespace dancenet::motion::detail
