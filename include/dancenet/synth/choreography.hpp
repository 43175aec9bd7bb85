// The choreographer of the synthetic corpus: which move a dancer dances from which beat of a
// song. A choreography is not a lookup from the music: it is drawn from a probabilistic
// grammar, so one song has many valid dances (one per random stream), and a model trained on
// the corpus has to learn a distribution, not a function.
//
// The grammar, per song plan (synth/score.hpp):
// - Phrases of two bars (8 counts in 4/4, 6 in 3/4) are filled with moves of 1 or 2 beats.
//   Within a section the phrases follow A A' B A (A' is A with one move redrawn or the whole
//   phrase mirrored); a section that comes back (the second chorus) reuses its phrases with
//   variation, as dancers repeat their chorus routine.
// - Each next move is drawn with probability ∝ style weight² × habit × share × exp(−cost)
//   (share: real and authored moves split the draws evenly, whatever their counts), where the
//   cost adds: the pose distance between the end of the previous move and the start of the
//   candidate (a motion graph: moves join where their poses agree), the mismatch between the
//   move's natural tempo and the song's, between its energy and the section's (intro and
//   breaks dance small, choruses big), and how far it would carry the dancer from home.
//   The first move of a section and of a phrase after a fill prefers accented moves.
// - Dancer habits, drawn once per dance: a handful of favourite moves danced more often,
//   an amplitude (0.85–1.15 of the moves' size, varied per move by ±10 %), a timing habit
//   (−30 … +30 ms after the beat, ±8 ms per beat), a carriage (lean −5…8°, shoulders
//   ±6°, elbows bent 0…15° more, a level of 0…18° knee bend, head tilt ±6°) and a little capture-like noise (synth/perform.hpp applies the last three).
#pragma once

#include "dancenet/synth/move.hpp"
#include "dancenet/synth/random.hpp"
#include "dancenet/synth/score.hpp"

#include <string>
#include <vector>

namespace dancenet::synth {

// Every move the choreographer may use, each as it is and mirrored (even index: as made,
// the odd one after it: its mirror image). Built once per process and source.
struct MoveLibrary {
  std::vector<Move> moves;
};
// Where moves come from: cut from real capture (shipped_real_moves, the default: its dances
// have the motion statistics of real dance, docs/synth.md), authored (authored_moves), or both.
enum class MoveSource { All, Real, Authored };
MoveSource parse_move_source(const std::string& name);  // "all", "real", "authored"; throws otherwise
const char* move_source_name(MoveSource source);
const MoveLibrary& move_library(MoveSource source = MoveSource::Real);

// One move placed on the song: `move` indexes MoveLibrary::moves.
struct Step {
  int move = 0;
  int first_beat = 0;     // the beat index it starts on; it spans moves[move].beats beats
  float amplitude = 1;    // scale of its motion about its first pose
};

struct DancerHabits {
  double lag_s = 0;        // the dancer's constant timing offset (positive: behind the beat)
  double jitter_s = 0.008; // per-beat timing spread
  // Carriage: spine lean, shoulder set (up positive), extra elbow bend, the level the dancer
  // dances at (knee bend, hips and ankles balancing it), head tilt.
  float lean_deg = 0, shoulder_deg = 0, elbow_deg = 0, knee_deg = 0, head_tilt_deg = 0;
  float noise_deg = 0.6f;  // amplitude of the slow capture-like noise on every joint
};

struct Choreography {
  std::vector<Step> steps;  // in order, covering every beat of the plan
  DancerHabits habits;
};

// Draws a dance for `plan` from `rng` (throws std::runtime_error when the plan has no beats).
Choreography choreograph(const SongPlan& plan, const MoveLibrary& library, SynthRng& rng);

}  // namespace dancenet::synth
