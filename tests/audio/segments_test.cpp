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

}  // namespace
}  // namespace dancenet::audio
