// The synthetic dance: the per-style grammar that picks key poses on beats, the Hermite
// in-betweens with anticipation and overshoot, bounce and jumps, and the floor contact.
#include "dancenet/data/synth_dance.hpp"

#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace dancenet::data {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity = 9.81;

// How a style dances besides its vocabulary.
struct Grammar {
  float bounce_deg;      // knee bend added on every beat (down on the beat)
  float nod_deg;         // head nod added on every beat
  double jump_prob;      // chance that a jump move is danced with a jump (high-energy sections)
  double hold_prob;      // chance that a hit is followed by a held beat (overshoot and settle)
  double alternate_prob; // chance that a weak beat mirrors the previous move (left, right, ...)
  double two_bar_prob;   // chance that a section's phrases are two bars long instead of one
};

const Grammar& grammar(Style style) {
  static const Grammar g[kStyleCount] = {
      {14, 6, 0.35, 0.5, 0.5, 0.5},   // house: bouncy, jumps
      {12, 10, 0.0, 0.6, 0.5, 0.4},   // hip-hop: low bounce, head nods, hits and holds
      {8, 12, 0.5, 0.5, 0.4, 0.5},    // pop/rock: head banging, jumps
      {0, 0, 0.0, 0.0, 0.3, 1.0},     // waltz: rise and fall is in the poses; six-beat phrases
      {6, 0, 0.0, 0.4, 0.6, 0.5},     // latin: small bounce, hips alternate
      {0, 0, 0.0, 0.3, 0.3, 0.6},     // ballad: no bounce
  };
  return g[static_cast<int>(style)];
}

struct BeatMove {
  int move = 0;
  bool mirrored = false;
  bool hold = false;  // keep the previous beat's pose (settling a hit)
};

class Choreographer {
 public:
  Choreographer(const SongPlan& plan, SynthRng& rng)
      : plan_(plan), rng_(rng), moves_(style_moves(plan.style)), g_(grammar(plan.style)) {
    for (int i = 1; i < int(moves_.size()); ++i) (moves_[i].strong ? strong_ : weak_).push_back(i);
  }

  // One move per beat. Each section name has its own pair of phrases (A, B), danced as
  // A, mirror(A), A, B, ... so repeated sections repeat their dance.
  std::vector<BeatMove> run() {
    std::vector<BeatMove> out(plan_.beats.size());
    std::map<std::string, std::pair<int, std::vector<std::vector<BeatMove>>>> phrases;
    for (const Section& s : plan_.sections) {
      auto it = phrases.find(s.name);
      if (it == phrases.end()) {
        const int len = plan_.meter * (rng_.chance(g_.two_bar_prob) ? 2 : 1);
        it = phrases.emplace(s.name, std::make_pair(len, std::vector<std::vector<BeatMove>>{phrase(len), {}})).first;
        it->second.second[1] = phrase(len);
      }
      const int len = it->second.first;
      const auto& ab = it->second.second;
      const int first = s.first_bar * plan_.meter, last = std::min<int>(out.size(), (s.first_bar + s.bars) * plan_.meter);
      for (int b = first; b < last; ++b) {
        const int p = (b - first) / len, i = (b - first) % len;
        BeatMove m = ab[p % 4 == 3 ? 1 : 0][i];
        if (p % 4 == 1) m.mirrored = !m.mirrored;
        out[b] = m;
      }
    }
    return out;
  }

 private:
  std::vector<BeatMove> phrase(int len) {
    std::vector<BeatMove> p(len);
    for (int i = 0; i < len; ++i) {
      const BeatMove* prev = i > 0 ? &p[i - 1] : nullptr;
      if (i % plan_.meter == 0) {
        p[i] = {strong_[rng_.below(int(strong_.size()))], rng_.chance(0.5), false};
      } else if (prev && moves_[prev->move].hit && !prev->hold && rng_.chance(g_.hold_prob)) {
        p[i] = {prev->move, prev->mirrored, true};
      } else if (prev && !prev->hold && rng_.chance(g_.alternate_prob)) {
        p[i] = {prev->move, !prev->mirrored, false};
      } else {
        p[i] = {weak_[rng_.below(int(weak_.size()))], rng_.chance(0.5), false};
      }
    }
    return p;
  }

  const SongPlan& plan_;
  SynthRng& rng_;
  const std::vector<DanceMove>& moves_;
  const Grammar& g_;
  std::vector<int> strong_, weak_;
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

float lowest_foot_point(const motion::Skeleton& skel, const Eigen::Vector3f& root, const PoseChannels& pose) {
  Eigen::Quaternionf local[kSmplJoints], rot[kSmplJoints];
  Eigen::Vector3f pos[kSmplJoints];
  for (int j = 0; j < kSmplJoints; ++j) local[j] = joint_rotation(pose, j);
  motion::forward_kinematics_frame(skel, root, local, pos, rot);
  // Sole points: the heel 7.5 cm below and 3 cm behind the ankle joint, the toe tip 1.5 cm
  // below and 4 cm ahead of the foot joint; at rest both lie 0.97 m below the pelvis.
  const Eigen::Vector3f heel(0, -0.075f, -0.03f), toe(0, -0.015f, 0.04f);
  float low = 1e9f;
  for (int a : {kLAnkle, kRAnkle}) low = std::min(low, (pos[a] + rot[a] * heel).y());
  for (int f : {kLFoot, kRFoot}) low = std::min(low, (pos[f] + rot[f] * toe).y());
  return low;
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
  // they arrive with speed, overshoot by 12% and settle back during the held beat.
  std::vector<Key> keys{{0.0, stance, zero_pose()}};
  for (int b = 0; b < nb; ++b) {
    const PoseChannels& prev = keys.back().value;
    const bool hit = b + 1 < nb && seq[b + 1].hold && !seq[b].hold;
    if (!hit) {
      keys.push_back({plan.beats[b], d.key_poses[b], zero_pose()});
      continue;
    }
    PoseChannels slope, over;
    const double dt = plan.beats[b] - keys.back().t;
    for (int c = 0; c < kPoseChannels; ++c) {
      const float delta = d.key_poses[b][c] - prev[c];
      slope[c] = float(delta / dt);
      over[c] = d.key_poses[b][c] + 0.12f * delta;
    }
    keys.push_back({plan.beats[b], d.key_poses[b], slope});
    keys.push_back({plan.beats[b] + 0.18 * dt, over, zero_pose()});
  }
  keys.push_back({std::max(plan.duration_s, keys.back().t + 1e-3), keys.back().value, zero_pose()});

  // Jumps: ballistic flights landing on the beat of a jump move in a high-energy section.
  std::vector<std::pair<double, double>> flights;
  const double air = std::min(0.32, 0.6 * T);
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
  for (int f = 0; f < frames; ++f) {
    const double t = f / double(fps);
    while (seg + 2 < keys.size() && keys[seg + 1].t <= t) ++seg;
    PoseChannels p = hermite(keys[seg], keys[seg + 1], t);

    while (beat + 1 < plan.beats.size() && plan.beats[beat + 1] <= t) ++beat;
    const double energy = nb ? plan.section_of_bar(plan.bar_of_beat(int(beat))).energy : 0.5;
    // Bounce: down on every beat (phase measured from the nearest beat before t).
    const double phase = nb ? (t - plan.beats[beat]) / T : 0.0;
    const float down = float(0.5 + 0.5 * std::cos(2 * kPi * phase)) * float(0.5 + 0.5 * energy);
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

    // Root: the keyed horizontal offset; height so the lowest sole point touches the floor.
    Eigen::Vector3f root(p[kRootX], 0.0f, p[kRootZ]);
    root.y() = -lowest_foot_point(skel, root, p) + float(lift);
    d.motion.root_positions[f] = root;
    for (int j = 0; j < kSmplJoints; ++j) d.motion.local_rotations[size_t(f) * kSmplJoints + j] = joint_rotation(p, j);
  }
  return d;
}

}  // namespace dancenet::data
