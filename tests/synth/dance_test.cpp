// Tests of the synthetic dance: joint limits, floor contact, mirror symmetry, the grammar
// (strong downbeats, repeated choruses), motion beats on music beats, and that styles
// are told apart by their pose statistics.
#include "dancenet/synth/dance.hpp"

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
  for (Style st : kAllStyles) {
    for (const DanceMove& m : style_moves(st)) {
      EXPECT_TRUE(within_limits(m.pose)) << style_name(st) << " " << m.name;
      const PoseChannels mir = mirror_pose(m.pose);
      EXPECT_EQ(mirror_pose(mir), m.pose);
      const auto a = joint_positions(m.pose), b = joint_positions(mir);
      for (int j = 0; j < kSmplJoints; ++j) {
        const Eigen::Vector3f reflected(-a[j].x(), a[j].y(), a[j].z());
        // The SMPL rest skeleton is itself symmetric to within ~1.5 cm per joint chain.
        EXPECT_LT((b[mirror_joint(j)] - reflected).norm(), 0.035f) << style_name(st) << " " << m.name << " joint " << j;
      }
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

TEST(SynthDance, EveryFrameRespectsJointLimitsAndTheFloor) {
  const auto& skel = motion::smpl_skeleton();
  for (Style st : kAllStyles) {
    const Dance d = dance_for(st, 21);
    ASSERT_EQ(d.motion.frames(), 901);
    ASSERT_EQ(d.frames.size(), 901u);
    int grounded = 0;
    for (int f = 0; f < d.motion.frames(); ++f) {
      ASSERT_TRUE(within_limits(d.frames[f])) << style_name(st) << " frame " << f;
      const float low = lowest_foot_point(skel, d.motion.root_positions[f], d.frames[f]);
      ASSERT_GT(low, -1e-4f) << style_name(st) << " frame " << f << ": a foot is below the floor";
      grounded += low < 2e-3f;
      for (int j = 0; j < kSmplJoints; ++j) {
        const Eigen::Quaternionf& q = d.motion.rotation(f, j);
        ASSERT_NEAR(q.norm(), 1.0f, 1e-4f);
        ASSERT_LT(q.angularDistance(joint_rotation(d.frames[f], j)), 1e-4f);
      }
      // The pelvis stays near home (steps, sways and foot planting), at a standing-to-crouching height.
      ASSERT_LT(std::hypot(d.motion.root_positions[f].x(), d.motion.root_positions[f].z()), 0.4f);
      ASSERT_GT(d.motion.root_positions[f].y(), 0.55f);
      ASSERT_LT(d.motion.root_positions[f].y(), 1.2f);
    }
    // Feet on the floor except in the air of a jump.
    EXPECT_GT(grounded, 0.85 * d.motion.frames()) << style_name(st);
  }
}

TEST(SynthDance, GrammarPutsStrongMovesOnDownbeatsAndRepeatsChoruses) {
  for (Style st : kAllStyles) {
    SongPlan plan;
    const Dance d = dance_for(st, 4, 60, &plan);
    const auto& moves = style_moves(st);
    ASSERT_EQ(d.beat_moves.size(), plan.beats.size());
    for (size_t b = 0; b < plan.beats.size(); b += plan.meter) {
      const int m = d.beat_moves[b] < 0 ? -d.beat_moves[b] - 1 : d.beat_moves[b];
      EXPECT_TRUE(moves[m].strong) << style_name(st) << " downbeat " << b << " has " << moves[m].name;
    }
    // The second chorus dances what the first did (its phrases are the section's).
    std::vector<const Section*> choruses;
    for (const Section& s : plan.sections)
      if (s.name == "chorus") choruses.push_back(&s);
    ASSERT_GE(choruses.size(), 2u) << style_name(st);
    const int a = choruses[0]->first_bar * plan.meter, b = choruses[1]->first_bar * plan.meter;
    const int n = std::min<int>(choruses[1]->bars * plan.meter, int(d.beat_moves.size()) - b);
    ASSERT_GE(n, plan.meter);
    for (int i = 0; i < n; ++i) EXPECT_EQ(d.beat_moves[a + i], d.beat_moves[b + i]) << style_name(st) << " beat " << i;
    // Somewhere in the song a phrase is danced mirrored (left/right).
    int mirrored = 0;
    for (int m : d.beat_moves) mirrored += m < 0;
    EXPECT_GT(mirrored, int(d.beat_moves.size()) / 5) << style_name(st);
  }
}

// Mean joint speed per frame (m/s over all joints).
std::vector<double> mean_joint_speed(const motion::Motion& m) {
  const motion::WorldPose w = motion::forward_kinematics(m);
  const int J = m.skeleton.joints();
  std::vector<double> v(m.frames(), 0.0);
  for (int t = 1; t < m.frames(); ++t) {
    for (int j = 0; j < J; ++j) v[t] += (w.positions[size_t(t) * J + j] - w.positions[size_t(t - 1) * J + j]).norm();
    v[t] *= m.fps / J;
  }
  v[0] = v[1];
  return v;
}

TEST(SynthDance, MotionBeatsAlignWithMusicBeats) {
  for (Style st : kAllStyles) {
    SongPlan plan;
    const Dance d = dance_for(st, 8, 30, &plan);
    const std::vector<double> v = mean_joint_speed(d.motion);
    std::vector<double> minima;  // kinematic beats: local minima of the mean joint speed
    for (size_t t = 2; t + 2 < v.size(); ++t)
      if (v[t] < v[t - 1] && v[t] <= v[t + 1] && v[t] < v[t - 2] && v[t] <= v[t + 2]) minima.push_back(t / d.motion.fps);
    auto nearest = [](const std::vector<double>& xs, double x) {
      double best = 1e9;
      for (double y : xs) best = std::min(best, std::abs(x - y));
      return best;
    };
    const double tol = 2.5 / d.motion.fps;  // two and a half frames
    int beats_hit = 0, minima_hit = 0, counted = 0;
    for (double b : plan.beats)
      if (b > 0.5 && b < plan.duration_s - 0.5) beats_hit += nearest(minima, b) <= tol, ++counted;
    for (double m : minima) minima_hit += nearest(plan.beats, m) <= tol;
    const double beat_recall = double(beats_hit) / counted, minima_precision = double(minima_hit) / minima.size();
    std::printf("  %-8s beats with a motion beat within 2.5 frames: %.2f; motion beats on a music beat: %.2f\n",
                style_name(st), beat_recall, minima_precision);
    EXPECT_GT(beat_recall, 0.8) << style_name(st);
    EXPECT_GT(minima_precision, 0.65) << style_name(st);
  }
}

// Per-song pose statistics: mean and spread of every joint's position relative to the pelvis.
std::vector<double> pose_statistics(const Dance& d) {
  const motion::WorldPose w = motion::forward_kinematics(d.motion);
  const int J = kSmplJoints, T = d.motion.frames();
  std::vector<double> mean(3 * J, 0.0), sq(3 * J, 0.0);
  for (int t = 0; t < T; ++t)
    for (int j = 0; j < J; ++j)
      for (int a = 0; a < 3; ++a) {
        const double x = w.positions[size_t(t) * J + j][a] - w.positions[size_t(t) * J][a];
        mean[3 * j + a] += x / T;
        sq[3 * j + a] += x * x / T;
      }
  std::vector<double> f = mean;
  for (int i = 0; i < 3 * J; ++i) f.push_back(std::sqrt(std::max(0.0, sq[i] - mean[i] * mean[i])));
  return f;
}

TEST(SynthDance, StylesHaveDistinctPoseStatistics) {
  // Nearest-centroid style classification: centroids from songs of one seed range,
  // classifying songs of another.
  const int per_style = 3;
  std::vector<std::vector<double>> centroid(kStyleCount);
  for (int s = 0; s < kStyleCount; ++s)
    for (int k = 0; k < per_style; ++k) {
      const auto f = pose_statistics(dance_for(kAllStyles[s], 100 + k, 20));
      if (centroid[s].empty()) centroid[s].assign(f.size(), 0.0);
      for (size_t i = 0; i < f.size(); ++i) centroid[s][i] += f[i] / per_style;
    }
  int correct = 0, total = 0;
  for (int s = 0; s < kStyleCount; ++s)
    for (int k = 0; k < per_style; ++k) {
      const auto f = pose_statistics(dance_for(kAllStyles[s], 200 + k, 20));
      int best = -1;
      double best_d = 1e18;
      for (int c = 0; c < kStyleCount; ++c) {
        double dist = 0;
        for (size_t i = 0; i < f.size(); ++i) dist += (f[i] - centroid[c][i]) * (f[i] - centroid[c][i]);
        if (dist < best_d) best_d = dist, best = c;
      }
      correct += best == s;
      if (best != s) std::printf("  %s song %d looks like %s\n", style_name(kAllStyles[s]), k, style_name(kAllStyles[best]));
      ++total;
    }
  std::printf("  nearest-style accuracy on held-out songs: %d/%d\n", correct, total);
  EXPECT_GE(correct, total - 1);
}

TEST(SynthDance, TheSupportingFootStaysPlanted) {
  // Mean horizontal speed of the lower foot (ankle, foot joints averaged): without the
  // planting correction it was 0.09-0.53 m/s depending on the style.
  for (Style st : kAllStyles) {
    const Dance d = dance_for(st, 8);
    const motion::WorldPose w = motion::forward_kinematics(d.motion);
    double sum = 0;
    for (int t = 1; t < d.motion.frames(); ++t) {
      const auto at = [&](int tt, int j) { return w.positions[size_t(tt) * kSmplJoints + j]; };
      const int a = at(t, kLAnkle).y() + at(t, kLFoot).y() < at(t, kRAnkle).y() + at(t, kRFoot).y() ? kLAnkle : kRAnkle;
      Eigen::Vector3f step = at(t, a) - at(t - 1, a);
      step.y() = 0;
      sum += step.norm() * d.motion.fps;
    }
    const double mean = sum / (d.motion.frames() - 1);
    std::printf("  %-8s supporting foot slides %.3f m/s on average\n", style_name(st), mean);
    EXPECT_LT(mean, 0.25) << style_name(st);
  }
}

TEST(SynthDance, DeterministicForASeed) {
  const Dance a = dance_for(Style::PopRock, 77, 12), b = dance_for(Style::PopRock, 77, 12);
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_EQ(a.beat_moves, b.beat_moves);
  const Dance c = dance_for(Style::PopRock, 78, 12);
  EXPECT_NE(a.frames, c.frames);
}

TEST(SynthDance, TheBarsChordPicksTheDownbeatMoveInEverySong) {
  // What a model can learn from the music: across songs of a style, a chord root's pitch
  // class always brings the same downbeat move, and more than one move is used.
  for (Style st : kAllStyles) {
    std::map<int, int> move_of_pitch_class;
    std::set<int> used;
    for (uint64_t seed = 1; seed < 6; ++seed) {
      SongPlan plan;
      const Dance d = dance_for(st, seed, 30, &plan);
      for (size_t b = 0; b < plan.beats.size(); b += plan.meter) {
        const int pc = scale_pitch(plan, plan.bar_chords[plan.bar_of_beat(int(b))]) % 12;
        const int m = d.beat_moves[b] < 0 ? -d.beat_moves[b] - 1 : d.beat_moves[b];
        const auto [it, fresh] = move_of_pitch_class.emplace(pc, m);
        EXPECT_EQ(it->second, m) << style_name(st) << " seed " << seed << " pitch class " << pc;
        used.insert(m);
      }
    }
    EXPECT_GT(used.size(), 1u) << style_name(st);
  }
}

TEST(SynthDance, HitsOvershootTheirKeyPose) {
  // In songs whose habit is to hold hits, a held hit passes beyond its key pose and settles
  // back on the next beat. (Holding is a per-song habit, so some songs have none.)
  for (Style st : {Style::House, Style::HipHop}) {
    int songs_with_holds = 0, overshoots = 0;
    for (uint64_t seed = 31; seed < 41; ++seed) {
      SongPlan plan;
      const Dance d = dance_for(st, seed, 30, &plan);
      bool holds = false;
      for (size_t b = 1; b + 1 < plan.beats.size(); ++b) {
        if (d.key_poses[b + 1] != d.key_poses[b] || d.key_poses[b] == d.key_poses[b - 1]) continue;
        holds = true;
        const int f_over = int(std::lround((plan.beats[b] + 0.18 * plan.beat_period()) * 30));
        const int c = 3 * kLShoulder + 2;  // the left arm's elevation
        const float delta = d.key_poses[b][c] - d.key_poses[b - 1][c];
        if (std::abs(delta) < 20) continue;
        overshoots += (d.frames[f_over][c] - d.key_poses[b][c]) * delta > 0;
      }
      songs_with_holds += holds;
    }
    EXPECT_GT(songs_with_holds, 0) << style_name(st);
    EXPECT_GT(overshoots, 0) << style_name(st);
  }
}

}  // namespace
}  // namespace dancenet::synth
