// A synthetic song with known beats: drums (kick, snare, hi-hat), bass and chords, at a
// given tempo and metre, optionally with leading silence, swing, a room's reverberation and noise.
//
// Used by the beat-tracker tests (ground truth for the F-measure), by `dancenet bench
// features`, and by anyone who needs music whose beats are known exactly. Deterministic
// for a given seed.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace dancenet::synth {

// The drum and bass pattern of a 4/4 bar (3/4 songs are always a waltz).
enum class Groove {
  kBackbeat,      // kick 1 & 3, snare 2 & 4, bass on every beat (pop, rock, funk)
  kFourOnFloor,   // kick on every beat, clap 2 & 4, bass on the off-beats (house, disco)
  kDembow,        // kick on every beat, snare on the 4th sixteenth of beat 1 and the 3rd of
                  // beat 2 in each half bar (reggaeton); bass on every beat
  kDrivingEighths // the backbeat's drums with the bass on every eighth note (rock)
};

struct SongSpec {
  double bpm = 120.0;
  double end_bpm = 0.0;         // 0: constant tempo; else the tempo ramps linearly in time from
                                // bpm at the first beat to end_bpm at the end (a live band's drift)
  int beats_per_bar = 4;        // 4 (see Groove) or 3 (waltz: kick 1, snare 2 & 3)
  Groove groove = Groove::kBackbeat;
  double seconds = 30.0;        // length of the music (after the leading silence)
  double leading_silence = 0.0; // seconds of silence before the first beat
  double swing = 0.5;           // where the off-beat eighth falls in the beat: 0.5 straight, 0.667 swung
  double noise_db = -INFINITY;  // white noise level relative to full scale (RMS, dBFS)
  double reverb_seconds = 0.0;  // a hall's reverberation time (RT60) for synth/reverb.hpp's
                                // add_reverberation, 0..10; 0: dry
  int sample_rate = 22050;
  uint64_t seed = 1;
};

struct GrooveSong {
  std::vector<float> samples;  // mono, in [-1, 1]
  int sample_rate = 22050;
  std::vector<double> beats;   // seconds, the quarter-note (tactus) grid of the music
};

GrooveSong make_song(const SongSpec& spec);

}  // namespace dancenet::synth
