// The authoring language of the authored moves: the Pose builder with foot placement, layers
// of keys, and their cardinal-spline interpolation (see authored_phrase.hpp).
#include "authored_phrase.hpp"

#include "dancenet/motion/skeleton.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dancenet::synth::authored {
namespace {

constexpr float kDeg = 3.14159265358979f / 180.0f;
constexpr int kHeadingChannel = kPoseChannels;  // a layer's channels: the pose's, then heading

Eigen::Quaternionf about(const Eigen::Vector3f& axis, float degrees) {
  return Eigen::Quaternionf(Eigen::AngleAxisf(degrees * kDeg, axis));
}

// Level offsets of the Low and High variants (extra knee bend, degrees).
float level_offset(Level level) {
  return level == Level::Low ? 18.0f : level == Level::High ? -12.0f : 0.0f;
}

float key_value(const Layer::Key& k, int ch) { return ch == kHeadingChannel ? k.heading : k.c[ch]; }

// A layer's channel is cyclic when the layer spans the whole phrase and ends where it began:
// its spline then wraps around (a lagging cyclic layer reads its start from its end).
bool is_cyclic(const Layer& layer, int ch, float beats) {
  const auto& k = layer.keys();
  return k.size() >= 3 && k.front().t == 0 && k.back().t == beats &&
         std::abs(key_value(k.front(), ch) - key_value(k.back(), ch)) < 1e-4f;
}

// Tangent (value per beat) of channel `ch` at key i of a cardinal spline: the neighbours'
// chord scaled by (1 − tension) inside; at the ends of a cyclic channel the wrapped chord, at
// open ends the "natural" end (zero curvature), which keeps a steady walk going at full speed.
float tangent(const Layer& layer, int ch, int i, bool cyclic) {
  const auto& k = layer.keys();
  const int n = int(k.size());
  const float c = 1.0f - layer.tension_value();
  auto p = [&](int j) { return key_value(k[j], ch); };
  if (n == 2) return (p(1) - p(0)) / (k[1].t - k[0].t);
  if (i > 0 && i < n - 1) return c * (p(i + 1) - p(i - 1)) / (k[i + 1].t - k[i - 1].t);
  if (cyclic) return c * (p(1) - p(n - 2)) / ((k[1].t - k[0].t) + (k[n - 1].t - k[n - 2].t));
  if (i == 0) return 0.5f * (3 * (p(1) - p(0)) / (k[1].t - k[0].t) - tangent(layer, ch, 1, false));
  return 0.5f * (3 * (p(n - 1) - p(n - 2)) / (k[n - 1].t - k[n - 2].t) - tangent(layer, ch, n - 2, false));
}

// Channel `ch` of a layer at phrase phase t: the layer's phase is t − lag, wrapped for a cyclic
// channel, else held before the first and after the last key.
float sample(const Layer& layer, int ch, float t, float beats) {
  const auto& k = layer.keys();
  if (k.size() == 1) return key_value(k[0], ch);
  const bool cyclic = is_cyclic(layer, ch, beats);
  float u = t - layer.lag();
  if (cyclic) {
    u = std::fmod(u, beats);
    if (u < 0) u += beats;
  }
  u = std::clamp(u, k.front().t, k.back().t);
  int i = 0;
  while (i + 2 < int(k.size()) && u >= k[i + 1].t) ++i;
  const float h = k[i + 1].t - k[i].t, s = (u - k[i].t) / h;
  const float s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * key_value(k[i], ch) + (s3 - 2 * s2 + s) * h * tangent(layer, ch, i, cyclic) +
         (-2 * s3 + 3 * s2) * key_value(k[i + 1], ch) + (s3 - s2) * h * tangent(layer, ch, i + 1, cyclic);
}

}  // namespace

// ---- Pose ---------------------------------------------------------------------------

std::vector<int> Pose::joints(Side s, int left) {
  if (s == Side::Left) return {left};
  if (s == Side::Right) return {mirror_joint(left)};
  return {left, mirror_joint(left)};
}

void Pose::set(int j, float x, float y, float z) {
  c_[3 * j] = x;
  c_[3 * j + 1] = y;
  c_[3 * j + 2] = z;
}

Pose& Pose::arm(Side s, float elev, float fwd, float twist, float elbow) {
  for (int sh : joints(s, kLShoulder)) set(sh, twist, -fwd, elev);
  for (int el : joints(s, kLElbow)) set(el, 0, -elbow, 0);
  return *this;
}

Pose& Pose::leg(Side s, float flex, float abd, float turn, float knee, float toe) {
  knee += level_offset_;
  flex += 0.5f * level_offset_;
  for (int h : joints(s, kLHip)) set(h, -flex, turn, abd);
  for (int k : joints(s, kLKnee)) set(k, knee, 0, 0);
  for (int a : joints(s, kLAnkle)) set(a, flex - knee + toe, 0, -0.8f * abd);
  if (s != Side::Right) feet_[0].placed = false;
  if (s != Side::Left) feet_[1].placed = false;
  return *this;
}

Pose& Pose::torso(float bend, float turn, float side) {
  const float share[3] = {0.3f, 0.35f, 0.35f};
  const int spine[3] = {kSpine1, kSpine2, kSpine3};
  for (int i = 0; i < 3; ++i) set(spine[i], bend * share[i], turn * share[i], side * share[i]);
  return *this;
}

Pose& Pose::head(float nod, float turn, float tilt) {
  set(kNeck, 0.4f * nod, 0.4f * turn, 0.4f * tilt);
  set(kHead, 0.6f * nod, 0.6f * turn, 0.6f * tilt);
  return *this;
}

Pose& Pose::neck(float nod, float turn, float tilt) {
  set(kNeck, nod, turn, tilt);
  return *this;
}

Pose& Pose::hips(float sway_deg, float turn, float tilt) {
  c_[3 * kPelvis] = tilt;
  c_[3 * kPelvis + 1] = turn;
  return sway(sway_deg);
}

Pose& Pose::sway(float degrees) {
  // The spine takes back the change of roll, so repeated keys do not accumulate it.
  const float change = degrees - c_[3 * kPelvis + 2];
  c_[3 * kPelvis + 2] = degrees;
  c_[3 * kSpine1 + 2] -= 0.6f * change;
  c_[3 * kSpine2 + 2] -= 0.4f * change;
  return *this;
}

Pose& Pose::collar(Side s, float up, float fwd) {
  for (int c : joints(s, kLCollar)) set(c, 0, -fwd, up);
  return *this;
}

Pose& Pose::wrist(Side s, float flex, float dev, float roll) {
  for (int w : joints(s, kLWrist)) set(w, -roll, -dev, -flex);
  return *this;
}

Pose& Pose::hand(Side s, float curl) {
  for (int h : joints(s, kLHand)) set(h, 0, 0, -curl);
  return *this;
}

Pose& Pose::root(float left_m, float forward_m) {
  c_[kRootX] = left_m;
  c_[kRootZ] = forward_m;
  return *this;
}

Pose& Pose::heading(float degrees) {
  heading_ = degrees;
  return *this;
}

Pose& Pose::level(float knee_deg) {
  knee_ = knee_deg;
  return *this;
}

Pose& Pose::foot(Side s, float x, float z, float lift, float toe, float turnout) {
  for (int side : {0, 1}) {
    if ((side == 0 && s == Side::Right) || (side == 1 && s == Side::Left)) continue;
    feet_[side] = {true, x, z, lift, toe, turnout};
  }
  return *this;
}

Pose& Pose::lift(Side s, float lift_m, float toe) {
  for (int side : {0, 1}) {
    if ((side == 0 && s == Side::Right) || (side == 1 && s == Side::Left)) continue;
    feet_[side].lift = lift_m;
    feet_[side].toe = toe;
  }
  return *this;
}

Eigen::Vector2f Pose::foot_at(Side s) const {
  const Foot& f = feet_[s == Side::Right ? 1 : 0];
  return f.placed ? Eigen::Vector2f(f.x, f.z) : Eigen::Vector2f::Zero();
}

void Pose::solve_feet() {
  solve_leg(0);
  solve_leg(1);
}

void Pose::solve_leg(int side) {
  const Foot& f = feet_[side];
  if (!f.placed) return;
  const auto& off = motion::smpl_skeleton().offsets;
  const int hip = side ? kRHip : kLHip, knee = side ? kRKnee : kLKnee, ankle = side ? kRAnkle : kLAnkle;
  const float sign = side ? -1.0f : 1.0f;  // anatomical y and z of a right joint are mirrored
  const float l1 = off[knee].norm(), l2 = off[ankle].norm();
  const Eigen::Vector3f home = off[hip] + off[knee] + off[ankle];  // rest ankle, from the pelvis
  // Pelvis height above a standing ankle at this level (foot under the hip, knee bent).
  const float bend = std::clamp(knee_ + level_offset_, 0.0f, 120.0f) * kDeg;
  const float drop = -off[hip].y() + std::sqrt(l1 * l1 + l2 * l2 + 2 * l1 * l2 * std::cos(bend));
  // The ankle target relative to the pelvis, in the body's frame (the heading removed).
  const float dx = home.x() + f.x - c_[kRootX], dz = home.z() + f.z - c_[kRootZ];
  const float ch = std::cos(heading_ * kDeg), sh = std::sin(heading_ * kDeg);
  const Eigen::Vector3f target(ch * dx - sh * dz, -(drop - f.lift), sh * dx + ch * dz);
  const Eigen::Quaternionf pelvis = joint_rotation(c_, kPelvis);
  // The foot keeps its turn-out in the body's frame whatever the pelvis's own turn.
  const float turn = sign * f.turnout - c_[3 * kPelvis + 1];
  const Eigen::Quaternionf leg_turn = about(Eigen::Vector3f::UnitY(), turn);
  // Two-bone IK of an idealised straight chain, corrected by the real chain's error (the
  // SMPL knee and ankle are not straight below the hip); three rounds converge to < 1 mm.
  // The hip and knee stay within their limits (a target beyond them is not reached).
  Eigen::Vector3f aim = target;
  for (int round = 0; round < 3; ++round) {
    const Eigen::Vector3f u = leg_turn.conjugate() * (pelvis.conjugate() * aim - off[hip]);
    const float d = std::clamp(u.norm(), std::abs(l1 - l2) + 1e-3f, 0.9995f * (l1 + l2));
    const float k = std::acos(std::clamp((d * d - l1 * l1 - l2 * l2) / (2 * l1 * l2), -1.0f, 1.0f));
    const float abd = std::atan2(u.x(), -u.y());
    const float psi = std::atan2(u.z(), std::hypot(u.x(), u.y()));
    const float flex = psi - std::atan2(-l2 * std::sin(k), l1 + l2 * std::cos(k));
    set(hip, -flex / kDeg, sign * turn, sign * abd / kDeg);
    set(knee, k / kDeg, 0, 0);
    clamp_joint(hip);
    clamp_joint(knee);
    const Eigen::Quaternionf qh = joint_rotation(c_, hip), qk = joint_rotation(c_, knee);
    const Eigen::Vector3f reached = pelvis * (off[hip] + qh * (off[knee] + qk * off[ankle]));
    aim += target - reached;
  }
  // The ankle turns the foot level (or pointed by `toe`) in the body's frame, as far as its
  // range allows: decompose the needed local rotation as Ry·Rz·Rx.
  const Eigen::Quaternionf above = pelvis * joint_rotation(c_, hip) * joint_rotation(c_, knee);
  const Eigen::Quaternionf want = about(Eigen::Vector3f::UnitY(), sign * f.turnout) * about(Eigen::Vector3f::UnitX(), f.toe);
  const Eigen::Matrix3f m = (above.conjugate() * want).toRotationMatrix();
  const float z = std::asin(std::clamp(m(1, 0), -1.0f, 1.0f));
  const float y = std::atan2(-m(2, 0), m(0, 0)), x = std::atan2(-m(1, 2), m(1, 1));
  set(ankle, x / kDeg, sign * y / kDeg, sign * z / kDeg);
  clamp_joint(ankle);
}

void Pose::clamp_joint(int j) {
  const JointLimit& lim = joint_limits()[j];
  for (int a = 0; a < 3; ++a) c_[3 * j + a] = std::clamp(c_[3 * j + a], lim.lo[a], lim.hi[a]);
}

// ---- Layers and phrases ---------------------------------------------------------------

Eigen::Vector2f direction(float degrees) { return {std::sin(degrees * kDeg), std::cos(degrees * kDeg)}; }

Eigen::Vector2f turned(float degrees, float x, float z) {
  const float c = std::cos(degrees * kDeg), s = std::sin(degrees * kDeg);
  return {c * x + s * z, -s * x + c * z};
}

Eigen::Vector2f place(Side s, const Eigen::Vector2f& root, float heading, float x, float z) {
  const auto& off = motion::smpl_skeleton().offsets;
  const int hip = s == Side::Right ? kRHip : kLHip;
  const Eigen::Vector3f home = off[hip] + off[hip + 3] + off[hip + 6];  // hip, knee, ankle
  const Eigen::Vector2f rest(home.x(), home.z());
  return root + turned(heading, rest.x() + x, rest.y() + z) - rest;
}

Layer& footwork(Phrase& p, const std::vector<Step>& steps, float sway) {
  // Where each step's foot comes from and where it takes the body (in the order the steps
  // land): a weighted step ends with the pelvis between the feet, shifted toward the new
  // support and over to its side.
  struct Track {
    Eigen::Vector2f from, root_shift;
  };
  std::vector<Track> track(steps.size());
  std::vector<size_t> by_landing(steps.size());
  for (size_t i = 0; i < steps.size(); ++i) by_landing[i] = i;
  std::stable_sort(by_landing.begin(), by_landing.end(), [&](size_t a, size_t b) { return steps[a].t1 < steps[b].t1; });
  Eigen::Vector2f feet[2] = {p.stance().foot_at(L), p.stance().foot_at(R)};
  Eigen::Vector2f root(p.stance().channels()[kRootX], p.stance().channels()[kRootZ]);
  float heading = p.stance().heading_deg();
  float free_at[2] = {0, 0};
  for (size_t i : by_landing) {
    const Step& s = steps[i];
    const int f = s.foot == Side::Right ? 1 : 0;
    if (!(s.t0 >= free_at[f] && s.t1 > s.t0 && s.t1 <= p.beats()))
      throw std::runtime_error("authored footwork: a step overlaps its foot's previous one or leaves the phrase");
    free_at[f] = s.t1;
    heading += s.turn;
    track[i].from = feet[f];
    feet[f] = {s.x, s.z};
    Eigen::Vector2f to = root;
    if (s.weight) to = 0.5f * (feet[f] + feet[1 - f]) + 0.3f * (feet[f] - feet[1 - f]) + 0.035f * (f ? -1.0f : 1.0f) * direction(heading + 90);
    track[i].root_shift = to - root;
    root = to;
  }
  // Keys at every lift-off, midpoint and landing; the root and heading move during each step.
  std::vector<float> times = {0};
  for (const Step& s : steps) times.insert(times.end(), {s.t0, 0.5f * (s.t0 + s.t1), s.t1});
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  Layer& legs = p.layer();
  const Eigen::Vector2f root0(p.stance().channels()[kRootX], p.stance().channels()[kRootZ]);
  float support = 0;  // sway sign of the foot bearing weight: +1 left, −1 right
  for (float t : times) {
    legs.key(t, [&](Pose& q) {
      Eigen::Vector2f r = root0;
      float h = p.stance().heading_deg();
      bool airborne[2] = {false, false};
      for (size_t i = 0; i < steps.size(); ++i) {
        const Step& s = steps[i];
        const float u = std::clamp((t - s.t0) / (s.t1 - s.t0), 0.0f, 1.0f);
        r += u * track[i].root_shift;
        h += u * s.turn;
      }
      for (size_t i = 0; i < steps.size(); ++i) {
        const Step& s = steps[i];
        const int f = s.foot == Side::Right ? 1 : 0;
        if (t > s.t0 && t < s.t1) {  // in the air on a parabola, toes pointed
          const float u = (t - s.t0) / (s.t1 - s.t0), arc = 4 * u * (1 - u);
          const Eigen::Vector2f at = (1 - u) * track[i].from + u * Eigen::Vector2f(s.x, s.z) + arc * s.via * direction(h);
          q.foot(s.foot, at.x(), at.y(), arc * s.lift, 20);
          airborne[f] = true;
        } else if (t == s.t1) {
          q.foot(s.foot, s.x, s.z, 0, s.toe);
          if (s.weight) support = f ? -1.0f : 1.0f;
        }
      }
      if (airborne[0] != airborne[1]) support = airborne[0] ? -1.0f : 1.0f;
      q.root(r.x(), r.y()).heading(h).sway(airborne[0] && airborne[1] ? 0 : support * sway);
      for (const Step& s : steps)
        if (t == s.t1 && s.edit) s.edit(q);
    });
  }
  return legs;
}

Layer& arm_swing(Phrase& p, Side first, float fwd, float elbow, float lag) {
  Layer& arms = p.layer(lag);
  const Side other = first == L ? R : L;
  for (int b = 0; b <= p.beats(); ++b) {
    if (b == p.beats() && b % 2 == 0) return arms.close();
    const Side front = b % 2 ? other : first, back = b % 2 ? first : other;
    arms.key(float(b), [&](Pose& q) { q.arm(front, -68, fwd, 0, elbow).arm(back, -72, -0.6f * fwd, 0, 0.6f * elbow); });
  }
  return arms;
}

Layer& every_beat(Phrase& p, float phase, const std::function<void(Pose&)>& on, float lag) {
  Layer& l = p.layer(lag);
  const Pose stance = p.stance();
  Pose hit = stance;
  on(hit);
  // Phase 0: on the beats (and at both ends); else the stance at both ends, on in between.
  for (int b = 0; b <= p.beats(); ++b) {
    const float t = b + phase;
    if (phase == 0) {
      l.key(t, [&](Pose& q) { q = hit; });
      if (b < p.beats()) l.key(t + 0.5f, [&](Pose& q) { q = stance; });
    } else {
      l.key(float(b), [&](Pose& q) { q = stance; });
      if (b < p.beats()) l.key(t, [&](Pose& q) { q = hit; });
    }
  }
  return l;
}

void groove(Phrase& p, Groove g, float amount) {
  const float knee = p.stance().level_deg() + 12 * amount;
  switch (g) {
    case Groove::Bounce:
    case Groove::UpBounce:
      every_beat(p, g == Groove::Bounce ? 0 : 0.5f, [&](Pose& q) { q.level(knee); });
      return;
    case Groove::Sway: {
      Layer& l = p.layer();
      for (int b = 0; b <= p.beats(); ++b) {
        const float s = b % 2 ? -amount : amount;
        l.key(float(b), [&](Pose& q) { q.root(0.04f * s, 0).sway(5 * s); });
      }
      return;
    }
    case Groove::Taps: {
      std::vector<Step> taps;
      for (int b = 0; b < p.beats(); ++b) {
        const Side s = b % 2 ? R : L;
        const float out = (b % 2 ? -0.2f : 0.2f) * amount, home = b % 2 ? -0.02f : 0.02f;
        taps.push_back({float(b), b + 0.5f, s, out, 0, false, 0.04f, 25});
        taps.push_back({b + 0.5f, b + 1.0f, s, home, 0, true, 0.04f});
      }
      footwork(p, taps);
      return;
    }
  }
}

Layer& Layer::key(float t, const std::function<void(Pose&)>& edit) {
  if (!(t >= 0 && t <= beats_) || (!keys_.empty() && t <= keys_.back().t))
    throw std::runtime_error("authored key at phase " + std::to_string(t) + " is out of order or outside the phrase");
  Pose p = last_;
  if (edit) edit(p);
  p.solve_feet();
  keys_.push_back({t, p.channels(), p.heading_deg()});
  last_ = p;
  return *this;
}

Layer& Layer::close() {
  if (keys_.empty() || keys_.front().t != 0 || keys_.back().t >= beats_)
    throw std::runtime_error("authored layer cannot close: it must start at phase 0 and end before the phrase does");
  keys_.push_back({beats_, keys_.front().c, keys_.front().heading});
  return *this;
}

Layer& Layer::tension(float c) {
  tension_ = std::clamp(c, 0.0f, 1.0f);
  return *this;
}

Phrase::Phrase(int beats, const Params& params) : params_(params), beats_(beats) {
  // The neutral stance: feet a little apart and turned out, knees soft, arms hanging.
  base_.set_level_offset(level_offset(params.level));
  base_.level(15).foot(L, 0.02f, 0).foot(R, -0.02f, 0).arm(B, -72, 8, 0, 12);
  base_.solve_feet();
}

Layer& Phrase::layer(float lag) {
  base_.solve_feet();
  return layers_.emplace_back(base_, float(beats_), lag);
}

Phrase& Phrase::flight(float t0, float t1) {
  if (!(t0 > 0 && t1 > t0 && t1 < beats_)) throw std::runtime_error("authored flight must lie inside the phrase");
  flights_.emplace_back(t0, t1);
  return *this;
}

void Phrase::apply_size_and_speed() {
  const PoseChannels& stance = base_.channels();
  for (Layer& l : layers_)
    for (Layer::Key& k : l.keys_)
      for (int c = 0; c < kPoseChannels; ++c) k.c[c] = stance[c] + params_.size * (k.c[c] - stance[c]);
  if (params_.speed == Speed::Half) {
    if (2 * beats_ > 8) throw std::runtime_error("authored phrase of " + std::to_string(beats_) + " beats has no half-time variant");
    beats_ *= 2;
    for (Layer& l : layers_) {
      l.beats_ = float(beats_);
      l.lag_ *= 2;
      for (Layer::Key& k : l.keys_) k.t *= 2;
    }
    for (auto& f : flights_) f = {2 * f.first, 2 * f.second};
  } else if (params_.speed == Speed::Double) {
    const float half = 0.5f * beats_;
    for (Layer& l : layers_) {
      if (l.keys_.empty()) continue;
      std::vector<Layer::Key> twice;
      for (const Layer::Key& k : l.keys_) twice.push_back({0.5f * k.t, k.c, k.heading});
      // The second time round continues where the first ended (travel and turns add up).
      const Layer::Key &first = l.keys_.front(), &last = l.keys_.back();
      const bool joined = first.t == 0 && last.t == beats_;
      for (size_t i = joined ? 1 : 0; i < l.keys_.size(); ++i) {
        Layer::Key k = l.keys_[i];
        k.t = half + 0.5f * k.t;
        k.c[kRootX] += last.c[kRootX] - first.c[kRootX];
        k.c[kRootZ] += last.c[kRootZ] - first.c[kRootZ];
        k.heading += last.heading - first.heading;
        if (k.t > twice.back().t) twice.push_back(k);
      }
      l.keys_ = twice;
      l.lag_ *= 0.5f;
    }
    std::vector<std::pair<float, float>> flights;
    for (const auto& f : flights_) flights.emplace_back(0.5f * f.first, 0.5f * f.second);
    for (const auto& f : flights_) flights.emplace_back(half + 0.5f * f.first, half + 0.5f * f.second);
    flights_ = flights;
  }
}

std::vector<float> Phrase::key_times() const {
  std::vector<float> t;
  for (const Layer& l : layers_)
    for (const Layer::Key& k : l.keys()) t.push_back(std::fmod(k.t + l.lag(), float(beats_) + 1e-6f));
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

PoseChannels Phrase::channels_at(float t, float* heading) const {
  const PoseChannels& stance = base_.channels();
  PoseChannels out = stance;
  float h = base_.heading_deg();
  for (const Layer& l : layers_) {
    if (l.keys().empty()) continue;
    for (int c = 0; c < kPoseChannels; ++c) out[c] += sample(l, c, t, float(beats_)) - stance[c];
    h += sample(l, kHeadingChannel, t, float(beats_)) - base_.heading_deg();
  }
  if (heading) *heading = h;
  return out;
}

float Phrase::lift_at(float t, float bpm) const {
  const float g = 9.81f, spb = 60.0f / bpm;
  for (const auto& [t0, t1] : flights_)
    if (t > t0 && t < t1) return 0.5f * g * (t - t0) * spb * (t1 - t) * spb;
  return 0;
}

}  // namespace dancenet::synth::authored
