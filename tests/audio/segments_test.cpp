// Per-beat and per-interval pooling, and the dataset statistics.
#include "dancenet/audio/segments.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dancenet/audio/features.hpp"

namespace dancenet::audio {
namespace {

// Frames whose every column equals the frame's time in seconds.
Matrix time_ramp(int T, int D = kFeatureDim) {
  Matrix m(T, D);
  for (int t = 0; t < T; ++t) m.row(t).setConstant(float(frame_time(t)));
  return m;
}

TEST(Segments, BeatFeaturesAreHammingWeightedMeansCentredOnTheBeat) {
  Matrix f = time_ramp(500);
  std::vector<double> beats = {1.0, 2.5, 5.0};
  Matrix b = beat_features(f, beats);
  ASSERT_EQ(b.rows(), 3);
  ASSERT_EQ(b.cols(), kFeatureDim);
  // A symmetric window over a linear ramp averages to (nearly) the centre time.
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(b(i, 0), beats[i], 0.012) << i;
  // A step inside the window: weights favour frames near the beat.
  Matrix step = Matrix::Zero(500, 1);
  for (int t = 0; t < 500; ++t) step(t, 0) = frame_time(t) >= 2.6 ? 1.0f : 0.0f;
  Matrix s = beat_features(step, {2.5});
  EXPECT_GT(s(0, 0), 0.05);
  EXPECT_LT(s(0, 0), 0.35);
  // Beyond the end: the last frame.
  EXPECT_NEAR(beat_features(f, {100.0})(0, 0), frame_time(499), 1e-5);
}

TEST(Segments, IntervalFeaturesSplitEachIntervalIntoSubWindows) {
  Matrix f = time_ramp(400, 3);
  std::vector<double> beats = {1.0, 2.0, 2.4, 2.42};
  Matrix m = interval_features(f, beats, 4);
  ASSERT_EQ(m.rows(), 3);
  ASSERT_EQ(m.cols(), 12);
  for (int s = 0; s < 4; ++s) EXPECT_NEAR(m(0, 3 * s), 1.0 + 0.25 * s + 0.125, 0.015) << s;
  // Sub-windows increase in time; an interval shorter than a frame still gets values.
  for (int s = 0; s + 1 < 4; ++s) EXPECT_LT(m(1, 3 * s), m(1, 3 * (s + 1)));
  for (int c = 0; c < 12; ++c) EXPECT_NEAR(m(2, c), 2.41, 0.02);
  EXPECT_EQ(interval_features(f, {1.0}, 4).rows(), 0);
  EXPECT_EQ(interval_features(f, {1.0}, 4).cols(), 12);
  EXPECT_THROW(interval_features(f, beats, 0), std::invalid_argument);
}

TEST(Segments, StatsMatchTheDirectComputationAndRoundTripJson) {
  std::mt19937 rng(2);
  std::normal_distribution<float> n(3.0f, 2.0f);
  Matrix a(300, 5), b(200, 5);
  for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = n(rng);
  for (Eigen::Index i = 0; i < b.size(); ++i) b.data()[i] = n(rng) * 0.5f + 1.0f;
  b.col(4).setConstant(7.0f);
  a.col(4).setConstant(7.0f);
  FeatureStats s(5);
  s.add(a);
  s.add(b);
  Matrix all(500, 5);
  all << a, b;
  for (int c = 0; c < 5; ++c) {
    double mean = all.col(c).cast<double>().mean();
    double var = (all.col(c).cast<double>().array() - mean).square().mean();
    EXPECT_NEAR(s.mean()[c], mean, 1e-5);
    if (c < 4) EXPECT_NEAR(s.std()[c], std::sqrt(var), 1e-5);
  }
  EXPECT_EQ(s.std()[4], 1.0f);  // constant column passes through
  Matrix z = s.standardize(all);
  EXPECT_NEAR(z.col(0).mean(), 0.0, 1e-4);
  EXPECT_NEAR(z(0, 4), 0.0, 1e-6);

  FeatureStats back = FeatureStats::from_json(nlohmann::json::parse(s.to_json().dump()));
  EXPECT_EQ(back.count(), 500);
  for (int c = 0; c < 5; ++c) {
    EXPECT_FLOAT_EQ(back.mean()[c], s.mean()[c]);
    EXPECT_FLOAT_EQ(back.std()[c], s.std()[c]);
  }
  EXPECT_THROW(s.add(Matrix::Zero(3, 4)), std::runtime_error);
  EXPECT_THROW(FeatureStats::from_json({{"dim", 2}}), std::runtime_error);
  nlohmann::json bad = s.to_json();
  bad["m2"] = {1.0, 2.0};
  EXPECT_THROW(FeatureStats::from_json(bad), std::runtime_error);
  bad = s.to_json();
  bad["mean"][0] = "x";
  EXPECT_THROW(FeatureStats::from_json(bad), std::runtime_error);
}

}  // namespace
}  // namespace dancenet::audio
