// Tests of the synthetic dance: pose mirroring, floor contact, motion statistics within
// those of real dance, several dances per song, phrases that repeat, beats that the motion
// marks, determinism.
#include "dancenet/synth/dance.hpp"

#include "dancenet/eval/motion_stats.hpp"
#include "dancenet/synth/choreography.hpp"
#include "dancenet/synth/move.hpp"
#include "dancenet/synth/pose.hpp"

#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace dancenet::synth {
namespace {

Dance dance_for(Style style, uint64_t seed, double seconds = 30, SongPlan* plan_out = nullptr) {
  SynthRng plan_rng(seed, 0), dance_rng(seed, 1);
  const SongPlan plan = make_song_plan(style, seconds, plan_rng);
  if (plan_out) *plan_out = plan;
  return synthesise_dance(plan, dance_rng);
}

std::vector<Eigen::Vector3f> joint_positions(const PoseChannels& p) {
  const auto& skel = motion::smpl_skeleton();
  Eigen::Quaternionf local[kSmplJoints], rot[kSmplJoints];
  std::vector<Eigen::Vector3f> pos(kSmplJoints);
  for (int j = 0; j < kSmplJoints; ++j) local[j] = joint_rotation(p, j);
  motion::forward_kinematics_frame(skel, Eigen::Vector3f(p[kRootX], 0, p[kRootZ]), local, pos.data(), rot);
  return pos;
}

TEST(SynthPose, MirroringSwapsSidesAndReflectsTheBody) {
  // Random poses inside the joint limits.
  SynthRng rng(4, 0);
  const auto& limits = joint_limits();
  for (int n = 0; n < 20; ++n) {
    PoseChannels p{};
    for (int j = 0; j < kSmplJoints; ++j)
      for (int a = 0; a < 3; ++a) p[3 * j + a] = float(rng.uniform(limits[j].lo[a], limits[j].hi[a]));
    p[kRootX] = float(rng.uniform(-0.2, 0.2));
    ASSERT_TRUE(within_limits(p));
    const PoseChannels mir = mirror_pose(p);
    EXPECT_EQ(mirror_pose(mir), p);
    const auto a = joint_positions(p), b = joint_positions(mir);
    for (int j = 0; j < kSmplJoints; ++j) {
      const Eigen::Vector3f reflected(-a[j].x(), a[j].y(), a[j].z());
      // The SMPL rest skeleton is itself symmetric to within ~1.5 cm per joint chain.
      EXPECT_LT((b[mirror_joint(j)] - reflected).norm(), 0.035f) << "pose " << n << " joint " << j;
    }
  }
}

TEST(SynthPose, AnatomicalAnglesMeanTheSameOnBothSides) {
  // Raising both arms by the same anatomical angle lifts both hands equally; a left-arm
  // raise puts the left hand (+x) above the head.
  PoseChannels p{};
  p[3 * kLShoulder + 2] = 80;
  p[3 * kRShoulder + 2] = 80;
  auto pos = joint_positions(p);
  EXPECT_NEAR(pos[kLWrist].y(), pos[kRWrist].y(), 0.02f);
  EXPECT_GT(pos[kLWrist].y(), pos[kHead].y());
  EXPECT_GT(pos[kLWrist].x(), 0.0f);
  EXPECT_LT(pos[kRWrist].x(), 0.0f);
  // Thigh forward (hip x < 0) moves the knee to +z, knee bend moves the ankle behind it.
  PoseChannels q{};
  q[3 * kLHip] = -60;
  q[3 * kLKnee] = 90;
  pos = joint_positions(q);
  EXPECT_GT(pos[kLKnee].z(), 0.2f);
  EXPECT_LT(pos[kLAnkle].z(), pos[kLKnee].z() - 0.2f);
}


// Lowest sole point (m above the floor) of frame t: heel and toe points as floor_height has them.
float lowest_sole(const motion::Motion& m, int t) {
  JointRotations r;
  for (int j = 0; j < kMoveJoints; ++j) r[j] = m.rotation(t, j);
  return m.root_positions[t].y() - floor_height(r);
}

struct StyleDances {
  std::vector<SongPlan> plans;
  std::vector<Dance> dances;
};
// One 30 s song of every style, danced once.
const StyleDances& style_dances() {
  static const StyleDances d = [] {
    StyleDances out;
    for (Style st : kAllStyles) {
      SongPlan plan;
      out.dances.push_back(dance_for(st, 31 + int(st), 30, &plan));
      out.plans.push_back(plan);
    }
    return out;
  }();
  return d;
}

TEST(SynthDance, FeetMeetTheFloor) {
  for (size_t i = 0; i < style_dances().dances.size(); ++i) {
    const motion::Motion& m = style_dances().dances[i].motion;
    ASSERT_EQ(m.frames(), 901);
    int grounded = 0;
    for (int t = 0; t < m.frames(); ++t) {
      const float low = lowest_sole(m, t);
      ASSERT_GT(low, -0.005f) << style_name(kAllStyles[i]) << " frame " << t;
      grounded += low < 0.02f;
    }
    EXPECT_GT(grounded, 0.8 * m.frames()) << style_name(kAllStyles[i]);
  }
}

// The default corpus (moves cut from real capture) must move like people: every figure of
// the motion statistics inside the range
// of the real dance clips (docs/eval.md: speed 0.21-1.18 m/s, stops 1.6-3.1 /s, variance
// 0.006-0.029 m², planted ankle 0.04-0.43 m/s).
TEST(SynthDance, MovesLikeRealDance) {
  std::vector<eval::MotionStats> stats;
  for (size_t i = 0; i < style_dances().dances.size(); ++i) {
    const eval::MotionStats s = eval::motion_stats(style_dances().dances[i].motion, style_name(kAllStyles[i]));
    std::printf("%-8s speed %.2f m/s, stops %.2f /s, variance %.4f m², distinct key poses %.2f, planted ankle %.3f m/s\n",
                style_name(kAllStyles[i]), s.speed_mps, s.stops_per_s, s.pose_var_m2, s.distinct_key_poses.value_or(-1),
                s.planted_ankle_speed_mps.value_or(-1));
    EXPECT_GT(s.speed_mps, 0.21);
    EXPECT_LT(s.speed_mps, 1.5);
    EXPECT_GT(s.stops_per_s, 1.2);
    EXPECT_LT(s.stops_per_s, 3.4);
    EXPECT_GT(s.pose_var_m2, 0.005);
    EXPECT_LT(s.pose_var_m2, 0.04);
    EXPECT_GT(s.distinct_key_poses.value_or(0), 0.3);
    EXPECT_LT(s.planted_ankle_speed_mps.value_or(1), 0.5);  // real clips: 0.05-0.95 (pivots count)
    stats.push_back(s);
  }
}

TEST(SynthDance, DancesOfAllMovesUseRealAndAuthoredOnes) {
  int real = 0, authored = 0;
  for (Style st : kAllStyles) {
    SynthRng plan_rng(40 + int(st), 0), rng(40 + int(st), 1);
    const Dance d = synthesise_dance(make_song_plan(st, 30, plan_rng), rng, 30, MoveSource::All);
    for (const std::string& m : d.beat_moves)
      if (!m.empty()) (m.rfind("real/", 0) == 0 ? real : authored) += 1;
  }
  std::printf("moves danced: %d real, %d authored\n", real, authored);
  EXPECT_GT(real, (real + authored) / 5);
  EXPECT_GT(authored, (real + authored) / 5);
}

TEST(SynthDance, ASongHasManyDances) {
  SynthRng plan_rng(5, 0);
  const SongPlan plan = make_song_plan(Style::HipHop, 20, plan_rng);
  SynthRng a(5, 1), b(5, 2);
  const Dance x = synthesise_dance(plan, a), y = synthesise_dance(plan, b);
  int same = 0;
  for (size_t k = 0; k < x.beat_moves.size(); ++k) same += !x.beat_moves[k].empty() && x.beat_moves[k] == y.beat_moves[k];
  EXPECT_LT(same, int(x.beat_moves.size()) / 4);
  const eval::SetStats s = eval::set_stats({{"x", eval::motion_stats(x.motion)}, {"y", eval::motion_stats(y.motion)}});
  ASSERT_TRUE(s.between_dance_distance_m.has_value());
  EXPECT_GT(*s.between_dance_distance_m, 0.03);
}

TEST(SynthDance, PhrasesRepeatWithinASection) {
  // A A' B A: the fourth phrase of a section's first occurrence dances the first one again.
  SynthRng plan_rng(12, 0), rng(12, 1);
  const SongPlan plan = make_song_plan(Style::PopRock, 90, plan_rng);
  const Choreography c = choreograph(plan, move_library(), rng);
  const int phrase = 2 * plan.meter;
  int checked = 0;
  std::set<std::string> seen;  // a section that comes back varies its phrases
  for (const Section& sec : plan.sections) {
    if (!seen.insert(sec.name).second || sec.bars * plan.meter < 4 * phrase) continue;
    const int b0 = sec.first_bar * plan.meter;
    auto moves_from = [&](int beat) {
      std::vector<int> out;
      for (const Step& s : c.steps)
        if (s.first_beat >= beat && s.first_beat < beat + phrase) out.push_back(s.move);
      return out;
    };
    EXPECT_EQ(moves_from(b0), moves_from(b0 + 3 * phrase)) << sec.name;
    ++checked;
  }
  EXPECT_GT(checked, 0);
  // Every beat is covered, steps in order.
  for (size_t k = 1; k < c.steps.size(); ++k)
    ASSERT_EQ(c.steps[k].first_beat, c.steps[k - 1].first_beat + move_library().moves[c.steps[k - 1].move].beats);
}

TEST(SynthDance, TheMotionMarksTheBeats) {
  // Moves are cut and joined at kinematic beats: most music beats have a speed minimum of
  // the body within 3 frames (100 ms).
  for (size_t i = 0; i < style_dances().dances.size(); ++i) {
    const motion::Motion& m = style_dances().dances[i].motion;
    const motion::WorldPose w = motion::forward_kinematics(m);
    const int J = m.skeleton.joints(), T = m.frames();
    std::vector<double> v(T, 0);
    for (int t = 1; t < T; ++t)
      for (int j = 0; j < J; ++j) v[t] += (w.positions[size_t(t) * J + j] - w.positions[size_t(t - 1) * J + j]).norm();
    std::vector<int> minima;
    for (int t = 2; t + 2 < T; ++t)
      if (v[t] < v[t - 1] && v[t] < v[t - 2] && v[t] <= v[t + 1] && v[t] <= v[t + 2]) minima.push_back(t);
    int hit = 0, n = 0;
    for (double b : m.beats) {
      const int f = int(std::lround(b * m.fps));
      if (f < 3 || f + 3 >= T) continue;
      ++n;
      hit += std::any_of(minima.begin(), minima.end(), [&](int t) { return std::abs(t - f) <= 3; });
    }
    std::printf("%-8s %d of %d beats have a speed minimum within 3 frames\n", style_name(kAllStyles[i]), hit, n);
    EXPECT_GT(hit, 0.5 * n) << style_name(kAllStyles[i]);
  }
}

TEST(SynthDance, DeterministicForASeed) {
  const Dance a = dance_for(Style::Latin, 77, 12), b = dance_for(Style::Latin, 77, 12), c = dance_for(Style::Latin, 78, 12);
  ASSERT_EQ(a.motion.frames(), b.motion.frames());
  for (size_t i = 0; i < a.motion.local_rotations.size(); ++i)
    ASSERT_EQ(a.motion.local_rotations[i].coeffs(), b.motion.local_rotations[i].coeffs());
  EXPECT_NE(a.beat_moves, c.beat_moves);
}

TEST(SynthMove, MirroringTwiceGivesTheMoveBackAndReflectsTheBody) {
  const Move& m = move_library().moves[0];
  const Move back = mirror_move(mirror_move(m));
  for (int s = 0; s < m.samples(); ++s)
    for (int j = 0; j < kMoveJoints; ++j) ASSERT_LT(back.rotations[s][j].angularDistance(m.rotations[s][j]), 1e-6f);
  const Move mir = mirror_move(m);
  const auto a = move_joint_positions(m, m.samples() / 2), b = move_joint_positions(mir, m.samples() / 2);
  for (int j = 0; j < kMoveJoints; ++j) {
    const Eigen::Vector3f reflected(-a[j].x(), a[j].y(), a[j].z());
    EXPECT_LT((b[mirror_joint(j)] - reflected).norm(), 0.04f) << "joint " << j;  // SMPL's rest pose is ~1.5 cm asymmetric
  }
}

}  // namespace
}  // namespace dancenet::synth
