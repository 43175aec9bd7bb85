// BC and BA: the analytic cases (static pose, minima on the beats, a 3-frame shift),
// the argrelextrema/gaussian_filter semantics they rest on, and bad input.
#include "dancenet/eval/beats.hpp"

#include "eval/test_motions.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dancenet::eval {
namespace {

using testing::speed_dips;
using testing::static_pose;

constexpr int kFirst = 10, kPeriod = 20, kFrames = 95;  // speed minima at 10, 30, 50, 70, 90

std::vector<double> beats_at(int shift, double fps = 30.0) {
  std::vector<double> b;
  for (int k = 0; k < 5; ++k) b.push_back((kFirst + k * kPeriod + shift) / fps);
  return b;
}

TEST(KinematicBeats, SpeedMinimaAreFound) {
  const Sequence s = speed_dips(kFrames, kFirst, kPeriod);
  EXPECT_EQ(local_minima(speed_envelope(s), 1), (std::vector<int>{10, 30, 50, 70, 90}));
  EXPECT_EQ(local_minima(speed_envelope(s), 5), (std::vector<int>{10, 30, 50, 70, 90}));
  EXPECT_TRUE(local_minima(speed_envelope(static_pose(50)), 1).empty());
}

TEST(KinematicBeats, ArgrelextremaClipSemantics) {
  // Edges never qualify (compared with themselves); plateaus are not strict minima; near the
  // edge the window is clipped rather than the point rejected.
  EXPECT_EQ(local_minima({0, 1, 2}, 1), std::vector<int>{});
  EXPECT_EQ(local_minima({3, 1, 2, 2, 2}, 3), std::vector<int>{1});
  EXPECT_EQ(local_minima({3, 1, 1, 2}, 1), std::vector<int>{});
  EXPECT_EQ(local_minima({5, 4, 3, 0, 3, 4, 5, 2, 6}, 3), (std::vector<int>{3, 7}));  // 7: window clipped at 8
}

TEST(GaussianSmooth, MatchesScipyReflectBorders) {
  // Constant signals stay constant (the kernel is normalised; 'reflect' adds no edge bias),
  // including signals shorter than the kernel radius.
  for (double v : gaussian_smooth(std::vector<double>(7, 2.5), 5.0)) EXPECT_NEAR(v, 2.5, 1e-12);
  // scipy.ndimage.gaussian_filter1d([0, 0, 1, 0, 0], 1) = [0.058422989, 0.2421052763, 0.3989434694, 0.2421052763, 0.058422989]
  const std::vector<double> out = gaussian_smooth({0, 0, 1, 0, 0}, 1.0);
  const double expected[] = {0.058422989, 0.2421052763, 0.3989434694, 0.2421052763, 0.058422989};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(out[i], expected[i], 1e-9) << i;
}

TEST(BeatConsistency, StaticPoseHasNoKinematicBeatsAndScoresZero) {
  Sequence s = static_pose(kFrames);
  s.beats = beats_at(0);
  EXPECT_EQ(beat_consistency(s), 0.0);
  EXPECT_EQ(beat_align(s, BeatAlignVariant::kFact), 0.0);
  EXPECT_EQ(beat_align(s, BeatAlignVariant::kBailando), 0.0);
}

TEST(BeatConsistency, MinimaOnTheBeatsScoreOne) {
  Sequence s = speed_dips(kFrames, kFirst, kPeriod);
  s.beats = beats_at(0);
  EXPECT_NEAR(beat_consistency(s), 1.0, 1e-12);
  EXPECT_NEAR(beat_align(s, BeatAlignVariant::kFact), 1.0, 1e-12);
}

TEST(BeatConsistency, ThreeFrameShiftScoresExpMinusHalf) {
  for (int shift : {-3, 3}) {
    Sequence s = speed_dips(kFrames, kFirst, kPeriod);
    s.beats = beats_at(shift);
    EXPECT_NEAR(beat_consistency(s), std::exp(-0.5), 1e-12) << shift;
    EXPECT_NEAR(beat_align(s, BeatAlignVariant::kFact), std::exp(-0.5), 1e-12) << shift;
  }
}

TEST(BeatConsistency, FractionalBeatTimesAreNotRounded) {
  Sequence s = speed_dips(kFrames, kFirst, kPeriod);
  s.beats = beats_at(0);
  for (double& b : s.beats) b += 1.5 / 30.0;  // 1.5 frames late
  EXPECT_NEAR(beat_consistency(s), std::exp(-1.5 * 1.5 / 18), 1e-12);
}

TEST(BeatAlign, BailandoUsesForwardDifferencesAndSmoothing) {
  // Bailando's speed v(t) = |x(t+1) − x(t)| puts the minima one frame early (9, 29, 49, 69;
  // the one at 89 is smoothed away at the border), so each music beat is 1 frame from its
  // nearest kinematic beat, except the last (90) which is 21 frames from 69.
  Sequence s = speed_dips(kFrames, kFirst, kPeriod);
  s.beats = beats_at(0);
  EXPECT_NEAR(beat_align(s, BeatAlignVariant::kBailando), (4 * std::exp(-1.0 / 18) + std::exp(-441.0 / 18)) / 5, 1e-12);
}

TEST(BeatAlign, FactWindowScalesWithFrameRate) {
  // At 60 fps the window is 10 frames (5 at 30 fps): a dip 8 frames after a deeper one is a
  // beat only with the shorter window.
  Sequence s = speed_dips(kFrames, kFirst, kPeriod, 60.0);
  s.beats = beats_at(0, 60.0);
  EXPECT_NEAR(beat_align(s, BeatAlignVariant::kFact), 1.0, 1e-12);
  const std::vector<double> e = {9, 5, 1, 5, 9, 9, 9, 9, 9, 9, 3, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9};
  EXPECT_EQ(local_minima(e, 10), std::vector<int>{2});
  EXPECT_EQ(local_minima(e, 5), (std::vector<int>{2, 10}));
}

TEST(BeatAlign, VariantNames) {
  EXPECT_EQ(beat_align_variant("fact"), BeatAlignVariant::kFact);
  EXPECT_EQ(beat_align_variant("bailando"), BeatAlignVariant::kBailando);
  EXPECT_STREQ(to_string(BeatAlignVariant::kBailando), "bailando");
  EXPECT_THROW(beat_align_variant("edge"), std::runtime_error);
}

TEST(BeatMetrics, BadInputThrows) {
  Sequence s = speed_dips(kFrames, kFirst, kPeriod);
  EXPECT_THROW(beat_consistency(s), std::runtime_error);  // no beats
  s.beats = {100.0, -2.0};                                 // none inside the motion
  EXPECT_THROW(beat_consistency(s), std::runtime_error);
  EXPECT_THROW(beat_align(s, BeatAlignVariant::kFact), std::runtime_error);
  s.beats = {std::nan("")};
  EXPECT_THROW(beat_consistency(s), std::runtime_error);
  Sequence tiny = speed_dips(2, 0, 20);
  tiny.beats = {0.0};
  EXPECT_THROW(beat_consistency(tiny), std::runtime_error);
}

}  // namespace
}  // namespace dancenet::eval
