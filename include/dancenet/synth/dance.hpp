// Synthetic dance on the SMPL skeleton for a song plan.
//
// Each style has a vocabulary of key poses (moves.cpp). A style-dependent grammar
// picks one per beat from the music: strong moves on downbeats and groove moves between,
// chosen by the bar's chord, odd bars of a section mirrored left/right, per-song habits of
// holding hits and answering moves with their mirror image; so repeated sections (every
// chorus) dance alike, and amplitudes follow the section's energy. In-betweens are cubic Hermite curves
// per channel that ease in and out of each key pose (so the motion slows into every beat),
// with anticipation (a knee dip and counter-lean before strong moves) and overshoot on
// hits (arrive fast, overshoot, settle during the held beat that follows). Root motion:
// per-beat bounce, sways and steps from the key poses, small ballistic jumps landing on
// beats; the root height keeps the lowest point of the feet on the floor (y = 0).
#pragma once

#include "dancenet/synth/pose.hpp"
#include "dancenet/synth/random.hpp"
#include "dancenet/synth/score.hpp"
#include "dancenet/motion/motion.hpp"

#include <string>
#include <vector>

namespace dancenet::synth {

// One key pose of a style's vocabulary.
struct DanceMove {
  std::string name;
  PoseChannels pose{};  // the full pose (the style's stance with the move applied)
  bool strong = false;  // a downbeat move
  bool hit = false;     // overshoots and holds when the grammar gives it a held beat
  bool jump = false;    // may be danced with a small jump landing on its beat
};

// The style's vocabulary: its stance first, then its moves (left-handed versions; the
// grammar also uses their mirror images).
const std::vector<DanceMove>& style_moves(Style style);

struct Dance {
  motion::Motion motion;              // 30 fps on smpl_skeleton(), beats = the plan's beats
  std::vector<PoseChannels> frames;   // the channels of every frame (after the limits)
  std::vector<int> beat_moves;        // per beat: index into style_moves (negative: mirrored, -(i+1))
  std::vector<PoseChannels> key_poses;  // per beat: the key pose the curves pass through
};

// The dance for `plan` at `fps` frames per second (covering plan.duration_s).
Dance synthesise_dance(const SongPlan& plan, SynthRng& rng, float fps = 30.0f);

// Height (m) of the lowest point of the feet above the floor for a pose with the pelvis
// at `root` (world), from heel and toe points below the ankle and foot joints.
float lowest_foot_point(const motion::Skeleton& skeleton, const Eigen::Vector3f& root,
                        const PoseChannels& pose);

}  // namespace dancenet::synth
