// Refitting curves to corrected frames with their knot times held (motion::refit_curves): what
// generation uses to carry per-frame corrections (planted feet) into the exported curves.
#include "dancenet/motion/hermite.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace dancenet::motion {
namespace {

constexpr float kFps = 30;

// Curves over beats of uneven length that do not fall on frames (like a song's), with random
// inner knots and values, made C1 by knot_slopes: 2 parameters.
CurveFit random_curves(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> v(-1, 1), u(0.2f, 0.4f);
  CurveFit fit;
  double t = 0;
  for (int k = 0; k < 8; ++k) {
    const double len = 0.43 + 0.05 * (k % 3);
    CurveInterval in{t, t + len, std::vector<HermiteCurve>(2)};
    for (HermiteCurve& h : in.curves) {
      h.p1 = k ? fit.intervals.back().curves[&h - in.curves.data()].p4 : v(rng);
      h.u2 = u(rng), h.u3 = h.u2 + u(rng), h.p2 = v(rng), h.p3 = v(rng), h.p4 = v(rng);
    }
    fit.intervals.push_back(in);
    t += len;
  }
  knot_slopes(fit);
  return fit;
}

double rms(const Eigen::MatrixXf& a, const Eigen::MatrixXf& b, int c) {
  return std::sqrt((a.col(c) - b.col(c)).squaredNorm() / a.rows());
}

TEST(RefitCurves, FramesOfTheCurvesGiveTheCurvesBack) {
  CurveFit fit = random_curves(1);
  const Eigen::MatrixXf x = evaluate_curves(fit, kFps);
  refit_curves(fit, x, kFps, 0, 2);
  const Eigen::MatrixXf y = evaluate_curves(fit, kFps);
  for (int c = 0; c < 2; ++c) EXPECT_LT(rms(x, y, c), 1e-4) << c;
}

TEST(RefitCurves, ACorrectionBetweenKnotsIsCarriedAndTheCurvesStayC1) {
  const CurveFit before = random_curves(2);
  CurveFit fit = before;
  Eigen::MatrixXf x = evaluate_curves(fit, kFps);
  // A smooth bump of 10 cm over about half a second, centred between two keys.
  const double centre = 0.5 * (fit.intervals[3].begin_s + fit.intervals[3].end_s);
  for (int k = 0; k < x.rows(); ++k) x(k, 0) += 0.1f * std::exp(-0.5 * std::pow((k / kFps - centre) / 0.12, 2));
  const double off = rms(x, evaluate_curves(fit, kFps), 0);
  refit_curves(fit, x, kFps, 0, 1);
  const Eigen::MatrixXf y = evaluate_curves(fit, kFps);
  EXPECT_LT(rms(x, y, 0), 0.1 * off);  // the curves follow the bump between their knots
  EXPECT_LT(rms(x, y, 1), 1e-6);       // a parameter left out is untouched
  for (size_t k = 0; k < fit.intervals.size(); ++k) {
    const CurveInterval &a = fit.intervals[k], &b = before.intervals[k];
    EXPECT_EQ(a.begin_s, b.begin_s);
    EXPECT_EQ(a.curves[0].u2, b.curves[0].u2);  // knot times held
    EXPECT_EQ(a.curves[0].u3, b.curves[0].u3);
    if (k + 1 == fit.intervals.size()) continue;
    const CurveInterval& n = fit.intervals[k + 1];
    EXPECT_EQ(a.curves[0].p4, n.curves[0].p1);  // one key value, and one slope per second there
    EXPECT_NEAR(a.curves[0].s4 / (a.end_s - a.begin_s), n.curves[0].s1 / (n.end_s - n.begin_s), 1e-4);
  }
}

TEST(RefitCurves, FramesOfAnotherWidthAreRefused) {
  CurveFit fit = random_curves(3);
  EXPECT_THROW(refit_curves(fit, Eigen::MatrixXf::Zero(10, 3), kFps, 0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace dancenet::motion
