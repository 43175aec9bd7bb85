// A move of the synthetic corpus: a short piece of full-body motion on the SMPL skeleton that
// spans a whole number of beats, the unit the choreographer (synth/choreography.hpp) strings
// together on a song's beats. Moves come from two places: beat-sized units cut from real
// dance capture (synth/real_moves.hpp) and moves written by hand as parametric key-pose
// phrases (synth/authored_moves.hpp). Both end up in this one representation, so the
// choreographer does not care where a move came from.
//
// A move lives in its own frame: at its first sample the pelvis is above the origin and the
// body faces +z (the pelvis's heading, its yaw about +y, is zero there); +x is the body's left,
// +y up, metres. Time is in beats: sample s sits at beat phase s / kSamplesPerBeat, so a move
// of B beats has B·kSamplesPerBeat + 1 samples, the last one on the beat the move ends on
// (the next move's first sample is placed there too). When the choreographer puts a move on
// a song it maps the phase onto the song's actual beat times, so a move speeds up and slows
// down with the music.
#pragma once

#include "dancenet/motion/foot_plant.hpp"
#include "dancenet/synth/style.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <string>
#include <vector>

namespace dancenet::synth {

inline constexpr int kSamplesPerBeat = 16;
inline constexpr int kMoveJoints = 24;

using JointRotations = std::array<Eigen::Quaternionf, kMoveJoints>;  // local, SMPL order, unit

// What a move mostly does (for the grammar's choices and for tests).
enum class MoveFamily { Step, Travel, Turn, Jump, Arms, Isolation, Groove, Real };
inline constexpr int kMoveFamilyCount = 8;
const char* move_family_name(MoveFamily family);

struct Move {
  std::string name;        // unique: "real/cmu60_03/017", "box_step/forward/low/big"
  MoveFamily family = MoveFamily::Groove;
  int beats = 1;           // beats spanned: 1, 2 or 4
  std::vector<JointRotations> rotations;  // beats·kSamplesPerBeat + 1 samples
  // Per sample: the pelvis's horizontal position (x, z) relative to the first sample, in the
  // move's frame, and its lift y: metres above the height at which the lowest point of the
  // feet touches the floor (0 while a foot is on the floor, > 0 in a jump). The choreographer
  // derives the height from the pose, so the feet meet the floor whatever the move's source.
  std::vector<Eigen::Vector3f> root;
  // How well the move suits each style (0 = never, 1 = typical), indexed by Style.
  std::array<float, kStyleCount> style_weight{};
  // Natural speed: the tempo (BPM) at which the move looks as intended, and the range of
  // tempi it may be danced at (the choreographer picks moves whose range holds the song's
  // tempo, or danced at half/double time, a move of 2 beats over 1 beat of a slow song).
  float natural_bpm = 110, min_bpm = 70, max_bpm = 160;
  // Energy: mean speed of the 15 main joints in metres per beat, computed by finish_move.
  float energy = 0;
  // Accent: the move hits hard on its first beat (for drum accents and section starts).
  bool accent = false;

  int samples() const { return beats * kSamplesPerBeat + 1; }
};

// Checks a move's shape (name, beats 1..8, sample counts, unit finite quaternions, finite
// root, first root sample at x = z = 0, weights in [0, 1], 0 < min_bpm <= natural_bpm <=
// max_bpm) and fills `energy`. Throws std::runtime_error naming the move otherwise.
void finish_move(Move& move);

// The left/right mirror image: sides swapped, the body's yaw and side bends negated, the
// root's x negated. Its name gets "/mirror" appended.
Move mirror_move(const Move& move);

// The body's heading: the yaw about +y (radians) of the pelvis's forward axis (+z), and the
// pelvis without it (how it is tilted, not where it faces).
float heading_of(const Eigen::Quaternionf& pelvis);
Eigen::Quaternionf unturned(const Eigen::Quaternionf& pelvis);

using motion::kHeelBelowAnkle;  // the sole points (motion/foot_plant.hpp)
using motion::kToeBelowFoot;

// The pelvis height (m) at which the lowest point of the feet (heel and toe points below
// the ankle and foot joints) touches the floor y = 0, for local rotations `local`.
float floor_height(const JointRotations& local);

// Joint positions (24, world, metres) of sample `s` of a move, with the pelvis at
// (root.x, floor_height + root.y, root.z): for tests and energy.
std::array<Eigen::Vector3f, kMoveJoints> move_joint_positions(const Move& move, int s);

}  // namespace dancenet::synth
