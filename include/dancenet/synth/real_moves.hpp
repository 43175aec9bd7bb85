// Moves cut from real dance capture: the free clips of a catalogued folder
// (data/mocap_clips.hpp; the repository's data/mocap by default) segmented at their
// kinematic beats into beat-sized units, so the synthetic corpus dances with the timing,
// speed, weight shifts and small irregularities of people rather than of an animator's
// key poses.
//
// Per clip (on SMPL, resampled to 60 fps): the mean speed of the 15 main joints, smoothed
// with a Gaussian (σ = 2 frames, 1 frame at 30 fps), has local minima where the dancer nearly
// stops: its kinematic beats. Consecutive minima 0.28–1.0 s apart bound a one-beat unit
// (closer minima are merged, longer gaps dropped); two neighbouring units of similar length
// (ratio ≤ 1.5) also make a two-beat unit. A unit becomes a Move: its time mapped linearly
// onto beat phase (each kinematic beat on a beat), its heading turned to face +z at its
// start, its root made relative to the start, its lift measured above the clip's usual
// standing height. Units that hold a capture defect (any joint turning more than 25° between
// two frames at 60 fps, as the catalogued wrist flips do) are left out. The tempo at which a
// unit was danced is its natural_bpm; it may be danced 25 % slower or 33 % faster.
// Non-free clips (licence other than CMU's) are never used.
#pragma once

#include "dancenet/synth/move.hpp"

#include <string>
#include <vector>

namespace dancenet::synth {

// Every unit of the free clips catalogued in `clip_dir`, in catalogue order. Throws
// std::runtime_error naming the folder when it has no catalogue or no free clip, or naming
// a clip that cannot be read.
std::vector<Move> real_moves(const std::string& clip_dir);

// real_moves of the shipped clips (data::shipped_clip_dir()), made once per process.
const std::vector<Move>& shipped_real_moves();

}  // namespace dancenet::synth
