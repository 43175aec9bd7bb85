// Hermite tracks: evaluation matches the cubic's definition, splitting is exact, interval
// splines join with continuous values, float rounding merges collapsing knots.
#include "dancenet/export/hermite.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace dancenet::exporter {
namespace {

HermiteTrack random_track(unsigned seed, int knots) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> gap(0.05, 0.6);
  HermiteTrack tr;
  double t = 0.2;
  for (int k = 0; k < knots; ++k) {
    tr.times.push_back(t);
    tr.values.push_back(n(rng));
    tr.in_slopes.push_back(3 * n(rng));
    tr.out_slopes.push_back(3 * n(rng));
    t += gap(rng);
  }
  return tr;
}

TEST(HermiteTrack, HitsKnotValuesAndSlopes) {
  const HermiteTrack tr = random_track(1, 6);
  for (int k = 0; k < tr.knots(); ++k) {
    EXPECT_DOUBLE_EQ(tr.value(tr.times[k]), tr.values[k]);
    // One-sided finite differences recover the in- and out-slopes (they differ at knots).
    const double h = 1e-6;
    if (k > 0) {
      EXPECT_NEAR((tr.value(tr.times[k]) - tr.value(tr.times[k] - h)) / h, tr.in_slopes[k], 1e-4);
      EXPECT_DOUBLE_EQ(tr.slope(tr.times[k], -1), tr.in_slopes[k]);
    }
    if (k + 1 < tr.knots()) {
      EXPECT_NEAR((tr.value(tr.times[k] + h) - tr.value(tr.times[k])) / h, tr.out_slopes[k], 1e-4);
      EXPECT_DOUBLE_EQ(tr.slope(tr.times[k], +1), tr.out_slopes[k]);
    }
  }
  // Constant outside the knots.
  EXPECT_DOUBLE_EQ(tr.value(-5), tr.values.front());
  EXPECT_DOUBLE_EQ(tr.value(50), tr.values.back());
  EXPECT_DOUBLE_EQ(tr.slope(-5, +1), 0.0);
}

TEST(HermiteTrack, SplitAnywhereKeepsTheCurveExactly) {
  const HermiteTrack original = random_track(2, 5);
  std::mt19937 rng(3);
  const double a = original.times.front(), b = original.times.back();
  std::uniform_real_distribution<double> u(a - 0.3, b + 0.3);  // some outside the knots
  std::vector<double> at = {original.times[2], original.times[2]};  // a knot, twice: merged
  for (int i = 0; i < 20; ++i) at.push_back(u(rng));
  std::sort(at.begin(), at.end());
  const HermiteTrack split = original.split_at(at);
  EXPECT_EQ(split.knots(), original.knots() + 20);
  split.validate("split");
  for (double t = a - 0.4; t <= b + 0.4; t += 0.0013) {
    EXPECT_NEAR(split.value(t), original.value(t), 1e-12) << t;
    EXPECT_NEAR(split.slope(t, +1), original.slope(t, +1), 1e-9) << t;
    EXPECT_NEAR(split.slope(t, -1), original.slope(t, -1), 1e-9) << t;
  }
  EXPECT_THROW(original.split_at({b, a}), std::runtime_error);
}

TEST(HermiteTrack, AppendIntervalConvertsSlopesAndSharesKeyKnots) {
  HermiteTrack tr;
  append_interval(tr, 1.0, 1.5, 0.3, 0.7, {0.0, 0.2, 0.9, 1.0}, {1.0, 2.0, 0.5, 0.1});
  append_interval(tr, 1.5, 2.5, 0.25, 0.5, {1.0, 0.5, 0.4, 0.0}, {-0.8, -1.0, 0.0, 2.0});
  tr.validate("appended");
  ASSERT_EQ(tr.knots(), 7);
  EXPECT_DOUBLE_EQ(tr.times[1], 1.15);
  EXPECT_DOUBLE_EQ(tr.in_slopes[1], 2.0 / 0.5);      // d/du → d/dt over a 0.5 s interval
  EXPECT_DOUBLE_EQ(tr.in_slopes[3], 0.1 / 0.5);      // the shared key knot keeps both slopes
  EXPECT_DOUBLE_EQ(tr.out_slopes[3], -0.8 / 1.0);
  EXPECT_DOUBLE_EQ(tr.value(2.0), 0.4);
  EXPECT_THROW(append_interval(tr, 2.5, 3.0, 0.3, 0.6, {0.7, 0, 0, 0}, {0, 0, 0, 0}), std::runtime_error);  // jump
  EXPECT_THROW(append_interval(tr, 2.0, 3.0, 0.3, 0.6, {0.4, 0, 0, 0}, {0, 0, 0, 0}), std::runtime_error);  // overlap
  EXPECT_THROW(append_interval(tr, 2.5, 3.0, 0.6, 0.3, {0.0, 0, 0, 0}, {0, 0, 0, 0}), std::runtime_error);  // u2 > u3
}

TEST(HermiteTrack, ValidateNamesTheProblem) {
  HermiteTrack tr = random_track(4, 3);
  tr.times[2] = tr.times[1];
  EXPECT_THROW(tr.validate("x"), std::runtime_error);
  tr = random_track(4, 3);
  tr.values.pop_back();
  EXPECT_THROW(tr.validate("x"), std::runtime_error);
  tr = random_track(4, 3);
  tr.in_slopes[1] = std::nan("");
  EXPECT_THROW(tr.validate("x"), std::runtime_error);
  EXPECT_THROW(HermiteTrack{}.validate("x"), std::runtime_error);
}

TEST(HermiteTrack, RoundingToFloatMergesKnotsThatCollapse) {
  HermiteTrack tr;
  tr.times = {100.0, 100.0 + 1e-9, 101.0};
  tr.values = {1.0, 1.0, 2.0};
  tr.in_slopes = {0.0, 5.0, 7.0};
  tr.out_slopes = {3.0, 4.0, 0.0};
  const HermiteTrack r = round_times_to_float(tr);
  ASSERT_EQ(r.knots(), 2);
  EXPECT_EQ(r.times[0], double(100.0f));
  EXPECT_DOUBLE_EQ(r.out_slopes[0], 4.0);
  EXPECT_DOUBLE_EQ(r.in_slopes[1], 7.0);
  for (double t : r.times) EXPECT_EQ(t, double(float(t)));
}

// The spec's CUBICSPLINE evaluation of keys at time t (component c).
double spec_cubic(const CubicKeys& k, int n, double t, int c) {
  size_t i = 0;
  while (i + 2 < k.times.size() && t >= k.times[i + 1]) ++i;
  const double td = double(k.times[i + 1]) - k.times[i], s = (t - k.times[i]) / td, s2 = s * s, s3 = s2 * s;
  auto at = [&](size_t key, int part) { return double(k.output[(3 * key + part) * n + c]); };
  return (2 * s3 - 3 * s2 + 1) * at(i, 1) + td * (s3 - 2 * s2 + s) * at(i, 2) + (-2 * s3 + 3 * s2) * at(i + 1, 1) +
         td * (s3 - s2) * at(i + 1, 0);
}

TEST(CubicSplineKeys, TranslationKeysAreTheKnotUnionAndExact) {
  std::array<HermiteTrack, 3> tr = {random_track(5, 4), random_track(6, 5), random_track(7, 3)};
  // Give the components one common span so the curve is defined by all three throughout.
  for (auto& t : tr) {
    const double a = t.times.front(), b = t.times.back();
    for (auto& x : t.times) x = 0.5 + (x - a) / (b - a) * 2.0;
  }
  const CubicKeys k = cubic_spline_keys(tr.data(), 3, false);
  EXPECT_EQ(k.times.size(), 4u + 5 + 3 - 4);  // the three share their first and last knots
  EXPECT_EQ(k.output.size(), k.times.size() * 9);
  for (double t = 0.5; t < 2.5; t += 0.0037)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(spec_cubic(k, 3, t, c), tr[c].value(t), 2e-5 * (1 + std::abs(tr[c].value(t))));
}

TEST(CubicSplineKeys, RotationKeysAreUnitAndFollowTheNormalisedCurve) {
  std::array<HermiteTrack, 4> q;
  for (int c = 0; c < 4; ++c) {
    append_interval(q[c], 0.0, 0.5, 0.3, 0.6, {c == 3 ? 1.0 : 0.0, 0.3, 0.5, 0.2}, {0.5, 1.0, -0.5, 0.2});
    append_interval(q[c], 0.5, 1.2, 0.2, 0.7, {0.2, 0.6, 0.1, c == 0 ? 0.9 : 0.3}, {0.4, -1.0, 2.0, 0.0});
  }
  const CubicKeys k = cubic_spline_keys(q.data(), 4, true, 1e-5);
  EXPECT_LE(k.max_error, 1e-5);
  EXPECT_GT(k.times.size(), 7u);  // more than the knots: the normalised curve needed splits
  for (size_t i = 0; i < k.times.size(); ++i) {
    Eigen::Vector4d v;
    for (int c = 0; c < 4; ++c) v[c] = k.output[(3 * i + 1) * 4 + c];
    EXPECT_NEAR(v.norm(), 1.0, 1e-6);
  }
  double worst = 0;
  for (double t = 0.0; t < 1.2; t += 0.0011) {
    Eigen::Vector4d got, want;
    for (int c = 0; c < 4; ++c) {
      got[c] = spec_cubic(k, 4, t, c);
      want[c] = q[c].value(t);
    }
    worst = std::max(worst, (got.normalized() - want.normalized()).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 2e-5);
  std::array<HermiteTrack, 4> zero;
  for (auto& z : zero) append_interval(z, 0.0, 1.0, 0.3, 0.6, {0, 0, 0, 0}, {0, 0, 0, 0});
  EXPECT_THROW(cubic_spline_keys(zero.data(), 4, true), std::runtime_error);
}

}  // namespace
}  // namespace dancenet::exporter
