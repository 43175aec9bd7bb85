// The synthetic dance of a song plan: a choreography drawn from the grammar
// (synth/choreography.hpp) over moves cut from real capture and authored ones, performed on
// the song's beats (synth/perform.hpp) and with its feet planted (motion/foot_plant.hpp).
// Each random stream gives another valid dance of the same song.
#pragma once

#include "dancenet/motion/motion.hpp"
#include "dancenet/synth/choreography.hpp"
#include "dancenet/synth/random.hpp"
#include "dancenet/synth/score.hpp"

#include <string>
#include <vector>

namespace dancenet::synth {

struct Dance {
  motion::Motion motion;                // at the requested fps on smpl_skeleton(), beats = the plan's beats
  std::vector<std::string> beat_moves;  // per beat: the move that starts on it, "" where one continues
};

// The dance for `plan` at `fps` frames per second (covering plan.duration_s), from the
// moves of `source`.
Dance synthesise_dance(const SongPlan& plan, SynthRng& rng, float fps = 30.0f, MoveSource source = MoveSource::Real);

}  // namespace dancenet::synth
