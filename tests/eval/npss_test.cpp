// NPSS: identity, a closed-form frequency shift, and the reference code's real-part behaviour.
#include "dancenet/eval/npss.hpp"

#include "dancenet/core/threads.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace dancenet::eval {
namespace {

Eigen::MatrixXd wave(int frames, double cycles, bool sine) {
  Eigen::MatrixXd m(frames, 1);
  for (int t = 0; t < frames; ++t) {
    const double a = 2 * M_PI * cycles * t / frames;
    m(t, 0) = sine ? std::sin(a) : std::cos(a);
  }
  return m;
}

TEST(Npss, SignalWithItselfIsZero) {
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0, 1);
  Eigen::MatrixXd x(97, 21);  // odd, non-power-of-two length
  for (int i = 0; i < x.size(); ++i) x.data()[i] = n(rng);
  EXPECT_NEAR(npss({x}, {x}), 0, 1e-12);
  EXPECT_NEAR(npss({x}, {x}, NpssSpectrum::kReferenceRealPart), 0, 1e-12);
}

TEST(Npss, OneFrequencyStepIsEmdOne) {
  // cos at 2 and at 3 cycles: each spectrum is half at k and half at T−k, so the CDFs differ
  // by 1/2 on exactly two frequencies (k = 2 and k = T−3): EMD = 1.
  EXPECT_NEAR(npss({wave(64, 3, false)}, {wave(64, 2, false)}), 1.0, 1e-9);
  EXPECT_NEAR(npss({wave(64, 5, false)}, {wave(64, 2, false)}), 3.0, 1e-9);
}

TEST(Npss, RealPartVariantIsPhaseSensitive) {
  // gt = cos 2 + cos 5 cycles, gen = cos 2 + sin 5: the same |F|², so NPSS 0. Re(F)² drops the
  // sine (purely imaginary DFT): gen's CDF is 1/2 from k = 2, gt's steps 1/4 at k = 2, 5, 59, 62,
  // so the CDFs differ by 1/4 on k = 2…4 and 59…61: EMD = 6/4.
  const Eigen::MatrixXd gt = wave(64, 2, false) + wave(64, 5, false);
  const Eigen::MatrixXd gen = wave(64, 2, false) + wave(64, 5, true);
  EXPECT_NEAR(npss({gen}, {gt}), 0, 1e-9);
  EXPECT_NEAR(npss({gen}, {gt}, NpssSpectrum::kReferenceRealPart), 1.5, 1e-9);
}

TEST(Npss, WeightsByGroundTruthPower) {
  // Two dims: dim 0 differs (EMD 1) with GT power P0, dim 1 equal with power 4·P0 → 1/5.
  Eigen::MatrixXd gt(64, 2), gen(64, 2);
  gt.col(0) = wave(64, 2, false);
  gen.col(0) = wave(64, 3, false);
  gt.col(1) = 2 * wave(64, 4, false);
  gen.col(1) = gt.col(1);
  EXPECT_NEAR(npss({gen}, {gt}), 0.2, 1e-9);
}

// Pairs are scored on every core; the figure is the same to the bit at 1 and 3 threads.
TEST(Npss, TheFigureDoesNotDependOnTheThreadCount) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n;
  std::vector<Eigen::MatrixXd> a, b;
  for (int k = 0; k < 7; ++k) {
    a.push_back(Eigen::MatrixXd::NullaryExpr(97 + k, 6, [&] { return n(rng); }));
    b.push_back(Eigen::MatrixXd::NullaryExpr(97 + k, 6, [&] { return n(rng); }));
  }
  const int before = core::num_threads();
  core::set_num_threads(1);
  const double one = npss(a, b);
  core::set_num_threads(3);
  const double three = npss(a, b);
  core::set_num_threads(before);
  EXPECT_EQ(one, three);
  EXPECT_GT(one, 0.0);
}

TEST(Npss, BadInputThrows) {
  EXPECT_THROW(npss({}, {}), std::runtime_error);
  EXPECT_THROW(npss({wave(10, 1, false)}, {wave(11, 1, false)}), std::runtime_error);
  EXPECT_THROW(npss({wave(10, 1, false)}, {}), std::runtime_error);
  EXPECT_THROW(npss({Eigen::MatrixXd::Ones(10, 1)}, {Eigen::MatrixXd::Zero(10, 1)}), std::runtime_error);
  Eigen::MatrixXd nan = wave(10, 1, false);
  nan(3, 0) = std::nan("");
  EXPECT_THROW(npss({nan}, {wave(10, 1, false)}), std::runtime_error);
}

}  // namespace
}  // namespace dancenet::eval
