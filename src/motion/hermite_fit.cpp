// Fitting the 4-knot Hermite curves to frames: the paper's method and its least-squares
// improvements (hermite.hpp describes them; the joint method's key-value solve is in
// hermite_joint.cpp). Work is in frame units inside an interval of N frames (knot frames
// 0 < i < j < N); stored slopes are per unit of u (× N).
#include "hermite_fit_internal.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dancenet::motion {
namespace {

using detail::Basis;
using detail::basis;
using detail::RowMatrix;

// Central finite-difference slopes per frame (one-sided at the motion's ends).
RowMatrix frame_slopes(const RowMatrix& x) {
  const int T = static_cast<int>(x.rows());
  RowMatrix m(T, x.cols());
  for (int t = 0; t < T; ++t) {
    const int lo = std::max(t - 1, 0), hi = std::min(t + 1, T - 1);
    if (hi == lo) {
      m.row(t).setZero();
    } else {
      m.row(t) = (x.row(hi) - x.row(lo)) / float(hi - lo);
    }
  }
  return m;
}

// acc[c] += Σ_{k=ka+1}^{kb-1} (H(k) − x[k])² for the Hermite segment through frames ka, kb
// with the frames' values and slopes (rows of x and m).
void add_segment_error(const RowMatrix& x, const RowMatrix& m, int ka, int kb, float* acc) {
  const int C = static_cast<int>(x.cols());
  const float L = float(kb - ka);
  const float *xa = x.row(ka).data(), *ma = m.row(ka).data(), *xb = x.row(kb).data(), *mb = m.row(kb).data();
  for (int k = ka + 1; k < kb; ++k) {
    const Basis w = basis((k - ka) / L, L);
    const float* xk = x.row(k).data();
    for (int c = 0; c < C; ++c) {
      const float r = w.h00 * xa[c] + w.h10 * ma[c] + w.h01 * xb[c] + w.h11 * mb[c] - xk[c];
      acc[c] += r * r;
    }
  }
}

// The paper's knot choice on interval rows [a, a+N] of x: writes the chosen frames.
void paper_knots(const RowMatrix& x, const RowMatrix& m, int a, int N, std::vector<int>& bi, std::vector<int>& bj) {
  const int C = static_cast<int>(x.cols());
  const float inf = std::numeric_limits<float>::infinity();
  // Errors of the first segment (0..i) and the last (j..N), once per knot frame.
  RowMatrix first = RowMatrix::Zero(N, C), last = RowMatrix::Zero(N + 1, C);
  for (int i = 1; i <= N - 2; ++i) add_segment_error(x, m, a, a + i, first.row(i).data());
  for (int j = 2; j <= N - 1; ++j) add_segment_error(x, m, a + j, a + N, last.row(j).data());
  std::vector<float> best(C, inf), acc(C);
  bi.assign(C, 1);
  bj.assign(C, 2);
  for (int i = 1; i <= N - 2; ++i)
    for (int j = i + 1; j <= N - 1; ++j) {
      const float *f = first.row(i).data(), *l = last.row(j).data();
      for (int c = 0; c < C; ++c) acc[c] = f[c] + l[c];
      add_segment_error(x, m, a + i, a + j, acc.data());
      for (int c = 0; c < C; ++c)
        if (acc[c] < best[c]) best[c] = acc[c], bi[c] = i, bj[c] = j;
    }
}

}  // namespace

namespace detail {

void lsq_design(const float* u, int n, float ui, float uj, Eigen::MatrixXf& A, Eigen::VectorXf& c1, Eigen::VectorXf& c4) {
  A.setZero(n, 6);
  c1.setZero(n);
  c4.setZero(n);
  for (int r = 0; r < n; ++r) {
    if (u[r] <= ui) {
      const Basis w = basis(u[r] / ui, ui);
      c1(r) = w.h00, A(r, 2) = w.h10, A(r, 0) = w.h01, A(r, 3) = w.h11;
    } else if (u[r] <= uj) {
      const Basis w = basis((u[r] - ui) / (uj - ui), uj - ui);
      A(r, 0) = w.h00, A(r, 3) = w.h10, A(r, 1) = w.h01, A(r, 4) = w.h11;
    } else {
      const Basis w = basis((u[r] - uj) / (1 - uj), 1 - uj);
      A(r, 1) = w.h00, A(r, 4) = w.h10, c4(r) = w.h01, A(r, 5) = w.h11;
    }
  }
}

void lsq_design(int N, float ui, float uj, Eigen::MatrixXf& A, Eigen::VectorXf& c1, Eigen::VectorXf& c4) {
  std::vector<float> u(N - 1);
  for (int k = 1; k < N; ++k) u[k - 1] = float(k) / N;
  lsq_design(u.data(), N - 1, ui, uj, A, c1, c4);
}

double ridge_weight(double trace_AtA) { return 1e-5 * trace_AtA / 6 + 1e-12; }

// Ridge-anchored least squares: θ minimising |Aθ − y|² + λ|θ − θ0|²; returns |Aθ − y|².
template <class Y, class T0, class T>
Eigen::RowVectorXf ridge_solve(const Eigen::MatrixXf& A, const Y& y, const T0& theta0, T& theta) {
  Eigen::Matrix<float, 6, 6> G = A.transpose() * A;
  const float lambda = static_cast<float>(ridge_weight(G.trace()));
  G.diagonal().array() += lambda;
  theta = G.ldlt().solve(A.transpose() * y + lambda * theta0);
  return (A * theta - y).colwise().squaredNorm();
}

void refine_knots(int N, const Eigen::VectorXf& x, HermiteCurve& h) {
  Eigen::MatrixXf A;
  Eigen::VectorXf c1, c4, theta;
  Eigen::Matrix<float, 6, 1> anchor;
  anchor << h.p2, h.p3, h.s1, h.s2, h.s3, h.s4;
  auto solve = [&](float u2, float u3, Eigen::VectorXf& th) {
    lsq_design(N, u2, u3, A, c1, c4);
    const Eigen::VectorXf y = x.segment(1, N - 1) - c1 * h.p1 - c4 * h.p4;
    return ridge_solve(A, y, anchor, th)(0);
  };
  Eigen::VectorXf best_theta = anchor;
  float u2 = h.u2, u3 = h.u3, best = solve(u2, u3, best_theta);
  const float margin = 0.05f / N;
  for (float step = 0.5f / N; step > 0.04f / N; step *= 0.5f) {
    for (int iter = 0; iter < 4; ++iter) {
      bool moved = false;
      const float tries[4][2] = {{step, 0}, {-step, 0}, {0, step}, {0, -step}};
      for (const auto& d : tries) {
        const float a = u2 + d[0], b = u3 + d[1];
        if (a < margin || b > 1 - margin || b - a < margin) continue;
        const float e = solve(a, b, theta);
        if (e < best) best = e, u2 = a, u3 = b, best_theta = theta, moved = true;
      }
      if (!moved) break;
    }
  }
  h.u2 = u2, h.u3 = u3;
  h.p2 = best_theta(0), h.p3 = best_theta(1);
  h.s1 = best_theta(2), h.s2 = best_theta(3), h.s3 = best_theta(4), h.s4 = best_theta(5);
}

}  // namespace detail

namespace {

// The least-squares method's exhaustive search on interval rows [a, a+N]. For each frame
// pair the design matrix A is shared by all curves and has at most 4 non-zeros per row, so
// per curve only b = Aᵀy and |y|² are accumulated (in double, row by row over contiguous
// curves); θ = (AᵀA + λI)⁻¹(b + λθ0) and the error |y|² − 2θ·b + θᵀAᵀAθ follow from 6×6
// algebra. Writes u2, u3, p2, p3 and the slopes of every curve of `in`.
void lsq_search(const RowMatrix& x, const RowMatrix& m, int a, int N, CurveInterval& in) {
  const int C = static_cast<int>(x.cols());
  std::vector<double> best(C, std::numeric_limits<double>::infinity()), b(6 * size_t(C)), yy(C);
  std::vector<std::array<double, 6>> best_theta(C);
  std::vector<int> bi(C, 1), bj(C, 2);
  const float *xa = x.row(a).data(), *xb = x.row(a + N).data();
  for (int i = 1; i <= N - 2; ++i)
    for (int j = i + 1; j <= N - 1; ++j) {
      std::fill(b.begin(), b.end(), 0.0);
      std::fill(yy.begin(), yy.end(), 0.0);
      Eigen::Matrix<double, 6, 6> G = Eigen::Matrix<double, 6, 6>::Zero();
      const double ui = double(i) / N, uj = double(j) / N;
      for (int k = 1; k < N; ++k) {
        // Row k of A: up to 4 θ indices with weights (unused slots weigh 0); c1w, c4w weigh
        // the fixed keys p1, p4.
        const double u = double(k) / N;
        int idx[4];
        double w[4], c1w = 0, c4w = 0;
        if (k <= i) {
          const Basis h = basis(float(u / ui), float(ui));
          c1w = h.h00, idx[0] = 2, w[0] = h.h10, idx[1] = 0, w[1] = h.h01, idx[2] = 3, w[2] = h.h11, idx[3] = 1, w[3] = 0;
        } else if (k <= j) {
          const Basis h = basis(float((u - ui) / (uj - ui)), float(uj - ui));
          idx[0] = 0, w[0] = h.h00, idx[1] = 3, w[1] = h.h10, idx[2] = 1, w[2] = h.h01, idx[3] = 4, w[3] = h.h11;
        } else {
          const Basis h = basis(float((u - uj) / (1 - uj)), float(1 - uj));
          idx[0] = 1, w[0] = h.h00, idx[1] = 4, w[1] = h.h10, c4w = h.h01, idx[2] = 5, w[2] = h.h11, idx[3] = 0, w[3] = 0;
        }
        for (int p = 0; p < 4; ++p)
          for (int q = 0; q < 4; ++q) G(idx[p], idx[q]) += w[p] * w[q];
        const float* xk = x.row(a + k).data();
        double *b0 = &b[idx[0] * size_t(C)], *b1 = &b[idx[1] * size_t(C)], *b2 = &b[idx[2] * size_t(C)],
               *b3 = &b[idx[3] * size_t(C)];
        for (int c = 0; c < C; ++c) {
          const double v = double(xk[c]) - c1w * xa[c] - c4w * xb[c];
          b0[c] += w[0] * v, b1[c] += w[1] * v, b2[c] += w[2] * v, b3[c] += w[3] * v;
          yy[c] += v * v;
        }
      }
      const double lambda = detail::ridge_weight(G.trace());
      Eigen::Matrix<double, 6, 6> Gr = G;
      Gr.diagonal().array() += lambda;
      const Eigen::Matrix<double, 6, 6> Ginv = Gr.llt().solve(Eigen::Matrix<double, 6, 6>::Identity());
      for (int c = 0; c < C; ++c) {
        // The paper's values for this pair anchor the ridge: the optimum of error + λ|θ−θ0|²
        // has error at most the paper's.
        Eigen::Matrix<double, 6, 1> th0, bc;
        th0 << x(a + i, c), x(a + j, c), m(a, c) * N, m(a + i, c) * N, m(a + j, c) * N, m(a + N, c) * N;
        for (int p = 0; p < 6; ++p) bc(p) = b[p * size_t(C) + c];
        const Eigen::Matrix<double, 6, 1> th = Ginv * (bc + lambda * th0);
        const double err = yy[c] - 2 * th.dot(bc) + th.dot(G * th);
        if (err < best[c]) {
          best[c] = err, bi[c] = i, bj[c] = j;
          for (int p = 0; p < 6; ++p) best_theta[c][p] = th(p);
        }
      }
    }
  for (int c = 0; c < C; ++c) {
    HermiteCurve& h = in.curves[c];
    const auto& t = best_theta[c];
    h.u2 = float(bi[c]) / N, h.u3 = float(bj[c]) / N;
    h.p2 = float(t[0]), h.p3 = float(t[1]);
    h.s1 = float(t[2]), h.s2 = float(t[3]), h.s3 = float(t[4]), h.s4 = float(t[5]);
  }
}

// Knots at thirds for every curve of interval rows [a, a+N]: one design matrix for all
// curves, one ridge solve with the frames nearest the knots (and their slopes) as anchor.
void thirds_fit(const RowMatrix& x, const RowMatrix& m, int a, int N, CurveInterval& in) {
  const int C = static_cast<int>(x.cols());
  Eigen::MatrixXf A, y(N - 1, C), theta0(6, C), theta;
  Eigen::VectorXf c1, c4;
  detail::lsq_design(N, 1.0f / 3, 2.0f / 3, A, c1, c4);
  for (int k = 1; k < N; ++k) y.row(k - 1) = x.row(a + k) - c1(k - 1) * x.row(a) - c4(k - 1) * x.row(a + N);
  const int i = std::max(1, int(std::lround(N / 3.0))), j = std::min(N - 1, std::max(i + 1, int(std::lround(2 * N / 3.0))));
  theta0.row(0) = x.row(a + i);
  theta0.row(1) = x.row(a + j);
  theta0.row(2) = m.row(a) * N;
  theta0.row(3) = m.row(a + i) * N;
  theta0.row(4) = m.row(a + j) * N;
  theta0.row(5) = m.row(a + N) * N;
  detail::ridge_solve(A, y, theta0, theta);
  for (int c = 0; c < C; ++c) {
    HermiteCurve& h = in.curves[c];
    h.u2 = 1.0f / 3, h.u3 = 2.0f / 3;
    h.p2 = theta(0, c), h.p3 = theta(1, c);
    h.s1 = theta(2, c), h.s2 = theta(3, c), h.s3 = theta(4, c), h.s4 = theta(5, c);
  }
}

}  // namespace

CurveFit fit_curves(const Eigen::MatrixXf& poses, float fps, const std::vector<int>& keys, FitMethod method) {
  const int T = static_cast<int>(poses.rows()), C = static_cast<int>(poses.cols());
  if (keys.size() < 2) throw std::runtime_error("fit_curves: need at least 2 key frames, got " + std::to_string(keys.size()));
  for (size_t k = 0; k < keys.size(); ++k) {
    if (keys[k] < 0 || keys[k] >= T)
      throw std::runtime_error("fit_curves: key frame " + std::to_string(keys[k]) + " is outside the " +
                               std::to_string(T) + " frames");
    if (k > 0 && keys[k] < keys[k - 1] + 3)
      throw std::runtime_error("fit_curves: key frames " + std::to_string(keys[k - 1]) + " and " +
                               std::to_string(keys[k]) + " are closer than 3 frames");
  }
  if (!poses.allFinite()) throw std::runtime_error("fit_curves: pose vectors hold a non-finite value");
  const RowMatrix x = poses;
  const RowMatrix m = frame_slopes(x);
  CurveFit fit;
  std::vector<int> bi, bj;
  for (size_t k = 0; k + 1 < keys.size(); ++k) {
    const int a = keys[k], N = keys[k + 1] - keys[k];
    CurveInterval in;
    in.begin_s = a / double(fps);
    in.end_s = keys[k + 1] / double(fps);
    in.curves.resize(C);
    for (int c = 0; c < C; ++c) in.curves[c].p1 = x(a, c), in.curves[c].p4 = x(a + N, c);
    if (method == FitMethod::kPaper) {
      paper_knots(x, m, a, N, bi, bj);
      for (int c = 0; c < C; ++c) {
        HermiteCurve& h = in.curves[c];
        h.u2 = float(bi[c]) / N, h.u3 = float(bj[c]) / N;
        h.p2 = x(a + bi[c], c), h.p3 = x(a + bj[c], c);
        h.s1 = m(a, c) * N, h.s2 = m(a + bi[c], c) * N, h.s3 = m(a + bj[c], c) * N, h.s4 = m(a + N, c) * N;
      }
    } else if (method == FitMethod::kThirds) {
      thirds_fit(x, m, a, N, in);
    } else {
      lsq_search(x, m, a, N, in);
      if (method != FitMethod::kLeastSquares)
        for (int c = 0; c < C; ++c) detail::refine_knots(N, x.block(a, c, N + 1, 1), in.curves[c]);
    }
    fit.intervals.push_back(std::move(in));
  }
  if (method == FitMethod::kJoint) {
    // Key values refitted with the continuous knots, then the knots searched again around
    // their place for the new key values, then the key values once more. Each step only
    // lowers the error; more rounds gained under 0.5 % on the real clips.
    for (int c = 0; c < C; ++c) detail::refit_key_values(x, keys, c, fit);
    for (size_t k = 0; k + 1 < keys.size(); ++k) {
      const int a = keys[k], N = keys[k + 1] - keys[k];
      for (int c = 0; c < C; ++c) detail::refine_knots(N, x.block(a, c, N + 1, 1), fit.intervals[k].curves[c]);
    }
    for (int c = 0; c < C; ++c) detail::refit_key_values(x, keys, c, fit);
  }
  return fit;
}

}  // namespace dancenet::motion
