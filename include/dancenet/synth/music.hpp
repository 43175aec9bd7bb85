// Synthetic music: the score of a song plan (every drum hit and note, humanised) and its
// rendering to a mono signal with simple synthesisers (pitch-swept sine kicks, filtered
// noise snares and hats, filtered saw/sine basses, pad/piano/organ/guitar chords, a lead).
//
// The score is kept separate from the rendering so tests can check where the notes fall
// (every kick and snare on the beat grid) independently of the audio.
#pragma once

#include "dancenet/synth/random.hpp"
#include "dancenet/synth/score.hpp"

#include <cstdint>
#include <vector>

namespace dancenet::synth {

enum class Voice { Kick, Snare, Clap, HatClosed, HatOpen, Crash, Rim, Conga, Shaker, Bass, Chord, Lead };

struct Note {
  Voice voice = Voice::Kick;
  double time_s = 0;     // onset, humanised (a few milliseconds off the grid)
  double length_s = 0;   // held length for pitched voices (drums ring out by themselves)
  float pitch = 0;       // MIDI pitch (pitched voices and congas)
  float velocity = 1;    // 0..1
  int grid_step = 0;     // sixteenth-note step from the first beat (4 per beat), before humanising
};

// Every note of the song, sorted by onset. Drums follow the style's pattern (with fills at
// section ends and a crash on each chorus); bass, chords and lead follow the plan's chords.
std::vector<Note> arrange_song(const SongPlan& plan, SynthRng& rng);

// Renders the notes to `plan.duration_s` seconds of mono audio in [-1, 1] at `sample_rate`
// (8000..96000 Hz). `noise_seed` seeds the noise of the drums, so the output is a pure
// function of its arguments.
// The master stage both renderers end with: optional soft saturation (tanh of `drive` times
// the signal over its peak; 0: none), a 5 ms fade-in and a fade-out of min(n/4, 0.5 s), then
// the peak scaled to 0.89 (−1 dBFS).
std::vector<float> master(const std::vector<double>& mix, int sample_rate, double drive);

std::vector<float> render_song(const SongPlan& plan, const std::vector<Note>& notes,
                               int sample_rate, uint64_t noise_seed);

}  // namespace dancenet::synth
