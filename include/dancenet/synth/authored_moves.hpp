// The authored move library of the synthetic corpus: 233 base moves written by hand as
// key-pose phrases (steps with weight transfer, travel, turns, jumps, arm phrases, torso,
// head and hand isolations), each in its default form and a few parametric variants
// (direction, level, size, half or double time). The choreographer (synth/choreography.hpp)
// strings them, and their mirror images (mirror_move), on a song's beats next to the moves
// cut from real capture.
//
// Names are "family/base[/variant]" with the family of move_family_name ("step", "travel",
// "turn", "jump", "arms", "isolation") and variant suffixes from "forward", "diagonal",
// "side", "back_diagonal", "back" (direction), "low", "high" (level), "big", "small" (size),
// "half", "double" (speed), e.g. "step/box_step", "travel/walk/back", "arms/wave/half".
// Every move starts at the origin facing +z (move.hpp's frame), spans 1–8 beats, has its
// style weights and tempo range (from the styles it suits), has passed finish_move, stays
// within the joint limits at every sample, and keeps its wrists and elbows out of the torso.
// How the moves are written and how to add one: docs/synth.md, "Authored moves".
#pragma once

#include "dancenet/synth/move.hpp"

#include <vector>

namespace dancenet::synth {

// The library, built on first use (thread-safe) and kept for the process: 795 moves,
// names unique, no mirror images (the choreographer makes those).
const std::vector<Move>& authored_moves();

}  // namespace dancenet::synth
