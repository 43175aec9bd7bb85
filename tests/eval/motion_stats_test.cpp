// Motion statistics (eval/motion_stats.hpp): hand-built SMPL motions whose figures are known
// in closed form, and the shipped real dance clips, whose medians must fall where an
// independent measurement with the same definitions put real dance.
#include "dancenet/eval/motion_stats.hpp"
#include "dancenet/data/retarget.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

namespace dancenet::eval {
namespace {

constexpr int kLeftHip = 1, kLeftShoulder = 16, kRightShoulder = 17, kLeftElbow = 18, kLeftWrist = 20;

// `frames` frames of the SMPL rest pose with the pelvis at (0, 0.9, 0), 30 fps.
motion::Motion rest(int frames, float fps = 30) {
  motion::Motion m;
  m.skeleton = motion::smpl_skeleton();
  m.fps = fps;
  m.root_positions.assign(frames, Eigen::Vector3f(0, 0.9f, 0));
  m.local_rotations.assign(size_t(frames) * 24, Eigen::Quaternionf::Identity());
  return m;
}

float forearm_length() { return motion::smpl_skeleton().offsets[kLeftWrist].norm(); }

// An axis perpendicular to the left forearm, so turning the elbow about it swings the wrist
// on a circle of radius forearm_length().
Eigen::Vector3f across_forearm() {
  return motion::smpl_skeleton().offsets[kLeftWrist].cross(Eigen::Vector3f::UnitY()).normalized();
}

TEST(MotionStats, RigidBodyAtConstantVelocityHasExactSpeedAndNoPoseVariance) {
  for (float fps : {30.0f, 60.0f}) {  // 60 fps is resampled to 30 first: the same figures
    motion::Motion m = rest(int(3 * fps), fps);
    const Eigen::Vector3f velocity(0.3f, 0.0f, -0.4f);  // 0.5 m/s
    for (int t = 0; t < m.frames(); ++t) m.root_positions[t] += velocity * (t / fps);
    const MotionStats s = motion_stats(m);
    EXPECT_NEAR(s.speed_mps, 0.5, 1e-5) << fps;
    EXPECT_NEAR(s.pose_var_m2, 0, 1e-12) << fps;
    EXPECT_NEAR(*s.planted_ankle_speed_mps, 0.5, 1e-5) << fps;
    EXPECT_FALSE(s.distinct_key_poses) << "no beats, no key-pose figure";
  }
}

TEST(MotionStats, OscillatingWristStopsTwicePerCycleWithItsCircleVariance) {
  const double f = 1.5, amplitude = 0.8, phase = 0.3;  // Hz, rad; the phase keeps turnarounds off frames
  motion::Motion m = rest(300);
  std::vector<double> theta(m.frames());
  for (int t = 0; t < m.frames(); ++t) {
    theta[t] = amplitude * std::sin(2 * M_PI * f * t / 30.0 + phase);
    m.rotation(t, kLeftElbow) = Eigen::AngleAxisf(float(theta[t]), across_forearm());
  }
  const MotionStats s = motion_stats(m);
  // Only the wrist moves (1 of the 15 joints): along a chord of 2L·sin(|Δθ|/2) per frame.
  const double L = forearm_length();
  double chords = 0;
  std::complex<double> mean_turn = 0;
  for (int t = 0; t < m.frames(); ++t) {
    if (t + 1 < m.frames()) chords += 2 * L * std::sin(std::abs(theta[t + 1] - theta[t]) / 2);
    mean_turn += std::polar(1.0, theta[t]) / double(m.frames());
  }
  EXPECT_NEAR(s.speed_mps, chords * 30 / (m.frames() - 1) / 15, 1e-6);
  // The wrist sits at (cos θ, sin θ)·L in the plane of the swing: variance L²(1 − |E e^{iθ}|²),
  // shared by the 45 coordinates.
  EXPECT_NEAR(s.pose_var_m2, L * L * (1 - std::norm(mean_turn)) / 45, 1e-7);
  EXPECT_GT(s.pose_var_m2, 1e-4);
  EXPECT_NEAR(s.stops_per_s, 2 * f, 0.15);  // 30 turnarounds in 9.97 s
}

TEST(MotionStats, BeatAlignIsHighWhenTheMotionPausesOnTheBeats) {
  // A wrist swinging at 1 Hz pauses twice a second, at its turnarounds; music beats on the
  // turnarounds align (BA near 1), beats halfway between them do not.
  motion::Motion m = rest(300);
  for (int t = 0; t < m.frames(); ++t)
    m.rotation(t, kLeftElbow) = Eigen::AngleAxisf(float(0.8 * std::sin(2 * M_PI * t / 30.0)), across_forearm());
  EXPECT_FALSE(motion_stats(m).beat_align) << "no beats, no BA";
  motion::Motion on = m, off = m;
  for (double b = 0.25; b < 9.8; b += 0.5) on.beats.push_back(b), off.beats.push_back(b + 0.25);
  const double ba_on = *motion_stats(on).beat_align, ba_off = *motion_stats(off).beat_align;
  EXPECT_GT(ba_on, 0.9);
  EXPECT_LT(ba_off, 0.2);
}

TEST(MotionStats, PlantedAnkleSpeedIsTheLowerAnkleSlidingOnTheFloor) {
  // The left leg is raised and swings; the right foot slides at 0.4 m/s for 60 frames, then
  // the body jumps 10 cm and flies at 2 m/s (no longer planted).
  motion::Motion m = rest(120);
  float x = 0;
  for (int t = 0; t < m.frames(); ++t) {
    m.root_positions[t] = Eigen::Vector3f(x, t < 60 ? 0.9f : 1.0f, 0);
    x += (t < 60 ? 0.4f : 2.0f) / 30;
    m.rotation(t, kLeftHip) = Eigen::AngleAxisf(0.8f + 0.2f * std::sin(t / 3.0f), -Eigen::Vector3f::UnitX());
  }
  const MotionStats s = motion_stats(m);
  EXPECT_NEAR(*s.planted_ankle_speed_mps, 0.4, 1e-5);
}

TEST(MotionStats, KeyPosesAlternatingBetweenTwoPosesMakeTwoClusters) {
  // Beats at frames 5, 15, …, 95 (10 beats); around beat i the pose is A (rest, or rest with
  // the left elbow bent 5°: 1.3 mm mean joint distance, the same key pose) or B (both arms
  // raised 90°: about 15 cm from A), in the order A A' B A B A' B B A B.
  const char order[] = "AaBABaBBAB";
  motion::Motion m = rest(100);
  for (int t = 0; t < m.frames(); ++t) {
    const char pose = order[t / 10];
    if (pose == 'a') m.rotation(t, kLeftElbow) = Eigen::AngleAxisf(0.087f, across_forearm());
    if (pose == 'B') {
      m.rotation(t, kLeftShoulder) = Eigen::AngleAxisf(1.57f, Eigen::Vector3f::UnitZ());
      m.rotation(t, kRightShoulder) = Eigen::AngleAxisf(-1.57f, Eigen::Vector3f::UnitZ());
    }
  }
  for (int b = 0; b < 10; ++b) m.beats.push_back((10 * b + 5) / 30.0);
  m.beats.push_back(-1.0);   // outside the motion: skipped
  m.beats.push_back(100.0);  // likewise
  EXPECT_DOUBLE_EQ(*motion_stats(m).distinct_key_poses, 2.0 / 10);

  // Every beat a different pose, each two at least 90° of both arms apart: arms out (rest),
  // up, down, forward. One cluster per beat.
  const Eigen::Vector3f axes[] = {Eigen::Vector3f::UnitZ(), Eigen::Vector3f::UnitZ(), -Eigen::Vector3f::UnitZ(),
                                  Eigen::Vector3f::UnitY()};
  const float angles[] = {0.0f, 1.57f, 1.57f, 1.57f};
  motion::Motion varied = rest(40);
  for (int t = 0; t < varied.frames(); ++t) {
    varied.rotation(t, kLeftShoulder) = Eigen::AngleAxisf(angles[t / 10], axes[t / 10]);
    varied.rotation(t, kRightShoulder) = Eigen::AngleAxisf(-angles[t / 10], axes[t / 10]);
  }
  varied.beats = {5 / 30.0, 15 / 30.0, 25 / 30.0, 35 / 30.0};
  EXPECT_DOUBLE_EQ(*motion_stats(varied).distinct_key_poses, 1.0);

  // A chain: both arms raised 0, 0.6, 1.2 rad. Each step is within 8 cm, the two ends are
  // not: the third pose is measured against the cluster's first member, so it founds a
  // second cluster (a representative that followed its latest member would not).
  motion::Motion chain = rest(30);
  for (int t = 0; t < chain.frames(); ++t) {
    chain.rotation(t, kLeftShoulder) = Eigen::AngleAxisf(0.6f * (t / 10), Eigen::Vector3f::UnitZ());
    chain.rotation(t, kRightShoulder) = Eigen::AngleAxisf(-0.6f * (t / 10), Eigen::Vector3f::UnitZ());
  }
  chain.beats = {5 / 30.0, 15 / 30.0, 25 / 30.0};
  EXPECT_DOUBLE_EQ(*motion_stats(chain).distinct_key_poses, 2.0 / 3);
}

TEST(MotionStats, BetweenDanceDistanceIsTheMeanPairDistanceOfMeanPoses) {
  // A: rest. B: left elbow turned by 1 rad (only the wrist moves, by the chord 2L·sin(1/2)),
  // standing elsewhere (root-relative poses ignore where). C: like A.
  const motion::Motion a = rest(30), c = rest(40);
  motion::Motion b = rest(50);
  for (int t = 0; t < b.frames(); ++t) {
    b.rotation(t, kLeftElbow) = Eigen::AngleAxisf(1.0f, across_forearm());
    b.root_positions[t] = Eigen::Vector3f(3, 0.7f, -2);
  }
  const double d = 2 * forearm_length() * std::sin(0.5) / 15;
  const SetStats two = set_stats({{"a", motion_stats(a)}, {"b", motion_stats(b)}});
  EXPECT_NEAR(*two.between_dance_distance_m, d, 1e-6);
  const SetStats three = set_stats({{"a", motion_stats(a)}, {"b", motion_stats(b)}, {"c", motion_stats(c)}});
  EXPECT_NEAR(*three.between_dance_distance_m, (d + 0 + d) / 3, 1e-6);
  EXPECT_FALSE(set_stats({{"a", motion_stats(a)}}).between_dance_distance_m);
}

TEST(MotionStats, SetSummariesAreMedianMinMaxOverDancesThatHaveTheFigure) {
  std::vector<std::pair<std::string, MotionStats>> dances(4);
  const double speeds[] = {0.4, 0.1, 0.3, 0.9};
  for (int i = 0; i < 4; ++i) {
    dances[i].first = "d" + std::to_string(i);
    dances[i].second.speed_mps = speeds[i];
  }
  dances[2].second.distinct_key_poses = 0.5;
  const SetStats s = set_stats(dances);
  ASSERT_EQ(s.summary[0].first, "speed_mps");
  EXPECT_DOUBLE_EQ(s.summary[0].second->median, 0.35);  // even count: mean of the middle two
  EXPECT_DOUBLE_EQ(s.summary[0].second->min, 0.1);
  EXPECT_DOUBLE_EQ(s.summary[0].second->max, 0.9);
  ASSERT_EQ(s.summary[3].first, "distinct_key_poses");
  EXPECT_EQ(s.summary[3].second->dances, 1);
  EXPECT_FALSE(s.summary[4].second) << "no dance has a planted-ankle figure";

  const nlohmann::json j = to_json(s);
  EXPECT_DOUBLE_EQ(j["median"]["speed_mps"].get<double>(), 0.35);
  EXPECT_TRUE(j["median"]["planted_ankle_speed_mps"].is_null());
  EXPECT_TRUE(j["dances"]["d1"]["distinct_key_poses"].is_null());
  EXPECT_DOUBLE_EQ(j["dances"]["d2"]["distinct_key_poses"].get<double>(), 0.5);
  EXPECT_EQ(j["count"], 4);
  const std::string table = format_motion_stats(s, "set");
  EXPECT_NE(table.find("median"), std::string::npos) << table;
  EXPECT_NE(table.find("0.3500"), std::string::npos) << table;
}

TEST(MotionStats, HeadHeightScalingAndBadInput) {
  motion::Motion m = rest(10);
  const motion::Motion scaled = scale_to_head_height(m, "rest");
  const motion::WorldPose w = motion::forward_kinematics(scaled);
  EXPECT_NEAR(w.positions[15].y() - std::min(w.positions[7].y(), w.positions[8].y()), 1.45, 1e-5);
  EXPECT_EQ(stats_motion(m, "rest").skeleton.offsets, m.skeleton.offsets) << "SMPL motions are taken as they are";

  EXPECT_THROW(motion_stats(rest(1)), std::runtime_error);
  motion::Motion renamed = rest(10);
  renamed.skeleton.names[20] = "Tail";
  EXPECT_THROW(motion_stats(renamed), std::runtime_error);
}

// The median over frames of head y − the lower ankle's y.
double median_head_height(const motion::Motion& m) {
  const motion::WorldPose w = motion::forward_kinematics(m);
  std::vector<double> h;
  for (int t = 0; t < m.frames(); ++t) {
    const Eigen::Vector3f* p = &w.positions[size_t(t) * 24];
    h.push_back(p[15].y() - std::min(p[7].y(), p[8].y()));
  }
  std::nth_element(h.begin(), h.begin() + h.size() / 2, h.end());
  return h[h.size() / 2];
}

TEST(MotionStats, BvhWithoutCatalogueIsRetargetedAndScaledToHumanHeight) {
  const std::string path = data::shipped_clip_dir() + "/cmu_threejs_pirouette.bvh";
  const motion::Motion m = load_stats_motion(path, {});
  EXPECT_EQ(m.skeleton.names, motion::smpl_skeleton().names);
  EXPECT_NEAR(median_head_height(m), 1.45, 1e-3);
  std::printf("pirouette: median head height %.4f m retargeted, 1.45 m scaled\n",
              median_head_height(data::retarget_to_smpl(motion::read_motion(path), path)));
}

// The shipped free clips, each loaded once (via their catalogue) for the whole suite.
class RealClips : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string dir = data::shipped_clip_dir();
    const std::vector<data::ClipInfo> catalogue = data::read_clip_catalogue(dir);
    std::vector<std::pair<std::string, MotionStats>> dances;
    for (const data::ClipInfo& clip : catalogue)
      dances.emplace_back(clip.file, motion_stats(load_stats_motion(dir + "/" + clip.file, catalogue), clip.file));
    stats_ = new SetStats(set_stats(std::move(dances)));
    std::printf("%s", format_motion_stats(*stats_, "shipped real clips (data/mocap)").c_str());
  }
  static void TearDownTestSuite() { delete stats_; }
  static double median(const char* figure) {
    for (const auto& [name, summary] : stats_->summary)
      if (name == figure) return summary->median;
    return NAN;
  }
  static SetStats* stats_;
};
SetStats* RealClips::stats_ = nullptr;

TEST_F(RealClips, MediansFallInTheRealDanceRanges) {
  ASSERT_EQ(stats_->dances.size(), 14u);
  // The medians an independent measurement of real dance found with these definitions, ±30 %.
  EXPECT_NEAR(median("speed_mps"), 0.75, 0.3 * 0.75);
  EXPECT_NEAR(median("stops_per_s"), 2.0, 0.3 * 2.0);
  EXPECT_NEAR(median("pose_var_m2"), 0.013, 0.3 * 0.013);
  EXPECT_NEAR(median("planted_ankle_speed_mps"), 0.19, 0.3 * 0.19);
  EXPECT_TRUE(stats_->between_dance_distance_m);
}

}  // namespace
}  // namespace dancenet::eval
