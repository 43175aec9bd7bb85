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
