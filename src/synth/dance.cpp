// A song plan's synthetic dance: choreograph, perform, plant the feet (see dance.hpp).
#include "dancenet/synth/dance.hpp"

#include "dancenet/synth/choreography.hpp"
#include "dancenet/motion/foot_plant.hpp"
#include "dancenet/synth/perform.hpp"

namespace dancenet::synth {

Dance synthesise_dance(const SongPlan& plan, SynthRng& rng, float fps, MoveSource source) {
  const MoveLibrary& lib = move_library(source);
  const Choreography c = choreograph(plan, lib, rng);
  Dance d;
  d.motion = perform(c, lib, plan, fps, rng);
  motion::plant_feet(d.motion);
  d.beat_moves.assign(plan.beats.size(), "");
  for (const Step& s : c.steps)
    if (s.first_beat < int(d.beat_moves.size())) d.beat_moves[s.first_beat] = lib.moves[s.move].name;
  return d;
}

}  // namespace dancenet::synth
