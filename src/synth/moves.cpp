// The key-pose vocabularies of the synthetic dance styles, written as an animator would
// pose a character: a stance per style, and moves that set arms, legs, torso and head
// relative to it. Angles follow synth/pose.hpp's anatomical convention (degrees).
#include "dancenet/synth/dance.hpp"

#include <algorithm>
#include <functional>

namespace dancenet::synth {
namespace {

enum class Side { Left, Right, Both };

class Pose {
 public:
  explicit Pose(const PoseChannels& start = PoseChannels{}) : c_(start) {}

  // Upper arm elevation (0 = horizontal T-pose, -75 = hanging, 90 = up), forward swing,
  // twist about the bone, and elbow bend.
  Pose& arm(Side s, float elev, float fwd, float twist, float elbow) {
    for (int sh : joints(s, kLShoulder)) set(sh, twist, -fwd, elev);
    for (int el : joints(s, kLElbow)) set(el, 0, -elbow, 0);
    return *this;
  }
  // Thigh raised forward by `flex` (negative: backward), out to the side by `abd`, turned
  // out by `turn`; knee bend; the ankle keeps the foot level unless `toe` points it down.
  Pose& leg(Side s, float flex, float abd, float turn, float knee, float toe = 0) {
    for (int h : joints(s, kLHip)) set(h, -flex, turn, abd);
    for (int k : joints(s, kLKnee)) set(k, knee, 0, 0);
    for (int a : joints(s, kLAnkle)) set(a, flex - knee + toe, 0, -0.8f * abd);
    return *this;
  }
  // Forward bend, turn (left positive) and side bend spread over the three spine joints.
  Pose& torso(float bend, float turn, float side) {
    const float share[3] = {0.3f, 0.35f, 0.35f};
    const int spine[3] = {kSpine1, kSpine2, kSpine3};
    for (int i = 0; i < 3; ++i) set(spine[i], bend * share[i], turn * share[i], side * share[i]);
    return *this;
  }
  Pose& head(float nod, float turn, float tilt) {
    set(kNeck, 0.4f * nod, 0.4f * turn, 0.4f * tilt);
    set(kHead, 0.6f * nod, 0.6f * turn, 0.6f * tilt);
    return *this;
  }
  // Pelvis roll (a hip sway that shifts the weight onto one leg, the spine straightening
  // the upper body back up), turn of the whole body, and forward tilt.
  Pose& hips(float sway, float turn, float tilt) {
    set(kPelvis, tilt, turn, sway);
    c_[3 * kSpine1 + 2] -= 0.6f * sway;
    c_[3 * kSpine2 + 2] -= 0.4f * sway;
    return *this;
  }
  Pose& collar(Side s, float up, float fwd) {
    for (int c : joints(s, kLCollar)) set(c, 0, -fwd, up);
    return *this;
  }
  Pose& root(float left_m, float forward_m) {
    c_[kRootX] = left_m;
    c_[kRootZ] = forward_m;
    return *this;
  }
  const PoseChannels& channels() const { return c_; }

 private:
  static std::vector<int> joints(Side s, int left) {
    if (s == Side::Left) return {left};
    if (s == Side::Right) return {mirror_joint(left)};
    return {left, mirror_joint(left)};
  }
  void set(int j, float x, float y, float z) {
    c_[3 * j] = x;
    c_[3 * j + 1] = y;
    c_[3 * j + 2] = z;
  }
  PoseChannels c_;
};

using Build = std::function<void(Pose&)>;
struct Spec { const char* name; bool strong, hit, jump; Build build; };

std::vector<DanceMove> vocabulary(const Build& stance, const std::vector<Spec>& specs) {
  Pose base;
  stance(base);
  std::vector<DanceMove> out;
  out.push_back({"stance", base.channels(), false, false, false});
  for (const Spec& s : specs) {
    Pose p(base.channels());
    s.build(p);
    PoseChannels c = p.channels();
    clamp_to_limits(c);
    out.push_back({s.name, c, s.strong, s.hit, s.jump});
  }
  return out;
}

constexpr Side L = Side::Left, R = Side::Right, B = Side::Both;

std::vector<DanceMove> house() {
  return vocabulary(
      [](Pose& p) { p.leg(B, 10, 6, 6, 22).arm(B, -45, 35, 0, 80); },  // upright, forearms up in front
      {{"jack", false, false, false, [](Pose& p) { p.torso(18, 0, 0).head(18, 0, 0).arm(B, -55, 25, 0, 70).leg(B, 22, 8, 8, 44); }},
       {"punch_up", true, true, true, [](Pose& p) { p.arm(L, 80, 20, 0, 10).arm(R, -55, 30, 0, 80).torso(-5, -8, 8).head(-10, 10, 0); }},
       {"side_step", true, false, false, [](Pose& p) { p.root(0.14f, 0).hips(7, 0, 0).leg(L, 10, 22, 10, 18).arm(B, -30, 20, 0, 85); }},
       {"running_man", false, false, false, [](Pose& p) { p.leg(L, 55, 5, 5, 75).leg(R, 5, 8, 8, 28).arm(L, -45, -25, 0, 90).arm(R, -40, 45, 0, 95).torso(8, 0, 0); }},
       {"arms_wide", true, true, true, [](Pose& p) { p.arm(B, 15, 0, 30, 15).torso(-8, 0, 0).head(-15, 0, 0); }},
       {"groove_lean", false, false, false, [](Pose& p) { p.torso(10, 15, 5).arm(L, -60, 35, 0, 75).arm(R, -65, -10, 0, 60).head(8, 12, 0); }},
       {"clap_front", false, false, false, [](Pose& p) { p.arm(B, -10, 75, -20, 55).torso(10, 0, 0).head(10, 0, 0); }},
       {"knee_drop", true, false, false, [](Pose& p) { p.leg(B, 35, 12, 10, 60).torso(22, 0, 0).arm(B, -50, 35, 0, 85); }}});
}

std::vector<DanceMove> hiphop() {
  return vocabulary(
      [](Pose& p) { p.leg(B, 22, 18, 14, 36).torso(15, 0, 0).head(8, 0, 0).arm(B, -72, 10, 0, 40); },  // wide and low
      {{"rock", false, false, false, [](Pose& p) { p.torso(24, 0, 0).head(22, 0, 0).arm(B, -68, 20, 0, 85); }},
       {"shoulder_pop", false, false, false, [](Pose& p) { p.collar(L, 22, 5).torso(12, 6, 8).head(8, 0, 12); }},
       {"point", true, true, false, [](Pose& p) { p.arm(L, 5, 70, -40, 5).arm(R, -70, 20, 0, 95).torso(10, 20, 0).head(0, 25, 0); }},
       {"cross_arms", true, true, false, [](Pose& p) { p.arm(B, -20, 70, 30, 105).torso(4, 0, 0).head(-8, 0, 0).leg(B, 14, 16, 14, 22); }},
       {"dip", true, false, false, [](Pose& p) { p.leg(B, 42, 16, 14, 70).torso(26, 0, 0).arm(B, -55, 30, 0, 70).head(15, 0, 0); }},
       {"step_touch", false, false, false, [](Pose& p) { p.root(0.11f, 0).hips(6, 0, 0).leg(L, 18, 18, 12, 36).arm(L, -60, -20, 0, 60).arm(R, -60, 35, 0, 70); }},
       {"wave", false, false, false, [](Pose& p) { p.arm(L, 40, 10, 40, 65).arm(R, -20, 20, 0, 45).torso(10, 0, 10).head(5, -10, 8); }},
       {"lean_back", true, true, false, [](Pose& p) { p.torso(-10, 0, 0).head(-12, 0, 0).arm(B, -45, -30, 0, 45).hips(0, 0, -8); }}});
}

std::vector<DanceMove> poprock() {
  return vocabulary(
      [](Pose& p) { p.leg(B, 5, 12, 10, 10).torso(-3, 0, 0).arm(B, -75, 5, 0, 20); },  // tall, arms loose
      {{"headbang", false, false, false, [](Pose& p) { p.head(35, 0, 0).torso(24, 0, 0).arm(B, -60, 20, 0, 35); }},
       {"fist_pump", true, true, true, [](Pose& p) { p.arm(L, 85, 15, 0, 30).arm(R, -65, 15, 0, 60).head(-15, 0, 0).torso(-6, 0, -5); }},
       {"air_guitar", true, false, false, [](Pose& p) { p.arm(L, -20, 50, 40, 80).arm(R, -55, 25, 0, 95).torso(16, -15, 0).leg(L, 12, 18, 15, 20).head(15, -10, 0); }},
       {"both_up", true, true, true, [](Pose& p) { p.arm(B, 80, 10, 0, 15).torso(-12, 0, 0).head(-20, 0, 0); }},
       {"kick", false, false, false, [](Pose& p) { p.leg(L, 55, 5, 5, 30, 20).arm(B, -40, 20, 0, 60).torso(-5, 0, 0); }},
       {"stomp", false, false, false, [](Pose& p) { p.root(0.09f, 0).leg(L, 15, 22, 10, 30).torso(10, 0, 6).arm(B, -50, 20, 0, 75); }},
       {"clap_up", false, false, false, [](Pose& p) { p.arm(B, 50, 50, -20, 35).head(-15, 0, 0); }},
       {"lean", false, false, false, [](Pose& p) { p.torso(6, 20, 8).head(5, 15, 0).arm(L, -70, 30, 0, 50).arm(R, -72, -10, 0, 30); }}});
}

std::vector<DanceMove> waltz() {
  return vocabulary(
      [](Pose& p) {
        p.leg(B, 6, 6, 8, 12).arm(L, 20, 45, 30, 70).arm(R, 0, 40, 0, 60).torso(-4, 0, 0).head(-5, 15, 0);
      },
      {{"rise", false, false, false, [](Pose& p) { p.leg(B, 2, 6, 8, 2, 22).torso(-6, 0, 0).head(-10, 18, 0); }},
       {"fall", true, false, false, [](Pose& p) { p.leg(B, 20, 6, 8, 34).torso(4, 0, 0); }},
       {"sway_left", false, false, false, [](Pose& p) { p.torso(-4, 0, 10).head(-5, 22, 10).root(0.09f, 0).hips(0, 20, 0); }},
       {"turn", true, false, false, [](Pose& p) { p.hips(0, 45, 0).root(0, 0.1f).leg(L, 25, 6, 8, 22).leg(R, -10, 6, 8, 26); }},
       {"open_arm", true, false, false, [](Pose& p) { p.arm(L, 40, -10, 20, 10).torso(-8, 15, 0).head(-10, 30, 0).leg(B, 14, 6, 8, 26); }},
       {"step_back", false, false, false, [](Pose& p) { p.root(0, -0.1f).leg(R, -20, 6, 8, 18).leg(L, 8, 6, 8, 16); }}});
}

std::vector<DanceMove> latin() {
  return vocabulary(
      [](Pose& p) { p.leg(B, 8, 8, 10, 16).arm(B, -30, 30, 0, 95); },
      {{"hip_left", false, false, false, [](Pose& p) { p.hips(12, 0, 0).root(0.08f, 0).leg(R, 14, 8, 10, 34).arm(B, -35, 35, 0, 95); }},
       {"step_forward", true, false, false, [](Pose& p) { p.root(0, 0.12f).leg(L, 25, 8, 10, 10).hips(0, 10, 0).torso(0, -12, 0).arm(L, -30, -10, 0, 90).arm(R, -30, 45, 0, 95); }},
       {"step_back", false, false, false, [](Pose& p) { p.root(0, -0.1f).leg(L, -20, 8, 10, 18).leg(R, 12, 8, 10, 24).hips(6, 0, 0); }},
       {"arm_styling", true, true, false, [](Pose& p) { p.arm(L, 70, 10, 50, 40).arm(R, -40, 25, 0, 90).head(-5, 20, 0).hips(-8, 0, 0); }},
       {"shimmy", false, false, false, [](Pose& p) { p.collar(L, 16, 8).collar(R, 0, -6).torso(4, 12, 0).arm(B, -20, 40, 0, 100); }},
       {"spin_prep", true, true, false, [](Pose& p) { p.hips(0, 40, 0).torso(0, 20, 0).arm(B, 0, 20, 0, 60).head(0, -20, 0); }}});
}

std::vector<DanceMove> ballad() {
  return vocabulary(
      [](Pose& p) { p.leg(B, 6, 6, 8, 12).arm(B, -65, 10, 0, 15); },
      {{"reach_up", true, false, false, [](Pose& p) { p.arm(L, 75, 30, 0, 10).arm(R, -40, -20, 0, 20).torso(-12, 0, 0).head(-20, 15, 0); }},
       {"sweep", true, false, false, [](Pose& p) { p.arm(B, 0, 30, -40, 15).torso(0, 20, 0).root(0.1f, 0).head(0, 20, 0); }},
       {"contract", false, false, false, [](Pose& p) { p.torso(35, 0, 0).head(30, 0, 0).arm(B, -30, 60, 0, 80).leg(B, 28, 6, 8, 40); }},
       {"open_wide", true, false, false, [](Pose& p) { p.arm(B, 20, -10, 0, 5).torso(-15, 0, 0).head(-25, 0, 0); }},
       {"lunge", false, false, false, [](Pose& p) { p.root(0.15f, 0).leg(L, 12, 32, 12, 42).torso(0, 0, 12).arm(L, 20, 0, 0, 10).arm(R, -50, 10, 0, 20); }},
       {"sway", false, false, false, [](Pose& p) { p.torso(0, 0, 10).hips(6, 0, 0).arm(L, -50, 25, 0, 20).arm(R, -55, -15, 0, 15).head(0, 0, 10); }},
       {"attitude", true, false, false, [](Pose& p) { p.leg(L, -30, 5, 10, 60).arm(L, 70, 0, 0, 10).arm(R, 30, 40, 0, 20).torso(-8, 0, 0); }}});
}

}  // namespace

const std::vector<DanceMove>& style_moves(Style style) {
  static const std::vector<DanceMove> v[kStyleCount] = {house(), hiphop(), poprock(), waltz(), latin(), ballad()};
  return v[static_cast<int>(style)];
}

}  // namespace dancenet::synth
