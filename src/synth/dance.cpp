// The synthetic dance: the per-style grammar that picks key poses on beats, the Hermite
// in-betweens with anticipation and overshoot, bounce and jumps, and the floor contact.
#include "dancenet/synth/dance.hpp"

#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace dancenet::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity = 9.81;

// How a style dances besides its vocabulary.
struct Grammar {
  float bounce_deg;      // knee bend added on every beat (down on the beat)
  float nod_deg;         // head nod added on every beat
  double jump_prob;      // chance that a jump move is danced with a jump (high-energy sections)
  double hold_prob;      // chance that a song holds its hits for a beat (overshoot and settle)
  double alternate_prob; // chance that a song answers a move with its mirror image (left, right)
};

const Grammar& grammar(Style style) {
  static const Grammar g[kStyleCount] = {
      {14, 6, 0.35, 0.5, 0.5},   // house: bouncy, jumps
      {12, 10, 0.0, 0.6, 0.5},   // hip-hop: low bounce, head nods, hits and holds
      {8, 12, 0.5, 0.5, 0.4},    // pop/rock: head banging, jumps
      {0, 0, 0.0, 0.0, 0.3},     // waltz: rise and fall is in the poses
      {6, 0, 0.0, 0.4, 0.6},     // latin: small bounce, hips alternate
      {0, 0, 0.0, 0.3, 0.3},     // ballad: no bounce
  };
  return g[static_cast<int>(style)];
}

struct BeatMove {
  int move = 0;
  bool mirrored = false;
  bool hold = false;  // keep the previous beat's pose (settling a hit)
};

// Picks the move of every beat. The dance follows the music the way a choreographer's
// does, so a model can learn it from the music: the bar's chord (its pitch class, audible
// in the bass and the chroma) picks the downbeat's move and the weak beats' moves from the
// style's vocabulary; odd bars of a section dance the mirror image (A, mirror(A), ...).
// Each song also has two habits drawn once, so they are consistent within the song:
// holding a hit for a beat, and answering a move with its mirror image on the next beat.
// Repeated sections therefore repeat their dance, and the same chord in two songs of a
// style brings the same move.
class Choreographer {
 public:
  Choreographer(const SongPlan& plan, SynthRng& rng)
      : plan_(plan), moves_(style_moves(plan.style)), g_(grammar(plan.style)) {
    for (int i = 1; i < int(moves_.size()); ++i) (moves_[i].strong ? strong_ : weak_).push_back(i);
    holds_ = rng.chance(g_.hold_prob);
    alternates_ = rng.chance(g_.alternate_prob);
  }

  std::vector<BeatMove> run() const {
    std::vector<BeatMove> out(plan_.beats.size());
    for (int b = 0; b < int(out.size()); ++b) {
      const int bar = plan_.bar_of_beat(b), i = plan_.beat_in_bar(b);
      const int pc = chord_pitch_class(bar);
      const bool mirrored = (bar - plan_.section_of_bar(bar).first_bar) % 2 == 1;
      const BeatMove* prev = b > 0 ? &out[b - 1] : nullptr;
      BeatMove& m = out[b];
      if (i == 0) {
        m = {strong_[pc % strong_.size()], mirrored, false};
      } else if (prev && holds_ && moves_[prev->move].hit && !prev->hold) {
        m = {prev->move, prev->mirrored, true};
        continue;
      } else if (prev && alternates_ && !prev->hold && i % 2 == 1 && !symmetric(prev->move)) {
        m = {prev->move, !prev->mirrored, false};
      } else {
        m = {weak_[(pc + i) % weak_.size()], mirrored != (i % 2 == 1), false};
      }
      // Every beat but a deliberate hold changes the pose, so the dance moves into each beat.
      const auto& pool = i == 0 ? strong_ : weak_;
      for (size_t k = 1; prev && same_pose(m, *prev) && k < pool.size(); ++k)
        m.move = pool[(std::find(pool.begin(), pool.end(), m.move) - pool.begin() + 1) % pool.size()];
    }
    return out;
  }

 private:
  int chord_pitch_class(int bar) const {
    const int degree = bar < plan_.bars() ? plan_.bar_chords[bar] : 0;
    return ((scale_pitch(plan_, degree) % 12) + 12) % 12;
  }
  // Same pose as `prev` (a symmetric move looks the same mirrored)?
  bool same_pose(const BeatMove& a, const BeatMove& prev) const {
    return a.move == prev.move && (a.mirrored == prev.mirrored || symmetric(a.move));
  }
  bool symmetric(int move) const {
    const PoseChannels& p = moves_[move].pose;
    const PoseChannels m = mirror_pose(p);
    for (int c = 0; c < kPoseChannels; ++c)
      if (std::abs(p[c] - m[c]) > 0.5f) return false;
    return true;
  }

  const SongPlan& plan_;
  const std::vector<DanceMove>& moves_;
  const Grammar& g_;
  std::vector<int> strong_, weak_;
  bool holds_ = false, alternates_ = false;
};

// A key of the channel curves: time, value and slope (per second) of every channel.
struct Key {
  double t;
  PoseChannels value;
  PoseChannels slope;
};

PoseChannels lerp_pose(const PoseChannels& a, const PoseChannels& b, float w) {
  PoseChannels out;
  for (int c = 0; c < kPoseChannels; ++c) out[c] = a[c] + w * (b[c] - a[c]);
  return out;
}

PoseChannels zero_pose() {
  PoseChannels z;
  z.fill(0.0f);
  return z;
}

// Cubic Hermite between two keys at time t (t0 <= t <= t1).
PoseChannels hermite(const Key& a, const Key& b, double t) {
  const double h = b.t - a.t, u = std::clamp((t - a.t) / h, 0.0, 1.0), u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  PoseChannels out;
  for (int c = 0; c < kPoseChannels; ++c)
    out[c] = float(h00 * a.value[c] + h10 * h * a.slope[c] + h01 * b.value[c] + h11 * h * b.slope[c]);
  return out;
}

// Adds a knee bend of `deg` with the hips and ankles balancing it (feet stay level).
void add_knee_bend(PoseChannels& p, float deg) {
  for (int side : {0, 1}) {
    const int hip = side ? kRHip : kLHip, knee = side ? kRKnee : kLKnee, ankle = side ? kRAnkle : kLAnkle;
    p[3 * hip] -= 0.5f * deg;
    p[3 * knee] += deg;
    p[3 * ankle] -= 0.5f * deg;
  }
}

}  // namespace

namespace {

// The lowest sole point of a pose: its world position, which foot (0 left, 1 right) and
// the middle of that foot's sole (heel and toe), the point kept still while it bears weight.
struct Contact {
  Eigen::Vector3f point;
  int foot;
  Eigen::Vector3f middle;
};

Contact lowest_contact(const motion::Skeleton& skel, const Eigen::Vector3f& root, const PoseChannels& pose) {
  Eigen::Quaternionf local[kSmplJoints], rot[kSmplJoints];
  Eigen::Vector3f pos[kSmplJoints];
  for (int j = 0; j < kSmplJoints; ++j) local[j] = joint_rotation(pose, j);
  motion::forward_kinematics_frame(skel, root, local, pos, rot);
  // Sole points: the heel 7.5 cm below and 3 cm behind the ankle joint, the toe tip 1.5 cm
  // below and 4 cm ahead of the foot joint; at rest both lie 0.97 m below the pelvis.
  const Eigen::Vector3f heel(0, -0.075f, -0.03f), toe(0, -0.015f, 0.04f);
  Contact c{Eigen::Vector3f(0, 1e9f, 0), 0, Eigen::Vector3f::Zero()};
  for (int side : {0, 1}) {
    const int a = side ? kRAnkle : kLAnkle, f = side ? kRFoot : kLFoot;
    const Eigen::Vector3f h = pos[a] + rot[a] * heel, t = pos[f] + rot[f] * toe;
    for (const Eigen::Vector3f& p : {h, t})
      if (p.y() < c.point.y()) c = {p, side, 0.5f * (h + t)};
  }
  return c;
}

}  // namespace

float lowest_foot_point(const motion::Skeleton& skel, const Eigen::Vector3f& root, const PoseChannels& pose) {
  return lowest_contact(skel, root, pose).point.y();
}

Dance synthesise_dance(const SongPlan& plan, SynthRng& rng, float fps) {
  const auto& moves = style_moves(plan.style);
  const Grammar& g = grammar(plan.style);
  const std::vector<BeatMove> seq = Choreographer(plan, rng).run();
  const int nb = int(plan.beats.size());
  const double T = plan.beat_period();
  const PoseChannels& stance = moves[0].pose;

  Dance d;
  // Key poses: the move scaled between the stance and its full extent by the section's
  // energy (and a little per-beat variety), mirrored when the grammar says so.
  d.key_poses.resize(nb);
  d.beat_moves.resize(nb);
  for (int b = 0; b < nb; ++b) {
    const BeatMove& m = seq[b];
    d.beat_moves[b] = m.mirrored ? -(m.move + 1) : m.move;
    if (m.hold && b > 0) {
      d.key_poses[b] = d.key_poses[b - 1];
      continue;
    }
    const double energy = plan.section_of_bar(plan.bar_of_beat(b)).energy;
    const float amount = float((0.55 + 0.45 * energy) * rng.uniform(0.9, 1.1));
    PoseChannels p = lerp_pose(stance, moves[m.move].pose, amount);
    if (m.mirrored) p = mirror_pose(p);
    clamp_to_limits(p);
    d.key_poses[b] = p;
  }

  // Curve keys: ease in and out of every key pose (zero slope), except hits that are held:
  // they arrive with 1.5 times the mean speed, overshoot while braking evenly for at most
  // 45 ms (about 7% of the move at 120 BPM) and settle back during the held beat.
  std::vector<Key> keys{{0.0, stance, zero_pose()}};
  for (int b = 0; b < nb; ++b) {
    const PoseChannels& prev = keys.back().value;
    const bool hit = b + 1 < nb && seq[b + 1].hold && !seq[b].hold;
    if (!hit) {
      keys.push_back({plan.beats[b], d.key_poses[b], zero_pose()});
      continue;
    }
    PoseChannels slope, over;
    const double dt = plan.beats[b] - keys.back().t, brake = std::min(0.1 * dt, 0.045);
    for (int c = 0; c < kPoseChannels; ++c) {
      const double v = 1.5 * (d.key_poses[b][c] - prev[c]) / dt;
      slope[c] = float(v);
      over[c] = float(d.key_poses[b][c] + 0.5 * v * brake);
    }
    keys.push_back({plan.beats[b], d.key_poses[b], slope});
    keys.push_back({plan.beats[b] + brake, over, zero_pose()});
  }
  keys.push_back({std::max(plan.duration_s, keys.back().t + 1e-3), keys.back().value, zero_pose()});

  // Jumps: ballistic flights from the off-beat "and" to the beat of a jump move in a
  // high-energy section (at most 0.3 s in the air: 11 cm high).
  std::vector<std::pair<double, double>> flights;
  const double air = std::min(0.3, 0.5 * T);
  for (int b = 1; b < nb; ++b) {
    if (!moves[seq[b].move].jump || seq[b].hold) continue;
    if (plan.section_of_bar(plan.bar_of_beat(b)).energy < 0.9 || !rng.chance(g.jump_prob)) continue;
    flights.emplace_back(plan.beats[b] - air, plan.beats[b]);
  }

  const auto& skel = motion::smpl_skeleton();
  const int frames = std::max(1, int(std::floor(plan.duration_s * fps)) + 1);
  d.frames.resize(frames);
  d.motion.skeleton = skel;
  d.motion.fps = fps;
  d.motion.beats = plan.beats;
  d.motion.root_positions.resize(frames);
  d.motion.local_rotations.resize(size_t(frames) * kSmplJoints);
  size_t seg = 0, beat = 0, flight = 0;
  Eigen::Vector2f slip(0, 0), planted(0, 0);  // foot-planting correction of the root (x, z)
  int support = -1;
  for (int f = 0; f < frames; ++f) {
    const double t = f / double(fps);
    while (seg + 2 < keys.size() && keys[seg + 1].t <= t) ++seg;
    PoseChannels p = hermite(keys[seg], keys[seg + 1], t);

    while (beat + 1 < plan.beats.size() && plan.beats[beat + 1] <= t) ++beat;
    const double energy = nb ? plan.section_of_bar(plan.bar_of_beat(int(beat))).energy : 0.5;
    // Bounce: down on one beat, up on the next, easing in and out of each, so its still
    // moments are the beats themselves and its fastest ones fall between them.
    const double beats_in = nb ? double(beat) + (t - plan.beats[beat]) / T : 0.0;
    const float down = float(0.5 + 0.5 * std::cos(kPi * std::max(0.0, beats_in))) * float(0.5 + 0.5 * energy);
    add_knee_bend(p, g.bounce_deg * down);
    p[3 * kHead] += g.nod_deg * down;
    // Anticipation: before a strong move, a knee dip and a lean against the coming torso motion.
    const int next = nb && t >= plan.beats[beat] ? int(beat) + 1 : int(beat);
    if (next < nb && next > 0 && moves[seq[next].move].strong && !seq[next].hold && t >= plan.beats[next - 1]) {
      const double u = (t - plan.beats[next - 1]) / (plan.beats[next] - plan.beats[next - 1]);
      const float w = float(std::pow(std::sin(kPi * u), 2)) * float(0.5 + 0.5 * energy);
      add_knee_bend(p, 10.0f * w);
      for (int s : {kSpine1, kSpine2, kSpine3})
        p[3 * s] -= 0.3f * w * (d.key_poses[next][3 * s] - d.key_poses[next - 1][3 * s]);
    }
    // In the air: tuck the knees a little.
    double lift = 0;
    while (flight < flights.size() && flights[flight].second < t) ++flight;
    if (flight < flights.size() && t > flights[flight].first) {
      const double a = t - flights[flight].first, b = flights[flight].second - t;
      lift = 0.5 * kGravity * a * b;
      add_knee_bend(p, float(25.0 * std::sin(kPi * a / (a + b))));
    }
    clamp_to_limits(p);
    d.frames[f] = p;

    // Root: the keyed horizontal offset plus a correction that keeps the supporting foot
    // planted (the body moves over the foot, not the foot under the body); the correction
    // leaks back to zero with a 0.75 s time constant so the dancer stays near home. Height:
    // the lowest sole point touches the floor (plus the flight of a jump).
    slip *= float(1.0 - 1.0 / (0.75 * fps));
    Eigen::Vector3f root(p[kRootX] + slip.x(), 0.0f, p[kRootZ] + slip.y());
    const Contact c = lowest_contact(skel, root, p);
    if (lift == 0 && f > 0 && c.foot == support) {
      const Eigen::Vector2f shift = planted - Eigen::Vector2f(c.middle.x(), c.middle.z());
      // At most 20 cm of correction: beyond that the foot slides rather than the dancer wander.
      const Eigen::Vector2f next_slip = (slip + shift).norm() > 0.2f ? Eigen::Vector2f((slip + shift).normalized() * 0.2f) : Eigen::Vector2f(slip + shift);
      root.x() += next_slip.x() - slip.x();
      root.z() += next_slip.y() - slip.y();
      slip = next_slip;
    } else {
      planted = Eigen::Vector2f(c.middle.x(), c.middle.z());
      support = c.foot;
    }
    root.y() = -c.point.y() + float(lift);
    d.motion.root_positions[f] = root;
    for (int j = 0; j < kSmplJoints; ++j) d.motion.local_rotations[size_t(f) * kSmplJoints + j] = joint_rotation(p, j);
  }
  return d;
}

}  // namespace dancenet::synth
