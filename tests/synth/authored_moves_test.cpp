// Tests of the authored move library (synth/authored_moves.hpp) and of the phrase language it
// is written in (src/synth/authored_phrase.hpp): how many distinct moves per family, that every
// move is finished, within the joint limits at its keys and keeps its arms out of the torso,
// and that each family does what it says (turns turn, jumps fly, steps shift the weight,
// the spline flows through the keys, wrists rotate).
#include "dancenet/synth/authored_moves.hpp"

#include "dancenet/motion/skeleton.hpp"
#include "synth/authored_phrase.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace dancenet::synth {
namespace {

using namespace authored;

constexpr float kPi = 3.14159265358979f;
constexpr int kMainJoints[] = {0, 1, 2, 4, 5, 7, 8, 9, 15, 16, 17, 18, 19, 20, 21};

std::vector<std::array<Eigen::Vector3f, kMoveJoints>> positions(const Move& m) {
  std::vector<std::array<Eigen::Vector3f, kMoveJoints>> out;
  for (int s = 0; s < m.samples(); ++s) out.push_back(move_joint_positions(m, s));
  return out;
}

// Mean speed of the main joints at each sample (central differences; one-sided at the ends).
std::vector<float> joint_speeds(const Move& m) {
  const auto pos = positions(m);
  std::vector<float> v(pos.size());
  for (size_t s = 0; s < pos.size(); ++s) {
    const size_t a = s == 0 ? 0 : s - 1, b = std::min(s + 1, pos.size() - 1);
    float sum = 0;
    for (int j : kMainJoints) sum += (pos[b][j] - pos[a][j]).norm() / float(b - a);
    v[s] = sum / std::size(kMainJoints);
  }
  return v;
}

float angle_between(const Eigen::Quaternionf& a, const Eigen::Quaternionf& b) {
  return 2 * std::acos(std::min(1.0f, std::abs(a.dot(b)))) * 180 / kPi;
}

float distance_to_segment(const Eigen::Vector3f& p, const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  const Eigen::Vector3f ab = b - a;
  const float t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0f, 1.0f);
  return (p - (a + t * ab)).norm();
}

// The pelvis heading per sample, unwrapped (degrees).
std::vector<float> headings(const Move& m) {
  std::vector<float> h;
  for (const JointRotations& r : m.rotations) {
    const Eigen::Vector3f f = r[kPelvis] * Eigen::Vector3f::UnitZ();
    float a = std::atan2(f.x(), f.z()) * 180 / kPi;
    if (!h.empty()) a += 360 * std::round((h.back() - a) / 360);
    h.push_back(a);
  }
  return h;
}

struct Rendered {
  const BaseMove* base;
  Params params;
  Phrase phrase;
  const Move* move;
};

// Every move of the library beside the phrase it was rendered from.
const std::vector<Rendered>& rendered() {
  static const std::vector<Rendered> all = [] {
    std::vector<Rendered> out;
    const auto& moves = authored_moves();
    size_t i = 0;
    for (const Family& f : authored_families())
      for (const BaseMove& b : f.bases)
        for (const Params& p : variant_params(b)) out.push_back({&b, p, build_phrase(b, p), &moves.at(i++)});
    EXPECT_EQ(i, moves.size());
    return out;
  }();
  return all;
}

TEST(AuthoredMoves, HoldsOverTwoHundredBaseMovesInEveryFamily) {
  std::set<std::string> names, bases;
  std::map<MoveFamily, int> base_count, move_count;
  for (const Family& f : authored_families())
    for (const BaseMove& b : f.bases) {
      bases.insert(std::string(move_family_name(f.family)) + "/" + b.name);
      ++base_count[f.family];
    }
  for (const Move& m : authored_moves()) {
    EXPECT_TRUE(names.insert(m.name).second) << "duplicate name " << m.name;
    EXPECT_EQ(m.name.rfind(std::string(move_family_name(m.family)) + "/", 0), 0u) << m.name;
    EXPECT_EQ(m.name.find("mirror"), std::string::npos) << m.name;
    ++move_count[m.family];
  }
  for (const auto& [family, n] : base_count)
    std::printf("authored %-9s %3d base moves, %4d moves\n", move_family_name(family), n, move_count[family]);
  std::printf("authored total     %3zu base moves, %4zu moves\n", bases.size(), authored_moves().size());
  EXPECT_GE(bases.size(), 200u);
  EXPECT_GE(authored_moves().size(), 500u);
  EXPECT_LE(authored_moves().size(), 1500u);
  for (MoveFamily f : {MoveFamily::Step, MoveFamily::Travel, MoveFamily::Turn, MoveFamily::Jump, MoveFamily::Arms,
                       MoveFamily::Isolation})
    EXPECT_GE(base_count[f], 15) << move_family_name(f);
}

TEST(AuthoredMoves, AreFinishedMovesWithStylesAndTempi) {
  for (const Move& m : authored_moves()) {
    Move copy = m;
    EXPECT_NO_THROW(finish_move(copy)) << m.name;
    EXPECT_GT(m.energy, 0) << m.name;
    EXPECT_GT(*std::max_element(m.style_weight.begin(), m.style_weight.end()), 0.29f) << m.name;
    EXPECT_LE(m.min_bpm, m.natural_bpm);
    EXPECT_LE(m.natural_bpm, m.max_bpm);
    EXPECT_GE(m.min_bpm, 60) << m.name;
  }
}

TEST(AuthoredMoves, KeyPosesAsAuthoredAreWithinTheJointLimits) {
  // Each layer's key pose (the stance with that layer's edits) strictly; the sum of the layers
  // at every key within 3 degrees (another layer may be between its keys there, where the
  // spline can overshoot a little; every rendered sample is clamped).
  int keys = 0;
  for (const Rendered& r : rendered()) {
    if (r.params.dir >= 0 || r.params.level != Level::Default || r.params.size != 1) continue;  // variants are clamped
    for (const Layer& l : r.phrase.layers())
      for (const Layer::Key& k : l.keys()) {
        EXPECT_TRUE(within_limits(k.c)) << r.move->name << " at phase " << k.t;
        EXPECT_TRUE(within_limits(r.phrase.channels_at(k.t + l.lag()), 3)) << r.move->name << " at phase " << k.t + l.lag();
        ++keys;
      }
  }
  EXPECT_GT(keys, 1000);
}

TEST(AuthoredMoves, ArmsStayOutsideTheTorso) {
  // The torso as a capsule of radius 0.1 m around the spine from the pelvis to Spine3.
  for (const Move& m : authored_moves()) {
    float closest = 1e9f;
    for (const auto& p : positions(m))
      for (int j : {kLElbow, kRElbow, kLWrist, kRWrist}) closest = std::min(closest, distance_to_segment(p[j], p[kPelvis], p[kSpine3]));
    EXPECT_GT(closest, 0.1f) << m.name;
  }
}

TEST(AuthoredMoves, TurnsTurnAFullCircle) {
  int full = 0, turns = 0;
  for (const Move& m : authored_moves()) {
    const auto h = headings(m);
    EXPECT_NEAR(h.front(), 0, 0.5f) << m.name;
    const float range = *std::max_element(h.begin(), h.end()) - *std::min_element(h.begin(), h.end());
    if (m.family == MoveFamily::Turn) {
      ++turns;
      EXPECT_GT(range, 80) << m.name;
      if (range >= 359) ++full;
    }
  }
  std::printf("turn moves %d, of which %d turn 360 degrees or more\n", turns, full);
  EXPECT_GE(full, 5);
}

TEST(AuthoredMoves, JumpsLeaveTheFloorOthersDoNot) {
  for (const Rendered& r : rendered()) {
    const Move& m = *r.move;
    float top = 0;
    for (const Eigen::Vector3f& p : m.root) top = std::max(top, p.y());
    EXPECT_EQ(m.root.front().y(), 0) << m.name;
    EXPECT_EQ(m.root.back().y(), 0) << m.name;
    if (m.family == MoveFamily::Jump) {
      EXPECT_GT(top, 0.05f) << m.name;
    } else {
      EXPECT_EQ(top, 0) << m.name;
    }
    // Lift only inside the flights.
    for (int s = 0; s < m.samples(); ++s) {
      const float t = float(s) / kSamplesPerBeat;
      bool flying = false;
      for (const auto& [t0, t1] : r.phrase.flights()) flying |= t > t0 && t < t1;
      if (!flying) {
        EXPECT_EQ(m.root[s].y(), 0) << m.name << " sample " << s;
      }
    }
  }
}

TEST(AuthoredMoves, StepsShiftTheWeightFromFootToFoot) {
  // The lower ankle (by more than 1 cm) changes side at least once.
  int steps = 0, shifting = 0;
  for (const Move& m : authored_moves()) {
    if (m.family != MoveFamily::Step) continue;
    ++steps;
    int lower = 0, changes = 0;
    for (const auto& p : positions(m)) {
      const float d = p[kLAnkle].y() - p[kRAnkle].y();
      const int now = d < -0.01f ? 1 : d > 0.01f ? -1 : 0;  // 1: the left ankle is lower
      if (now != 0 && lower != 0 && now != lower) ++changes;
      if (now != 0) lower = now;
    }
    if (changes >= 1) ++shifting;
  }
  std::printf("step moves %d, of which %d shift the weight\n", steps, shifting);
  EXPECT_GE(shifting, 0.85 * steps);
}

TEST(AuthoredMoves, MotionFlowsThroughTheInteriorKeys) {
  int moves = 0, flowing = 0;
  for (const Rendered& r : rendered()) {
    const auto v = joint_speeds(*r.move);
    double mean = 0;
    for (float x : v) mean += x / v.size();
    double at_keys = 0;
    int n = 0;
    for (float t : r.phrase.key_times())
      if (t > 0 && t < r.phrase.beats()) {
        at_keys += v[std::lround(t * kSamplesPerBeat)];
        ++n;
      }
    if (n == 0) continue;
    ++moves;
    if (at_keys / n > 0.3 * mean) ++flowing;
  }
  std::printf("moves with interior keys %d, flowing through them %d\n", moves, flowing);
  EXPECT_GE(flowing, 0.8 * moves);
}

TEST(AuthoredMoves, BodyRarelyComesToAStop) {
  // A stop: a local minimum of the main joints' mean speed below 30 % of the move's mean.
  // Danced at their natural tempi the moves stop 0.37 times a second; keys eased to rest
  // (zero spline tangents) made it 0.91.
  double stops = 0, seconds = 0;
  for (const Move& m : authored_moves()) {
    const auto v = joint_speeds(m);
    double mean = 0;
    for (float x : v) mean += x / v.size();
    for (size_t s = 1; s + 1 < v.size(); ++s) stops += v[s] <= v[s - 1] && v[s] <= v[s + 1] && v[s] < 0.3 * mean;
    seconds += m.beats * 60.0 / m.natural_bpm;
  }
  std::printf("stops per second %.2f\n", stops / seconds);
  EXPECT_LT(stops / seconds, 0.5);
}

TEST(AuthoredMoves, WristsRotateInManyMoves) {
  int rotating = 0;
  for (const Move& m : authored_moves()) {
    float range = 0;
    for (int w : {kLWrist, kRWrist})
      for (const JointRotations& a : m.rotations)
        for (const JointRotations& b : m.rotations) range = std::max(range, angle_between(a[w], b[w]));
    if (range >= 30) ++rotating;
  }
  std::printf("moves whose wrists rotate 30 degrees or more: %d\n", rotating);
  EXPECT_GE(rotating, 20);
}

TEST(AuthoredMoves, VariantsChangeLevelSizeAndSpeed) {
  const BaseMove& base = authored_families().front().bases.front();
  const auto make = [&](Params p) { return render_move(MoveFamily::Step, base, p); };
  const Move normal = make({}), low = make({-1, Level::Low}), big = make({-1, Level::Default, 1.3f}),
             half = make({-1, Level::Default, 1, Speed::Half}), twice = make({-1, Level::Default, 1, Speed::Double});
  EXPECT_LT(floor_height(low.rotations[0]), floor_height(normal.rotations[0]) - 0.02f);
  EXPECT_GT(big.energy, 1.15f * normal.energy);
  EXPECT_EQ(half.beats, 2 * normal.beats);
  EXPECT_LT(half.energy, 0.7f * normal.energy);
  EXPECT_EQ(twice.beats, normal.beats);
  EXPECT_GT(twice.energy, 1.5f * normal.energy);
}

// ---- the phrase language ----------------------------------------------------------------

TEST(AuthoredPhrase, SplinePassesThroughKeysWithoutStopping) {
  Phrase p(2, {});
  p.layer().key(0).key(1, [](Pose& q) { q.arm(L, 0, 0, 0, 12); }).key(2, [](Pose& q) { q.arm(L, 60, 0, 0, 12); });
  const int elev = 3 * kLShoulder + 2;
  EXPECT_NEAR(p.channels_at(0)[elev], -72, 1e-4);
  EXPECT_NEAR(p.channels_at(1)[elev], 0, 1e-4);
  EXPECT_NEAR(p.channels_at(2)[elev], 60, 1e-4);
  // Catmull-Rom: the slope at the middle key is the neighbours' chord, 66 degrees per beat.
  const float slope = (p.channels_at(1.01f)[elev] - p.channels_at(0.99f)[elev]) / 0.02f;
  EXPECT_NEAR(slope, 66, 1);
}

TEST(AuthoredPhrase, ClosedLayersCycleAndLagWrapsAround) {
  Phrase p(2, {});
  p.layer(0.5f).key(0).key(1, [](Pose& q) { q.head(30, 0, 0); }).close();
  const int nod = 3 * kHead;
  EXPECT_NEAR(p.channels_at(1.5f)[nod], 0.6f * 30, 1e-4);  // the key at 1, half a beat late
  EXPECT_NEAR(p.channels_at(0)[nod], p.channels_at(2)[nod], 1e-4);
  // Smooth across the wrap: the slope just after 0 matches the slope just before 2.
  const float a = p.channels_at(0.01f)[nod] - p.channels_at(0)[nod], b = p.channels_at(2)[nod] - p.channels_at(1.99f)[nod];
  EXPECT_NEAR(a, b, 0.05f);
  EXPECT_GT(std::abs(a), 0.05f);
}

TEST(AuthoredPhrase, PlacedFeetLandWhereTheyArePut) {
  // A step to the left with the body travelling over it and turned: the ankle of the placed
  // foot is at its rest place plus the step, the lifted foot is lifted.
  Phrase p(1, {});
  p.layer().key(0).key(1, [](Pose& q) { q.level(25).root(0.15f, 0.05f).heading(30).hips(4, 10, 3).foot(L, 0.2f, 0.08f).lift(R, 0.1f); });
  const PoseChannels c = p.channels_at(1);
  Move m;
  m.name = "test";
  m.rotations.resize(m.samples());
  m.root.assign(m.samples(), Eigen::Vector3f::Zero());
  for (int j = 0; j < kMoveJoints; ++j) m.rotations[0][j] = joint_rotation(c, j);
  m.rotations[0][kPelvis] = Eigen::Quaternionf(Eigen::AngleAxisf(30 * kPi / 180, Eigen::Vector3f::UnitY())) * m.rotations[0][kPelvis];
  m.rotations[1] = m.rotations[0];
  const auto pos = move_joint_positions(m, 0);
  const auto& off = motion::smpl_skeleton().offsets;
  const Eigen::Vector3f rest = off[kLHip] + off[kLKnee] + off[kLAnkle];
  const Eigen::Vector2f want(rest.x() + 0.2f - 0.15f, rest.z() + 0.08f - 0.05f);  // relative to the pelvis
  EXPECT_NEAR(pos[kLAnkle].x() - pos[kPelvis].x(), want.x(), 0.005f);
  EXPECT_NEAR(pos[kLAnkle].z() - pos[kPelvis].z(), want.y(), 0.005f);
  EXPECT_NEAR(pos[kRAnkle].y() - pos[kLAnkle].y(), 0.1f, 0.005f);
}

}  // namespace
}  // namespace dancenet::synth
