// Hermite curves: evaluation against the definition, segment decomposition, the paper's
// fit against a brute-force search, the improved fits, and curves → motion.
#include "dancenet/motion/fit_error.hpp"
#include "dancenet/motion/hermite.hpp"
#include "dancenet/motion/pose.hpp"
#include "dancenet/motion/skeleton.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace dancenet::motion {
namespace {

TEST(Hermite, InterpolatesKnotsWithTheirSlopes) {
  HermiteCurve c;
  c.p1 = 1, c.u2 = 0.25f, c.p2 = 2, c.u3 = 0.6f, c.p3 = -1, c.p4 = 0.5f;
  c.s1 = 3, c.s2 = -2, c.s3 = 0.5f, c.s4 = 4;
  EXPECT_FLOAT_EQ(c(0), 1);
  EXPECT_FLOAT_EQ(c(0.25f), 2);
  EXPECT_FLOAT_EQ(c(0.6f), -1);
  EXPECT_FLOAT_EQ(c(1), 0.5f);
  const float e = 1e-3f;
  for (auto [u, s] : {std::pair{0.0f, 3.0f}, {0.25f, -2.0f}, {0.6f, 0.5f}, {1.0f, 4.0f}}) {
    const float lo = std::max(0.0f, u - e), hi = std::min(1.0f, u + e);
    EXPECT_NEAR((c(hi) - c(lo)) / (hi - lo), s, 0.05f) << u;
  }
  // A cubic through the knots is reproduced exactly when the slopes are its derivative.
  auto f = [](float u) { return 2 * u * u * u - u * u + 0.5f * u + 1; };
  auto df = [](float u) { return 6 * u * u - 2 * u + 0.5f; };
  HermiteCurve g{f(0), f(1), 0.3f, f(0.3f), 0.7f, f(0.7f), df(0), df(0.3f), df(0.7f), df(1)};
  for (float u = 0; u <= 1; u += 0.05f) EXPECT_NEAR(g(u), f(u), 1e-5f);
  // Vectorised evaluation matches the scalar one.
  CurveInterval in{0, 1, {c, g}};
  const float us[3] = {0.1f, 0.5f, 0.9f};
  float out[6];
  evaluate_interval(in, us, 3, out);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(out[2 * i], c(us[i]));
    EXPECT_EQ(out[2 * i + 1], g(us[i]));
  }
}

TEST(Hermite, SegmentsCarryTimesAndPerSecondSlopes) {
  HermiteCurve c{0, 1, 0.25f, 0.3f, 0.75f, 0.8f, 2, 1, 1, 2};
  const auto seg = hermite_segments(c, 10.0, 10.5);
  EXPECT_DOUBLE_EQ(seg[0].t0, 10.0);
  EXPECT_DOUBLE_EQ(seg[0].t1, 10.125);
  EXPECT_DOUBLE_EQ(seg[2].t1, 10.5);
  EXPECT_FLOAT_EQ(seg[1].v0, 0.3f);
  EXPECT_FLOAT_EQ(seg[0].m0, 4.0f);  // 2 per u over 0.5 s
  // Each segment, evaluated as a standalone Hermite in seconds, matches the curve.
  for (const auto& s : seg)
    for (double t = s.t0; t <= s.t1; t += 0.01) {
      const double h = s.t1 - s.t0, tau = (t - s.t0) / h;
      const double v = (2 * tau * tau * tau - 3 * tau * tau + 1) * s.v0 + (tau * tau * tau - 2 * tau * tau + tau) * h * s.m0 +
                       (-2 * tau * tau * tau + 3 * tau * tau) * s.v1 + (tau * tau * tau - tau * tau) * h * s.m1;
      EXPECT_NEAR(v, c(float((t - 10.0) / 0.5)), 1e-5);
    }
}

// Squared error over the interval's frames of one fitted curve against column c.
double curve_error(const HermiteCurve& h, const Eigen::MatrixXf& x, int a, int N, int c) {
  double e = 0;
  for (int k = 0; k <= N; ++k) e += std::pow(h(float(k) / N) - x(a + k, c), 2);
  return e;
}

TEST(HermiteFit, PaperMethodFindsTheBestFramePair) {
  const Motion m = testing::smooth_motion(smpl_skeleton(), 50, 30, 9, 1.5f);
  const Eigen::MatrixXf x = to_pose_vectors(m);
  const std::vector<int> keys = {2, 17, 30};
  const CurveFit fit = fit_curves(x, 30, keys, FitMethod::kPaper);
  ASSERT_EQ(fit.intervals.size(), 2u);
  EXPECT_DOUBLE_EQ(fit.intervals[1].begin_s, 17 / 30.0);
  for (int iv = 0; iv < 2; ++iv) {
    const int a = keys[iv], N = keys[iv + 1] - a;
    for (int c : {0, 10, 45, 100, 167}) {
      const HermiteCurve& got = fit.intervals[iv].curves[c];
      EXPECT_EQ(got.p1, x(a, c));
      EXPECT_EQ(got.p4, x(a + N, c));
      // Brute force: every frame pair with the paper's knot values and central slopes.
      auto slope = [&](int f) { return (x(f + 1, c) - x(f - 1, c)) / 2 * N; };
      double best = std::numeric_limits<double>::infinity();
      for (int i = 1; i < N - 1; ++i)
        for (int j = i + 1; j < N; ++j) {
          HermiteCurve h{x(a, c), x(a + N, c), float(i) / N, x(a + i, c), float(j) / N, x(a + j, c),
                         slope(a), slope(a + i), slope(a + j), slope(a + N)};
          best = std::min(best, curve_error(h, x, a, N, c));
        }
      EXPECT_NEAR(curve_error(got, x, a, N, c), best, 1e-6 + 1e-4 * best) << iv << " " << c;
      EXPECT_NEAR(got.s1, slope(a), 1e-4f);
    }
  }
}

TEST(HermiteFit, ImprovedMethodsAreNeverWorseAndKeepTheKnotOrder) {
  const Motion m = testing::smooth_motion(smpl_skeleton(), 70, 30, 10, 2.0f);
  const Eigen::MatrixXf x = to_pose_vectors(m);
  const std::vector<int> keys = {0, 4, 20, 40, 69};  // includes a short interval (N = 4)
  const CurveFit paper = fit_curves(x, 30, keys, FitMethod::kPaper);
  const CurveFit lsq = fit_curves(x, 30, keys, FitMethod::kLeastSquares);
  const CurveFit cont = fit_curves(x, 30, keys, FitMethod::kContinuous);
  double e_paper = 0, e_lsq = 0, e_cont = 0;
  for (size_t iv = 0; iv + 1 < keys.size(); ++iv) {
    const int a = keys[iv], N = keys[iv + 1] - a;
    for (int c = 0; c < 168; ++c) {
      const double p = curve_error(paper.intervals[iv].curves[c], x, a, N, c);
      const double l = curve_error(lsq.intervals[iv].curves[c], x, a, N, c);
      const double k = curve_error(cont.intervals[iv].curves[c], x, a, N, c);
      EXPECT_LE(l, p * (1 + 1e-3) + 1e-9) << iv << " " << c;
      EXPECT_LE(k, l * (1 + 1e-3) + 1e-9) << iv << " " << c;
      const HermiteCurve& h = cont.intervals[iv].curves[c];
      EXPECT_GT(h.u2, 0);
      EXPECT_GT(h.u3, h.u2);
      EXPECT_LT(h.u3, 1);
      e_paper += p, e_lsq += l, e_cont += k;
    }
  }
  EXPECT_LT(e_lsq, 0.7 * e_paper);
  EXPECT_LE(e_cont, e_lsq);
}

// Squared error of curve c over every frame from the first key to the last (each key frame
// once), the quantity the joint method minimises.
double whole_error(const CurveFit& fit, const Eigen::MatrixXf& x, const std::vector<int>& keys, int c) {
  double e = 0;
  for (size_t iv = 0; iv + 1 < keys.size(); ++iv) {
    const int a = keys[iv], N = keys[iv + 1] - a;
    e += curve_error(fit.intervals[iv].curves[c], x, a, N, c) - std::pow(fit.intervals[iv].curves[c](1) - x(a + N, c), 2);
  }
  return e + std::pow(fit.intervals.back().curves[c](1) - x(keys.back(), c), 2);
}

// Smooth motion plus white noise on every pose-vector number (mocap jitter).
Eigen::MatrixXf noisy_poses(int frames, unsigned seed, float sigma) {
  Eigen::MatrixXf x = to_pose_vectors(testing::smooth_motion(smpl_skeleton(), frames, 30, seed, 1.5f));
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0, sigma);
  for (int i = 0; i < x.size(); ++i) x.data()[i] += n(rng);
  return x;
}

TEST(HermiteFit, JointSharesRefittedKeysAndIsNeverWorseThanContinuous) {
  const Eigen::MatrixXf x = noisy_poses(80, 31, 0.02f);
  const std::vector<int> keys = {0, 4, 19, 34, 49, 64, 79};  // includes a short interval (N = 4)
  const CurveFit cont = fit_curves(x, 30, keys, FitMethod::kContinuous);
  const CurveFit joint = fit_curves(x, 30, keys, FitMethod::kJoint);
  ASSERT_EQ(joint.intervals.size(), keys.size() - 1);
  double e_cont = 0, e_joint = 0;
  int moved = 0;
  for (int c = 0; c < 168; ++c) {
    const double ec = whole_error(cont, x, keys, c), ej = whole_error(joint, x, keys, c);
    EXPECT_LE(ej, ec * (1 + 1e-4) + 1e-9) << c;
    e_cont += ec, e_joint += ej;
    for (size_t iv = 0; iv + 1 < keys.size(); ++iv) {
      const HermiteCurve& h = joint.intervals[iv].curves[c];
      EXPECT_GT(h.u2, 0);
      EXPECT_GT(h.u3, h.u2);
      EXPECT_LT(h.u3, 1);
      // One key pose per key: the value that ends an interval starts the next.
      if (iv + 2 < keys.size()) {
        EXPECT_EQ(h.p4, joint.intervals[iv + 1].curves[c].p1);
      }
      moved += std::abs(h.p1 - x(keys[iv], c)) > 1e-3f;
    }
  }
  EXPECT_GT(moved, 168 * 3);  // the key values are fitted, not copied from the key frames
  EXPECT_LT(e_joint, 0.985 * e_cont);  // 0.979 here: white noise leaves the key frames little to win
  // Downstream: the curves still become motion (renormalised), and its error drops too.
  const Motion m = from_pose_vectors(x, smpl_skeleton(), 30);
  const std::vector<bool> all(24, true);
  const FitError fc = fit_error(m, 0, curves_to_motion(cont, m.skeleton, 30), all);
  const FitError fj = fit_error(m, 0, curves_to_motion(joint, m.skeleton, 30), all);
  EXPECT_LT(fj.rot_rms_deg, fc.rot_rms_deg);
}

TEST(HermiteFit, JointValuesAreTheLeastSquaresOptimumForItsKnots) {
  // With the knots held, a curve is linear in its key values and each interval's
  // (p2, p3, s1..s4): column j of the design is the curve with parameter j at 1, the rest
  // at 0. A dense solve of that system must match the joint method's banded one.
  const Eigen::MatrixXf x = noisy_poses(61, 32, 0.01f);
  const std::vector<int> keys = {0, 12, 30, 45, 60};
  const CurveFit joint = fit_curves(x, 30, keys, FitMethod::kJoint);
  const int K = static_cast<int>(keys.size()) - 1, n = K + 1 + 6 * K, T = keys.back() + 1;
  for (int c : {3, 40, 101}) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(T, n);
    for (int k = 0; k < K; ++k) {
      const int a = keys[k], N = keys[k + 1] - a;
      for (int j = 0; j < 8; ++j) {
        HermiteCurve h = joint.intervals[k].curves[c];
        float* p[8] = {&h.p1, &h.p4, &h.p2, &h.p3, &h.s1, &h.s2, &h.s3, &h.s4};
        for (float* v : p) *v = 0;
        *p[j] = 1;
        const int col = j == 0 ? k : j == 1 ? k + 1 : K + 1 + 6 * k + (j - 2);
        for (int f = (k == 0 ? 0 : 1); f <= N; ++f) A(a + f, col) = h(float(f) / N);
      }
    }
    Eigen::VectorXd y(T);
    for (int t = 0; t < T; ++t) y(t) = x(t, c);
    const Eigen::VectorXd theta = A.colPivHouseholderQr().solve(y);
    const double best = (A * theta - y).squaredNorm(), got = whole_error(joint, x, keys, c);
    EXPECT_NEAR(got, best, 1e-3 * best + 1e-9) << c;
    for (int k = 0; k <= K; ++k)
      EXPECT_NEAR(joint.intervals[std::min(k, K - 1)].curves[c](k == K ? 1.0f : 0.0f), theta(k), 2e-3) << c << " " << k;
  }
  // A motion that is one cubic over its whole length is a 4-knot curve in every interval
  // with any knots: reproduced exactly.
  Eigen::MatrixXf cubic(61, 1);
  for (int t = 0; t <= 60; ++t) {
    const double u = t / 60.0;
    cubic(t, 0) = float(0.2 - 0.8 * u + 2.1 * u * u - 1.4 * u * u * u);
  }
  const CurveFit exact = fit_curves(cubic, 30, keys, FitMethod::kJoint);
  EXPECT_LT(whole_error(exact, cubic, keys, 0), 1e-9);
}

TEST(HermiteFit, ThirdsKeepsTheKnotsFixedAndIsExactOnACubic) {
  // One cubic per interval is a 4-knot Hermite curve for any knots, so the least-squares
  // fit at thirds reproduces it; on smooth motion it is no worse than the paper's method
  // by much, and its knots never move (the property that makes it a learnable target).
  const int T = 40;
  Eigen::MatrixXf x(T, 2);
  for (int t = 0; t < T; ++t) {
    const double u = t / double(T - 1);
    x(t, 0) = float(0.3 + 1.2 * u - 2.5 * u * u + 1.7 * u * u * u);
    x(t, 1) = float(std::sin(3 * u));
  }
  const CurveFit fit = fit_curves(x, 30, {0, T - 1}, FitMethod::kThirds);
  const HermiteCurve& h = fit.intervals[0].curves[0];
  EXPECT_FLOAT_EQ(h.u2, 1.0f / 3);
  EXPECT_FLOAT_EQ(h.u3, 2.0f / 3);
  EXPECT_LT(curve_error(h, x, 0, T - 1, 0), 1e-8);

  const Motion m = testing::smooth_motion(smpl_skeleton(), 70, 30, 10, 2.0f);
  const Eigen::MatrixXf y = to_pose_vectors(m);
  const std::vector<int> keys = {0, 3, 20, 40, 69};  // includes the shortest interval (N = 3)
  const CurveFit thirds = fit_curves(y, 30, keys, FitMethod::kThirds);
  const CurveFit paper = fit_curves(y, 30, keys, FitMethod::kPaper);
  double e_thirds = 0, e_paper = 0;
  for (size_t iv = 0; iv + 1 < keys.size(); ++iv)
    for (int c = 0; c < 168; ++c) {
      const HermiteCurve& k = thirds.intervals[iv].curves[c];
      ASSERT_TRUE(std::isfinite(k.p2) && std::isfinite(k.s1) && std::isfinite(k.s4)) << iv << " " << c;
      EXPECT_FLOAT_EQ(k.u2, 1.0f / 3);
      e_thirds += curve_error(k, y, keys[iv], keys[iv + 1] - keys[iv], c);
      e_paper += curve_error(paper.intervals[iv].curves[c], y, keys[iv], keys[iv + 1] - keys[iv], c);
    }
  EXPECT_LT(e_thirds, 1.5 * e_paper);
  EXPECT_EQ(parse_fit_method("thirds"), FitMethod::kThirds);
  for (FitMethod f : kAllFitMethods) EXPECT_EQ(parse_fit_method(fit_method_name(f)), f);
  EXPECT_THROW(parse_fit_method("cubic"), std::invalid_argument);
}

TEST(HermiteFit, CurvesBecomeMotionWithSmallError) {
  const Motion m = testing::smooth_motion(smpl_skeleton(), 91, 30, 12, 1.0f);
  const Eigen::MatrixXf x = to_pose_vectors(m);
  const std::vector<int> keys = key_frames({0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0}, 30, m.frames());
  ASSERT_EQ(keys, (std::vector<int>{0, 15, 30, 45, 60, 75, 90}));
  for (FitMethod method : {FitMethod::kPaper, FitMethod::kLeastSquares}) {
    const Motion r = curves_to_motion(fit_curves(x, 30, keys, method), m.skeleton, 30);
    ASSERT_EQ(r.frames(), 91);
    for (const auto& q : r.local_rotations) EXPECT_NEAR(q.norm(), 1.0f, 1e-5f);
    const FitError e = fit_error(m, 0, r, moving_joints(m));
    EXPECT_EQ(e.joints_counted, 24);
    EXPECT_LT(e.rot_rms_deg, 1.0) << fit_method_name(method);  // smooth motion: small error
    EXPECT_LT(e.pos_rms_cm, 0.5);
    // Key frames are reproduced exactly.
    EXPECT_LT(angle_between(r.rotation(45, 7), m.rotation(45, 7)), 1e-5f);
  }
  // A 60 fps evaluation of 30 fps curves gives twice the frames, same key poses.
  const Motion r60 = curves_to_motion(fit_curves(x, 30, keys, FitMethod::kPaper), m.skeleton, 60);
  EXPECT_EQ(r60.frames(), 181);
  EXPECT_LT(angle_between(r60.rotation(90, 3), m.rotation(45, 3)), 1e-5f);
}

TEST(HermiteFit, RejectsBadKeys) {
  const Eigen::MatrixXf x = Eigen::MatrixXf::Zero(20, 7);
  EXPECT_THROW(fit_curves(x, 30, {0}, FitMethod::kPaper), std::runtime_error);
  EXPECT_THROW(fit_curves(x, 30, {0, 2}, FitMethod::kPaper), std::runtime_error);
  EXPECT_THROW(fit_curves(x, 30, {0, 25}, FitMethod::kPaper), std::runtime_error);
  EXPECT_EQ(key_frames({-1.0, 0.0, 0.05, 0.5, 100.0}, 30, 20), (std::vector<int>{0, 15}));
}

}  // namespace
}  // namespace dancenet::motion
