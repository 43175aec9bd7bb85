// Performing a choreography on a song's beats (see perform.hpp).
#include "dancenet/synth/perform.hpp"

#include "dancenet/motion/skeleton.hpp"
#include "dancenet/synth/pose.hpp"
#include "dancenet/synth/style_stance.hpp"

#include <algorithm>
#include <cmath>

namespace dancenet::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBlendBeats = 0.5;

Eigen::Quaternionf about(const Eigen::Vector3f& axis, double deg) {
  return Eigen::Quaternionf(Eigen::AngleAxisf(float(deg * kPi / 180), axis));
}

// q0 · (q0⁻¹ q)^a: the rotation q scaled about q0 by a.
Eigen::Quaternionf scale_about(const Eigen::Quaternionf& q0, const Eigen::Quaternionf& q, float a) {
  Eigen::AngleAxisf d(q0.conjugate() * q);
  if (d.angle() > float(kPi)) d.angle() -= float(2 * kPi);
  d.angle() *= a;
  return (q0 * Eigen::Quaternionf(d)).normalized();
}

// Amplitude scales the upper body only: the pelvis, legs and root travel stay as captured,
// since scaling them would slide the feet that carry the weight.
bool scales(int joint) {
  return joint == kSpine1 || joint == kSpine2 || joint == kSpine3 || joint >= kNeck;
}

// A step's pose at phase u (beats into the move), in the dancer's world: pelvis rotation
// with the step's heading, the others local; root x, z on the floor and lift.
struct StepPose {
  JointRotations rot;
  Eigen::Vector3f root;  // x, lift, z
};

struct Placed {
  const Move* move;
  float amplitude;
  float heading;           // of the move's frame in the world
  Eigen::Vector2f origin;  // world floor position of the move's origin
};

StepPose evaluate(const Placed& p, double u) {
  const Move& m = *p.move;
  const double x = std::clamp(u, 0.0, double(m.beats)) * kSamplesPerBeat;
  const int i0 = std::min(int(x), m.samples() - 2);
  const float w = float(x - i0);
  StepPose out;
  for (int j = 0; j < kMoveJoints; ++j) {
    const Eigen::Quaternionf q = m.rotations[i0][j].slerp(w, m.rotations[i0 + 1][j]);
    out.rot[j] = scales(j) ? scale_about(m.rotations[0][j], q, p.amplitude) : q.normalized();
  }
  out.rot[0] = (Eigen::Quaternionf(Eigen::AngleAxisf(p.heading, Eigen::Vector3f::UnitY())) * out.rot[0]).normalized();
  const Eigen::Vector3f r = (1 - w) * m.root[i0] + w * m.root[i0 + 1];
  const Eigen::Vector2f floor = p.origin + Eigen::Rotation2Df(-p.heading) * Eigen::Vector2f(r.x(), r.z());
  out.root = Eigen::Vector3f(floor.x(), r.y(), floor.y());
  return out;
}

}  // namespace

motion::Motion perform(const Choreography& c, const MoveLibrary& lib, const SongPlan& plan, float fps, SynthRng& rng) {
  const int nb = int(plan.beats.size());
  // The dancer's beats: the song's, shifted by the timing habit and a little per beat.
  std::vector<double> beats(nb);
  for (int b = 0; b < nb; ++b) beats[b] = plan.beats[b] + c.habits.lag_s + c.habits.jitter_s * std::clamp(rng.normal(), -2.5, 2.5);
  for (int b = 1; b < nb; ++b) beats[b] = std::max(beats[b], beats[b - 1] + 0.05);
  const double period = plan.beat_period();
  auto phase_of = [&](double t) {  // song time → beats since beat 0
    if (t < beats[0]) return (t - beats[0]) / period;
    const int b = int(std::upper_bound(beats.begin(), beats.end(), t) - beats.begin()) - 1;
    if (b + 1 >= nb) return b + (t - beats[b]) / period;
    return b + (t - beats[b]) / (beats[b + 1] - beats[b]);
  };

  // Place every step: heading and position carry over from the move before.
  std::vector<Placed> placed;
  float heading = 0;
  Eigen::Vector2f origin(0, 0);
  for (const Step& s : c.steps) {
    const Move& m = lib.moves[s.move];
    placed.push_back({&m, s.amplitude, heading, origin});
    const Eigen::Vector3f end = m.root.back();
    origin += Eigen::Rotation2Df(-heading) * Eigen::Vector2f(end.x(), end.z());
    heading += heading_of(m.rotations.back()[0]);
  }
  // The join offsets: how far each step's first pose is from where the step before ended.
  std::vector<StepPose> join(placed.size());
  for (size_t k = 1; k < placed.size(); ++k) {
    const StepPose a = evaluate(placed[k - 1], placed[k - 1].move->beats), b = evaluate(placed[k], 0);
    for (int j = 0; j < kMoveJoints; ++j) join[k].rot[j] = (a.rot[j] * b.rot[j].conjugate()).normalized();
    join[k].root = a.root - b.root;
  }

  // Slow noise: two sinusoids per joint axis.
  struct Wave { float amp, freq, phase; };
  std::vector<Wave> noise(kMoveJoints * 3 * 2);
  for (Wave& w : noise)
    w = {float(c.habits.noise_deg * rng.uniform(0.3, 1.0)), float(rng.uniform(0.3, 1.5)), float(rng.uniform(0, 2 * kPi))};
  JointRotations carriage;
  carriage.fill(Eigen::Quaternionf::Identity());
  carriage[kSpine3] = about(Eigen::Vector3f::UnitX(), c.habits.lean_deg);
  carriage[kLShoulder] = about(Eigen::Vector3f::UnitZ(), c.habits.shoulder_deg);
  carriage[kRShoulder] = about(Eigen::Vector3f::UnitZ(), -c.habits.shoulder_deg);
  carriage[kHead] = about(Eigen::Vector3f::UnitZ(), c.habits.head_tilt_deg);
  carriage[kLElbow] = about(Eigen::Vector3f::UnitY(), -c.habits.elbow_deg);
  carriage[kRElbow] = about(Eigen::Vector3f::UnitY(), c.habits.elbow_deg);
  for (int side : {0, 1}) {  // the level: knees bent, thighs forward and ankles back by half as much
    carriage[side ? kRHip : kLHip] = about(Eigen::Vector3f::UnitX(), -0.5 * c.habits.knee_deg);
    carriage[side ? kRKnee : kLKnee] = about(Eigen::Vector3f::UnitX(), c.habits.knee_deg);
    carriage[side ? kRAnkle : kLAnkle] = about(Eigen::Vector3f::UnitX(), -0.5 * c.habits.knee_deg);
  }
  const JointRotations& style = style_layer(plan.style);
  for (int j = 0; j < kMoveJoints; ++j) carriage[j] = (style[j] * carriage[j]).normalized();

  const int frames = std::max(1, int(std::floor(plan.duration_s * fps)) + 1);
  motion::Motion out;
  out.skeleton = motion::smpl_skeleton();
  out.fps = fps;
  out.beats = plan.beats;
  out.root_positions.resize(frames);
  out.local_rotations.resize(size_t(frames) * kMoveJoints);
  size_t k = 0;
  for (int f = 0; f < frames; ++f) {
    const double t = f / double(fps), phase = phase_of(t);
    while (k + 1 < c.steps.size() && phase >= c.steps[k + 1].first_beat) ++k;
    const double u = phase - c.steps[k].first_beat;
    StepPose p = evaluate(placed[k], u);
    if (k > 0 && u < kBlendBeats) {
      const double s = std::max(0.0, u) / kBlendBeats, fade = 1 - s * s * (3 - 2 * s);
      for (int j = 0; j < kMoveJoints; ++j)
        p.rot[j] = (Eigen::Quaternionf::Identity().slerp(float(fade), join[k].rot[j]) * p.rot[j]).normalized();
      p.root += float(fade) * join[k].root;
    }
    for (int j = 0; j < kMoveJoints; ++j) {
      Eigen::Vector3f v;
      for (int a = 0; a < 3; ++a) {
        const Wave* w = &noise[(j * 3 + a) * 2];
        v[a] = float((w[0].amp * std::sin(2 * kPi * w[0].freq * t + w[0].phase) +
                      w[1].amp * std::sin(2 * kPi * w[1].freq * t + w[1].phase)) * kPi / 180);
      }
      const Eigen::Quaternionf n(Eigen::AngleAxisf(v.norm(), v.norm() > 0 ? Eigen::Vector3f(v.normalized()) : Eigen::Vector3f::UnitX()));
      p.rot[j] = (p.rot[j] * carriage[j] * n).normalized();
    }
    out.root_positions[f] = Eigen::Vector3f(p.root.x(), floor_height(p.rot) + std::max(0.0f, p.root.y()), p.root.z());
    for (int j = 0; j < kMoveJoints; ++j) out.local_rotations[size_t(f) * kMoveJoints + j] = p.rot[j];
  }
  return out;
}

}  // namespace dancenet::synth
