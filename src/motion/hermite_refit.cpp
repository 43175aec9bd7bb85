// Refitting curves to corrected frames with their knot times held (refit_curves, hermite.hpp).
// Per parameter, the unknowns are each key's value v and slope per second m (shared by the two
// intervals that meet there) and each interval's θ = (p2, p3, s2, s3); a frame in interval k
// involves only (v_k, m_k), θ_k and (v_{k+1}, m_{k+1}). So the normal equations are block
// tridiagonal: each θ_k is eliminated inside its interval (a 4×4 solve), leaving a block
// tridiagonal system in the keys' (v, m) pairs (2×2 blocks), solved by block elimination and
// back substitution; then θ_k follows. O(frames) per parameter, like the joint fit's solve
// (hermite_joint.cpp), which keeps a slope per interval end instead.
#include "hermite_fit_internal.hpp"

#include <Eigen/Dense>

#include <stdexcept>

namespace dancenet::motion {
namespace {

using Mat8 = Eigen::Matrix<double, 8, 8>;
using Vec8 = Eigen::Matrix<double, 8, 1>;
using Mat2 = Eigen::Matrix2d;
using Vec2 = Eigen::Vector2d;

// The frames of each interval, assigned as evaluate_curves assigns them (a frame on a key
// time belongs to the interval that ends there), with their normalised times u.
struct IntervalFrames {
  std::vector<int> rows;
  std::vector<float> u;
};

std::vector<IntervalFrames> frames_of_intervals(const CurveFit& fit, int T, float fps) {
  std::vector<IntervalFrames> out(fit.intervals.size());
  const double begin = fit.intervals.front().begin_s;
  size_t iv = 0;
  for (int k = 0; k < T; ++k) {
    const double t = begin + k / double(fps);
    if (t > fit.intervals.back().end_s + 1e-9) break;
    while (iv + 1 < fit.intervals.size() && t > fit.intervals[iv].end_s + 1e-9) ++iv;
    const CurveInterval& in = fit.intervals[iv];
    out[iv].rows.push_back(k);
    out[iv].u.push_back(static_cast<float>((t - in.begin_s) / (in.end_s - in.begin_s)));
  }
  return out;
}

void refit_parameter(CurveFit& fit, const Eigen::MatrixXf& x, const std::vector<IntervalFrames>& frames, int c) {
  const int K = static_cast<int>(fit.intervals.size());
  // Block tridiagonal system in z_k = (v_k, m_k): diagonal D, super-diagonal E, right-hand g.
  std::vector<Mat2> D(K + 1, Mat2::Zero()), E(K, Mat2::Zero());
  std::vector<Vec2> g(K + 1, Vec2::Zero());
  std::vector<Eigen::Matrix<double, 4, 1>> t(K);
  std::vector<Eigen::Matrix<double, 4, 4>> W(K);
  Eigen::MatrixXf A;
  Eigen::VectorXf c1, c4;
  for (int k = 0; k < K; ++k) {
    const CurveInterval& in = fit.intervals[k];
    const HermiteCurve& h = in.curves[c];
    const double L = in.end_s - in.begin_s;
    const IntervalFrames& f = frames[k];
    detail::lsq_design(f.u.data(), int(f.u.size()), h.u2, h.u3, A, c1, c4);
    // Unknowns in the order (v_k, m_k, p2, p3, s2, s3, v_{k+1}, m_{k+1}); s1 = m_k·L, s4 = m_{k+1}·L.
    Mat8 M = Mat8::Zero();
    Vec8 r = Vec8::Zero();
    for (int i = 0; i < int(f.u.size()); ++i) {
      Vec8 row;
      row << c1(i), A(i, 2) * L, A(i, 0), A(i, 1), A(i, 3), A(i, 4), c4(i), A(i, 5) * L;
      M.selfadjointView<Eigen::Lower>().rankUpdate(row);
      r += row * double(x(f.rows[i], c));
    }
    M.triangularView<Eigen::StrictlyUpper>() = M.transpose();
    // The ridge pulls every unknown towards the curve's current number, so intervals with
    // fewer frames than unknowns stay well-posed; it is tiny beside the frames' weight.
    Vec8 now;
    now << h.p1, h.s1 / L, h.p2, h.p3, h.s2, h.s3, h.p4, h.s4 / L;
    const double lambda = detail::ridge_weight(M.trace() * 6 / 8);
    M.diagonal().array() += lambda;
    r += lambda * now;
    const int th[4] = {2, 3, 4, 5}, z[4] = {0, 1, 6, 7};
    Eigen::Matrix<double, 4, 4> B, C, S;
    Eigen::Matrix<double, 4, 1> rt, rz;
    for (int a = 0; a < 4; ++a) {
      rt(a) = r(th[a]), rz(a) = r(z[a]);
      for (int b = 0; b < 4; ++b) B(a, b) = M(th[a], th[b]), C(a, b) = M(th[a], z[b]), S(a, b) = M(z[a], z[b]);
    }
    const Eigen::LDLT<Eigen::Matrix<double, 4, 4>> ldlt(B);
    W[k] = ldlt.solve(C);
    t[k] = ldlt.solve(rt);
    S -= C.transpose() * W[k];  // the Schur complement of θ_k on (z_k, z_{k+1})
    const Eigen::Matrix<double, 4, 1> s = rz - C.transpose() * t[k];
    D[k] += S.block<2, 2>(0, 0), D[k + 1] += S.block<2, 2>(2, 2), E[k] += S.block<2, 2>(0, 2);
    g[k] += s.head<2>(), g[k + 1] += s.tail<2>();
  }
  // Symmetric positive definite (the ridge is on every diagonal): block elimination without pivoting.
  for (int k = 1; k <= K; ++k) {
    const Mat2 F = E[k - 1].transpose() * D[k - 1].inverse();
    D[k] -= F * E[k - 1];
    g[k] -= F * g[k - 1];
  }
  std::vector<Vec2> zs(K + 1);
  zs[K] = D[K].inverse() * g[K];
  for (int k = K - 1; k >= 0; --k) zs[k] = D[k].inverse() * (g[k] - E[k] * zs[k + 1]);
  for (int k = 0; k < K; ++k) {
    const double L = fit.intervals[k].end_s - fit.intervals[k].begin_s;
    Eigen::Matrix<double, 4, 1> zz;
    zz << zs[k], zs[k + 1];
    const Eigen::Matrix<double, 4, 1> theta = t[k] - W[k] * zz;
    HermiteCurve& h = fit.intervals[k].curves[c];
    h.p1 = float(zs[k](0)), h.s1 = float(zs[k](1) * L);
    h.p2 = float(theta(0)), h.p3 = float(theta(1)), h.s2 = float(theta(2)), h.s3 = float(theta(3));
    h.p4 = float(zs[k + 1](0)), h.s4 = float(zs[k + 1](1) * L);
  }
}

}  // namespace

void refit_curves(CurveFit& fit, const Eigen::MatrixXf& poses, float fps, int first, int count) {
  if (fit.intervals.empty()) return;
  if (poses.cols() != fit.parameters())
    throw std::invalid_argument("refit_curves: frames of " + std::to_string(poses.cols()) + " parameters for curves of " +
                                std::to_string(fit.parameters()));
  const std::vector<IntervalFrames> frames = frames_of_intervals(fit, int(poses.rows()), fps);
  const int end = std::min(fit.parameters(), first + count);
  for (int c = first; c < end; ++c) refit_parameter(fit, poses, frames, c);
}

}  // namespace dancenet::motion
