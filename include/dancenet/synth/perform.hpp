// Performing a choreography: the moves of synth/choreography.hpp turned into motion on the
// song's actual beat times.
//
// - Time warp: a move's beat phase maps onto the song's beats (phase k at beat
//   first_beat + k, linear in between), shifted by the dancer's timing habit and per-beat
//   jitter, so each move speeds up and slows down with the music.
// - Joins: where one move ends and the next begins their poses differ a little; the
//   difference (per joint, and the root's lift) is carried into the new move and faded out
//   over half a beat with a smoothstep, so the motion passes through the join instead of
//   jumping or stopping.
// - Amplitude: each joint's motion is scaled about the move's first pose by the step's
//   amplitude (rotation angles scaled), the root's travel by the same factor.
// - Root: the dancer's heading and floor position carry from move to move (turns add up,
//   travel accumulates); the height puts the lowest point of the feet on the floor plus the
//   move's lift (jumps).
// - Carriage and noise: the dancer's lean, shoulder and head set, and slow (0.3–1.5 Hz)
//   capture-like noise of a fraction of a degree on every joint.
// - Feet: motion/foot_plant.hpp then locks each foot where it bears weight.
#pragma once

#include "dancenet/motion/motion.hpp"
#include "dancenet/synth/choreography.hpp"

namespace dancenet::synth {

// The choreography on the plan's beats at `fps` frames per second, covering
// plan.duration_s, on motion::smpl_skeleton() (beats = plan.beats).
motion::Motion perform(const Choreography& choreography, const MoveLibrary& library, const SongPlan& plan,
                       float fps, SynthRng& rng);

}  // namespace dancenet::synth
