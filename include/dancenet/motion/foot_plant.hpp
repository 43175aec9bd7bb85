// Planting the feet of a dance on the SMPL skeleton: a foot that bears weight stays where it
// was put. The synthetic dances are made with it (synth/dance.hpp), and generated dances are
// cleaned with it (generate/dance.hpp), since a network predicts the legs' rotations without
// knowing where the feet are.
//
// A foot is in contact in the frames where its lowest sole point (heel or toe) is within
// `contact_height` of the floor and its ankle moves slower than `contact_speed`
// horizontally; runs shorter than `min_run` frames are ignored. Over each contact the ankle
// is held where it landed (its own height kept) until the motion would pull it more than
// `leash` away, then dragged along at that distance (a pivot or a slide), with a `ramp`-frame
// blend in and out; the leg (hip and knee) is solved by two-bone IK to reach it, the foot
// keeping its world orientation. A target out of the leg's reach is met as far as the
// straight leg allows, unless `reach` lets the foot slide first.
//
// A long leash holds a foot better but leaves a wide gap between where the foot is held and
// where the motion would put it, and a linear blend closes that gap at the release in a few
// frames: the ankle snaps. `release_speed` makes the blends smooth (smoothstep weights) and
// long enough that the gap closes no faster than that speed; `reach` keeps the held ankle
// within that fraction of the leg's length from the hip (or 1 cm past the motion's own
// hip–ankle distance, where the motion's leg is that straight already), so the IK does not
// lock a bent leg straight to hold a foot the body has left behind: the foot slides instead,
// as a dancer's would.
#pragma once

#include "dancenet/motion/motion.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace dancenet::motion {

// The sole points below the feet, in the joint's frame: the heel 7.5 cm below and 3 cm behind
// the ankle joint, the toe tip 1.5 cm below and 4 cm ahead of the foot joint (SMPL's ankle
// and foot joints sit inside the foot).
inline const Eigen::Vector3f kHeelBelowAnkle(0, -0.075f, -0.03f), kToeBelowFoot(0, -0.015f, 0.04f);

struct FootPlantOptions {
  float floor = 0.0f;            // height of the floor (m)
  float contact_height = 0.025f;  // sole within this of the floor (m) ...
  float contact_speed = 0.9f;     // ... and the ankle slower than this (m/s): a contact
  float leash = 0.05f;            // how far the body may pull a planted ankle before it drags (m)
  int min_run = 3, ramp = 4;      // frames
  float release_speed = 0.0f;     // m/s; > 0: smoothstep blends, each at least gap/release_speed long
  float reach = 0.0f;             // (0, 1]: hold the ankle within this fraction of the leg's length
};

// Plants both feet, in place. Throws std::runtime_error for a motion not on the SMPL skeleton.
void plant_feet(Motion& motion, const FootPlantOptions& options = {});

// Where plant_feet holds each ankle: per leg (0 left, 1 right) and frame, the world target of
// the ankle and the weight (0..1, ramped) with which it is pulled there; weight 0 outside
// contacts. Retargeting onto another character pulls its ankles with these weights.
struct FootTargets {
  std::vector<Eigen::Vector3f> target[2];
  std::vector<float> weight[2];
};
FootTargets foot_targets(const Motion& motion, const FootPlantOptions& options = {});

// Two-bone IK for a limb root H → middle K → end A: the world-frame rotations that bring A
// to `target` (as far as the limb's length allows). `bend` turns the lower bone about K,
// `swing` then the whole limb about H: the new world rotations are swing·upper and
// swing·bend·lower. `fallback_axis` is the bend axis when the limb is straight.
struct LimbIk {
  Eigen::Quaternionf swing, bend;
};
LimbIk solve_limb_ik(const Eigen::Vector3f& H, const Eigen::Vector3f& K, const Eigen::Vector3f& A,
                     const Eigen::Vector3f& target, const Eigen::Vector3f& fallback_axis);

// Per frame, the height of the lowest sole point of either foot (m), T values.
std::vector<float> sole_heights(const Motion& motion);

}  // namespace dancenet::motion
