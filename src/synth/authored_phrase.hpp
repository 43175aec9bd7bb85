// The small language the authored moves (synth/authored_moves.hpp) are written in.
//
// A move is a stance plus layers of key poses at beat phases. Each key pose is built with
// the fluent `Pose` builder in the anatomical angles of synth/pose.hpp (degrees), plus the
// body's heading (unbounded yaw, so a 540° turn is one number) and feet placed on the floor.
// A layer's keys are interpolated per channel by a cardinal spline (Catmull-Rom at tension
// 0): the motion flows through the keys instead of stopping at each one. Layers add their
// deviations from the stance, so footwork, arms and head can be keyed at their own phases;
// a layer may lag the others (overlap and follow-through: arms trailing the hips).
//
// Parameters make variants of one base move: the direction it travels or faces, the level
// (knee bend of the standing legs), the size (the keys' deviations from the stance scaled)
// and the speed (half time: the phrase over twice the beats; double time: twice as fast,
// danced twice).
#pragma once

#include "dancenet/synth/move.hpp"
#include "dancenet/synth/pose.hpp"

#include <deque>
#include <functional>
#include <string>
#include <vector>

namespace dancenet::synth::authored {

enum class Side { Left, Right, Both };
inline constexpr Side L = Side::Left, R = Side::Right, B = Side::Both;

// A pose being keyed: PoseChannels plus the heading and the feet. Setters overwrite the
// channels they name and return *this for chaining.
class Pose {
 public:
  explicit Pose(const PoseChannels& start = PoseChannels{}) : c_(start) {}

  // Upper arm elevation (0 = horizontal T-pose, -75 = hanging, 90 = up), forward swing,
  // twist about the bone, and elbow bend.
  Pose& arm(Side s, float elev, float fwd, float twist, float elbow);
  // Thigh raised forward by `flex` (negative: backward), out to the side by `abd`, turned
  // out by `turn`; knee bend; the ankle keeps the foot level unless `toe` points it down.
  // Adds the level offset (set_level_offset) to the knee, half of it to the thigh. Takes the
  // leg out of foot placement (foot()).
  Pose& leg(Side s, float flex, float abd, float turn, float knee, float toe = 0);
  // Forward bend, turn (left positive) and side bend (to the left positive) spread over
  // the three spine joints.
  Pose& torso(float bend, float turn, float side);
  // Nod (forward positive), turn (left positive), tilt (to the left ear positive), spread
  // over neck and head.
  Pose& head(float nod, float turn, float tilt);
  // The neck alone (degrees), after head(): a neck leaning against the head slides the head.
  Pose& neck(float nod, float turn, float tilt);
  // Pelvis roll (a hip sway that shifts the weight onto one leg, the spine straightening
  // the upper body back up), turn of the pelvis (±60° at most; whole-body turns use
  // heading()), and forward tilt.
  Pose& hips(float sway, float turn, float tilt);
  // The pelvis roll alone (hips' sway), keeping its turn and tilt.
  Pose& sway(float degrees);
  // Shoulder girdle: shrug up, and forward (protraction).
  Pose& collar(Side s, float up, float fwd);
  // Wrist: flexion toward the palm, deviation toward the thumb, roll (supination positive).
  // Fingers: curl (hand joint, ±20°).
  Pose& wrist(Side s, float flex, float dev, float roll);
  Pose& hand(Side s, float curl);
  // The pelvis's horizontal position in the move's frame (x left, z forward, metres).
  Pose& root(float left_m, float forward_m);
  // The body's heading: yaw about +y in degrees, left positive, unbounded (720 = two turns).
  Pose& heading(float degrees);
  // Knee bend (degrees) of a standing leg whose foot is under its hip; sets the pelvis
  // height the placed feet are solved for. Plus the level offset.
  Pose& level(float knee_deg);
  // Places a foot (its ankle joint) on the floor at (x, z) metres from where it stands in
  // the rest pose at the move's origin (move frame, x left), `lift` metres above the floor,
  // toes pointed `toe` degrees, turned out `turnout` degrees. The leg is solved by two-bone
  // IK against the root, heading, pelvis and level whenever a key is made (solve_feet).
  Pose& foot(Side s, float x, float z, float lift = 0, float toe = 0, float turnout = 8);
  // Lifts a placed foot `lift_m` metres above the floor where it stands, toes pointed `toe`.
  Pose& lift(Side s, float lift_m, float toe = 0);

  // Re-solves every placed leg; Layer::key calls it for every key.
  void solve_feet();
  // Extra knee bend (degrees) added by leg() and level(): the variant's level.
  void set_level_offset(float degrees) { level_offset_ = degrees; }

  const PoseChannels& channels() const { return c_; }
  float heading_deg() const { return heading_; }
  float level_deg() const { return knee_; }
  // Where a placed foot is (x, z as given to foot()); zero when the foot is not placed.
  Eigen::Vector2f foot_at(Side s) const;

 private:
  struct Foot {
    bool placed = false;
    float x = 0, z = 0, lift = 0, toe = 0, turnout = 0;
  };
  static std::vector<int> joints(Side s, int left);
  void set(int j, float x, float y, float z);
  void solve_leg(int side);  // 0 left, 1 right
  void clamp_joint(int j);   // into joint_limits()
  PoseChannels c_;
  float heading_ = 0;
  float knee_ = 15;  // level() without the offset
  float level_offset_ = 0;
  Foot feet_[2];
};

enum class Level { Default, Low, High };
enum class Speed { Half, Normal, Double };

// One variant's parameters. `dir` is a travel or facing direction in degrees in the body's
// frame at the start (0 forward, 90 to the left, 180 back); negative: the base's own.
struct Params {
  float dir = -1;
  Level level = Level::Default;
  float size = 1;  // 1, or 0.7 "small", 1.3 "big"
  Speed speed = Speed::Normal;
};

// Unit vector (x left, z forward) of direction `degrees`.
Eigen::Vector2f direction(float degrees);
// The floor vector (x left, z forward) turned `degrees` toward the left.
Eigen::Vector2f turned(float degrees, float x, float z);

// Layers of keys in time order. key(t, edit) copies the layer's previous key (the stance for
// the first), applies `edit`, solves the feet and stores it at phase t (beats, strictly
// after the previous key, within the phrase; else std::runtime_error). close() repeats the
// first key at the end so the layer cycles (it must start at 0 and not yet end there).
class Layer {
 public:
  Layer(const Pose& stance, float beats, float lag) : last_(stance), beats_(beats), lag_(lag) {}
  Layer& key(float t, const std::function<void(Pose&)>& edit = {});
  Layer& close();
  Layer& tension(float c);  // 0 Catmull-Rom (default) .. 1 stops at every key

  struct Key {
    float t;
    PoseChannels c;
    float heading;
  };
  const std::vector<Key>& keys() const { return keys_; }
  float lag() const { return lag_; }
  float tension_value() const { return tension_; }

 private:
  friend class Phrase;
  Pose last_;
  float beats_, lag_, tension_ = 0;
  std::vector<Key> keys_;
};

// A base move's phrase for one set of parameters: stance, layers, flights.
class Phrase {
 public:
  Phrase(int beats, const Params& params);

  // The stance every layer starts from; set it up before the first layer().
  Pose& base() { return base_; }
  const Pose& stance() const { return base_; }
  // A new layer lagging `lag` beats behind the phrase (its keys happen that much later).
  Layer& layer(float lag = 0);
  // The feet leave the floor from phase t0 to t1 (beats, 0 < t0 < t1 < beats, else
  // std::runtime_error): the root rises ballistically.
  Phrase& flight(float t0, float t1);
  // The move hits hard on its first beat.
  Phrase& accent() { accent_ = true; return *this; }
  // Caps the tempo range (the move is too fast to dance above it).
  Phrase& max_bpm(float bpm) { max_bpm_ = bpm; return *this; }

  int beats() const { return beats_; }
  bool is_accent() const { return accent_; }
  float max_bpm_cap() const { return max_bpm_; }
  const std::deque<Layer>& layers() const { return layers_; }
  const std::vector<std::pair<float, float>>& flights() const { return flights_; }

  // The variant's size and speed applied to the keys (the collector calls it once, after
  // the base move's build function); a half-time phrase longer than 8 beats throws.
  void apply_size_and_speed();
  // Every phase at which some layer has a key (a lagging layer's keys that much later,
  // wrapped into the phrase), sorted, without duplicates.
  std::vector<float> key_times() const;
  // The summed channels and heading at phase t (beats), before the joint limits.
  PoseChannels channels_at(float t, float* heading = nullptr) const;
  // Root lift (m) at phase t for a tempo of `bpm`: ballistic within a flight, else 0.
  float lift_at(float t, float bpm) const;

 private:
  Params params_;
  int beats_;
  Pose base_;
  std::deque<Layer> layers_;
  std::vector<std::pair<float, float>> flights_;
  bool accent_ = false;
  float max_bpm_ = 0;
};

// Footwork: one foot moves from where it is to (x, z) (foot() coordinates) between phases t0
// and t1, lifted `lift` m at the midpoint (where it passes `via` m ahead, to go around the
// other foot: negative behind). With `weight` the body arrives over it (a step), without it
// only touches (a tap) and the body stays over the other foot. `turn` (degrees) turns the
// body during the step; `edit` changes the landing pose further (a rise, a knee bend).
struct Step {
  float t0, t1;
  Side foot;
  float x, z;
  bool weight = true;
  float lift = 0.06f;
  float toe = 0;  // toes pointed at landing (a toe tap), negative: heel first (a heel dig)
  float via = 0;
  float turn = 0;
  std::function<void(Pose&)> edit = {};
};
// foot() coordinates of a foot standing at (x, z) metres from its rest place in the body's
// frame, for a body whose pelvis is at `root` facing `heading` degrees (after a turn).
Eigen::Vector2f place(Side s, const Eigen::Vector2f& root, float heading, float x = 0, float z = 0);
// A layer of steps from the stance's feet (one foot's steps must not overlap; the two feet's
// may), keyed at every lift-off, midpoint and landing; the hips sway `sway` degrees over the
// supporting leg. Throws std::runtime_error on overlapping steps or steps outside the phrase.
Layer& footwork(Phrase& p, const std::vector<Step>& steps, float sway = 4);

// Arms swinging against the feet: on each beat the arm opposite the foot that stepped
// swings forward by `fwd` degrees (the other back by 0.6 of it), elbows bent `elbow`; the
// arms trail by `lag` beats. `first` is the foot that steps first.
Layer& arm_swing(Phrase& p, Side first, float fwd, float elbow, float lag = 0.15f);
// A layer that pulses once a beat: the stance changed by `on` at every beat + `phase`, the
// stance half a beat later (a knee bounce, a head bob).
Layer& every_beat(Phrase& p, float phase, const std::function<void(Pose&)>& on, float lag = 0);

// The legs' groove under an upper-body move, `amount` its size: knees down on every beat
// (Bounce) or between beats (UpBounce), the weight swaying from foot to foot on the beats
// (Sway), side taps of alternate feet (Taps).
enum class Groove { Bounce, UpBounce, Sway, Taps };
void groove(Phrase& p, Groove g, float amount = 1);

using Styles = std::array<float, kStyleCount>;  // house, hiphop, poprock, waltz, latin, ballad
using Build = void (*)(Phrase&, const Params&);

// Which variants besides the default the library holds of a base move.
enum VariantFlag : unsigned {
  kLow = 1, kHigh = 2, kBig = 4, kSmall = 8, kHalf = 16, kDouble = 32,
};

struct BaseMove {
  const char* name;  // within its family: "step_touch"
  int beats;
  Styles styles;
  unsigned variants;             // VariantFlag bits
  Build build;
  std::vector<float> dirs = {};  // directions (degrees) of further variants
};

// The base moves of each family (one file each: authored_steps.cpp, ...).
std::vector<BaseMove> step_moves();
std::vector<BaseMove> travel_moves();
std::vector<BaseMove> turn_moves();
std::vector<BaseMove> jump_moves();
std::vector<BaseMove> arm_moves();
std::vector<BaseMove> isolation_moves();

struct Family {
  MoveFamily family;
  std::vector<BaseMove> bases;
};
// All families with their base moves, in a fixed order.
const std::vector<Family>& authored_families();

// The variants a base move is held in (the default first).
std::vector<Params> variant_params(const BaseMove& base);
// "family/base[/variant]" for those parameters.
std::string move_name(MoveFamily family, const BaseMove& base, const Params& params);
// The phrase of a base move for `params`, size and speed applied.
Phrase build_phrase(const BaseMove& base, const Params& params);
// The finished Move of that phrase (sampled, limited, finish_move'd).
Move render_move(MoveFamily family, const BaseMove& base, const Params& params);

}  // namespace dancenet::synth::authored
