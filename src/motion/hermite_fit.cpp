// Fitting the 4-knot Hermite curves to frames: the paper's method and the least-squares
// improvement (hermite.hpp describes both). Work is in frame units inside an interval of N
// frames (knot frames 0 < i < j < N); stored slopes are per unit of u (× N).
#include "dancenet/motion/hermite.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace dancenet::motion {
namespace {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Basis {
  float h00, h10, h01, h11;  // h10, h11 already multiplied by the segment length
};

inline Basis basis(float tau, float len) {
  const float t2 = tau * tau, t3 = t2 * tau;
  return {2 * t3 - 3 * t2 + 1, (t3 - 2 * t2 + tau) * len, -2 * t3 + 3 * t2, (t3 - t2) * len};
}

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
#pragma omp simd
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

// For knots at u2 = ui, u3 = uj of an N-frame interval: the design matrix A ((N−1) × 6) of
// the in-between frames over θ = (p2, p3, s1, s2, s3, s4) (slopes per unit u), and the
// weights of the fixed key values p1 (c1) and p4 (c4).
void lsq_design(int N, float ui, float uj, Eigen::MatrixXf& A, Eigen::VectorXf& c1, Eigen::VectorXf& c4) {
  A.setZero(N - 1, 6);
  c1.setZero(N - 1);
  c4.setZero(N - 1);
  for (int k = 1; k < N; ++k) {
    const float u = float(k) / N;
    const int r = k - 1;
    if (u <= ui) {
      const Basis w = basis(u / ui, ui);
      c1(r) = w.h00, A(r, 2) = w.h10, A(r, 0) = w.h01, A(r, 3) = w.h11;
    } else if (u <= uj) {
      const Basis w = basis((u - ui) / (uj - ui), uj - ui);
      A(r, 0) = w.h00, A(r, 3) = w.h10, A(r, 1) = w.h01, A(r, 4) = w.h11;
    } else {
      const Basis w = basis((u - uj) / (1 - uj), 1 - uj);
      A(r, 1) = w.h00, A(r, 4) = w.h10, c4(r) = w.h01, A(r, 5) = w.h11;
    }
  }
}

// Ridge-anchored least squares: θ minimising |Aθ − y|² + λ|θ − θ0|² (λ tiny, relative to
// AᵀA, so it only decides directions the frames leave free); returns |Aθ − y|².
template <class Y, class T0, class T>
Eigen::RowVectorXf ridge_solve(const Eigen::MatrixXf& A, const Y& y, const T0& theta0, T& theta) {
  Eigen::Matrix<float, 6, 6> G = A.transpose() * A;
  const float lambda = 1e-5f * G.trace() / 6 + 1e-12f;
  G.diagonal().array() += lambda;
  theta = G.ldlt().solve(A.transpose() * y + lambda * theta0);
  return (A * theta - y).colwise().squaredNorm();
}

// Continuous knot positions for one curve: a pattern search on (u2, u3) from the best frame
// pair, re-solving the least-squares values and slopes at every trial; keeps the best.
void refine_knots(int N, const Eigen::VectorXf& x, HermiteCurve& h) {
  Eigen::MatrixXf A;
  Eigen::VectorXf c1, c4, theta;
  Eigen::Matrix<float, 6, 1> anchor;
  anchor << h.p2, h.p3, h.s1, h.s2, h.s3, h.s4;
  auto solve = [&](float u2, float u3, Eigen::VectorXf& th) {
    lsq_design(N, u2, u3, A, c1, c4);
    const Eigen::VectorXf y = x.segment(1, N - 1) - c1 * x(0) - c4 * x(N);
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
  Eigen::MatrixXf A;
  Eigen::VectorXf c1, c4;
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
    } else {
      std::vector<float> best(C, std::numeric_limits<float>::infinity());
      Eigen::MatrixXf theta0(6, C), theta, best_theta(6, C);
      bi.assign(C, 1);
      bj.assign(C, 2);
      for (int i = 1; i <= N - 2; ++i)
        for (int j = i + 1; j <= N - 1; ++j) {
          lsq_design(N, float(i) / N, float(j) / N, A, c1, c4);
          // The paper's values for this pair anchor the ridge: the least-squares optimum of
          // error + λ|θ−θ0|² has error at most the paper's.
          for (int c = 0; c < C; ++c)
            theta0.col(c) << x(a + i, c), x(a + j, c), m(a, c) * N, m(a + i, c) * N, m(a + j, c) * N, m(a + N, c) * N;
          const Eigen::MatrixXf Y = x.middleRows(a + 1, N - 1) - c1 * x.row(a) - c4 * x.row(a + N);  // (N−1) × C
          const Eigen::RowVectorXf err = ridge_solve(A, Y, theta0, theta);
          for (int c = 0; c < C; ++c)
            if (err(c) < best[c]) best[c] = err(c), bi[c] = i, bj[c] = j, best_theta.col(c) = theta.col(c);
        }
      for (int c = 0; c < C; ++c) {
        HermiteCurve& h = in.curves[c];
        h.u2 = float(bi[c]) / N, h.u3 = float(bj[c]) / N;
        h.p2 = best_theta(0, c), h.p3 = best_theta(1, c);
        h.s1 = best_theta(2, c), h.s2 = best_theta(3, c), h.s3 = best_theta(4, c), h.s4 = best_theta(5, c);
        if (method == FitMethod::kContinuous) refine_knots(N, x.block(a, c, N + 1, 1), h);
      }
    }
    fit.intervals.push_back(std::move(in));
  }
  return fit;
}

}  // namespace dancenet::motion
