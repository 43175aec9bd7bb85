// The joint fit's key-value solve (FitMethod::kJoint, hermite.hpp). With the knot times of
// every interval fixed, a curve is linear in its K+1 key values v and in each interval's
// θ_k = (p2, p3, s1..s4); interval k's frames involve only v_k, θ_k, v_{k+1}. So the normal
// equations are block tridiagonal: each θ_k is eliminated inside its interval (a 6×6 solve),
// leaving a tridiagonal system in v, solved by forward elimination and back substitution;
// then θ_k follows from v_k, v_{k+1}. O(frames) per curve.
#include "hermite_fit_internal.hpp"

#include <Eigen/Dense>

namespace dancenet::motion::detail {

void refit_key_values(const RowMatrix& x, const std::vector<int>& keys, int c, CurveFit& fit) {
  using Mat8 = Eigen::Matrix<double, 8, 8>;
  using Vec8 = Eigen::Matrix<double, 8, 1>;
  const int K = static_cast<int>(keys.size()) - 1;
  // Tridiagonal system in v: diagonal d, super-diagonal e, right-hand side g. Each key frame
  // adds its own residual v_k − x(key_k) once (it ends one interval and starts the next).
  std::vector<double> d(K + 1, 1.0), e(K, 0.0), g(K + 1);
  for (int k = 0; k <= K; ++k) g[k] = x(keys[k], c);
  // Per interval, θ_k = t_k − W_k·(v_k, v_{k+1}) once v is known.
  std::vector<Eigen::Matrix<double, 6, 1>> t(K);
  std::vector<Eigen::Matrix<double, 6, 2>> W(K);
  Eigen::MatrixXf A;
  Eigen::VectorXf c1, c4;
  for (int k = 0; k < K; ++k) {
    const int a = keys[k], N = keys[k + 1] - a;
    const HermiteCurve& h = fit.intervals[k].curves[c];
    lsq_design(N, h.u2, h.u3, A, c1, c4);
    // Unknowns in the order (v_k, θ_k, v_{k+1}); one design row per in-between frame.
    Mat8 M = Mat8::Zero();
    Vec8 r = Vec8::Zero();
    for (int i = 0; i < N - 1; ++i) {
      Vec8 row;
      row << c1(i), A.row(i).transpose().cast<double>(), c4(i);
      M.selfadjointView<Eigen::Lower>().rankUpdate(row);
      r += row * double(x(a + 1 + i, c));
    }
    M.triangularView<Eigen::StrictlyUpper>() = M.transpose();
    // The ridge pulls θ_k towards the curve's current values, so the current fit (the
    // continuous method's) stays feasible at zero penalty: the solve never raises the error.
    const double lambda = ridge_weight(M.block<6, 6>(1, 1).trace());
    Eigen::Matrix<double, 6, 1> theta0;
    theta0 << h.p2, h.p3, h.s1, h.s2, h.s3, h.s4;
    M.block<6, 6>(1, 1).diagonal().array() += lambda;
    r.segment<6>(1) += lambda * theta0;
    Eigen::Matrix<double, 6, 2> Mtv;
    Mtv << M.block<6, 1>(1, 0), M.block<6, 1>(1, 7);
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(M.block<6, 6>(1, 1));
    W[k] = ldlt.solve(Mtv);
    t[k] = ldlt.solve(r.segment<6>(1));
    // Schur complement of θ_k on (v_k, v_{k+1}).
    Eigen::Matrix2d S;
    S << M(0, 0), M(0, 7), M(7, 0), M(7, 7);
    S -= Mtv.transpose() * W[k];
    const Eigen::Vector2d s = Eigen::Vector2d(r(0), r(7)) - Mtv.transpose() * t[k];
    d[k] += S(0, 0), d[k + 1] += S(1, 1), e[k] += S(0, 1);
    g[k] += s(0), g[k + 1] += s(1);
  }
  // The system is symmetric positive definite (every diagonal holds its key frame's 1), so
  // elimination without pivoting is stable.
  for (int k = 1; k <= K; ++k) {
    const double f = e[k - 1] / d[k - 1];
    d[k] -= f * e[k - 1];
    g[k] -= f * g[k - 1];
  }
  std::vector<double> v(K + 1);
  v[K] = g[K] / d[K];
  for (int k = K - 1; k >= 0; --k) v[k] = (g[k] - e[k] * v[k + 1]) / d[k];
  for (int k = 0; k < K; ++k) {
    const Eigen::Matrix<double, 6, 1> th = t[k] - W[k] * Eigen::Vector2d(v[k], v[k + 1]);
    HermiteCurve& h = fit.intervals[k].curves[c];
    h.p1 = float(v[k]), h.p4 = float(v[k + 1]);
    h.p2 = float(th(0)), h.p3 = float(th(1));
    h.s1 = float(th(2)), h.s2 = float(th(3)), h.s3 = float(th(4)), h.s4 = float(th(5));
  }
}

}  // namespace dancenet::motion::detail
