// What each synthetic style is musically, in one table: the plan's tempo, meter, swing, mode
// and chords (score.cpp), the grooves and arranging habits (arrange.cpp) and the oscillator
// timbres (render.cpp). Private to the synth module; the General MIDI instruments a style
// draws from are in instruments.cpp.
#pragma once

#include "dancenet/synth/style.hpp"

#include <string>
#include <vector>

namespace dancenet::synth {

// One bar of each part, one character per sixteenth: 'X' accent, 'x' normal, 'o' ghost,
// '.' rest; an empty string is a part the style does not play (the `{}` lets a row of the
// table leave it out).
struct Groove {
  std::string kick{}, snare{}, clap{}, hat{}, open_hat{}, rim{}, conga{}, shaker{}, bass{}, chords{}, lead{};
  bool pad_chords = false;     // chords held for the whole bar (under the rhythm part)
  bool arpeggio = false;       // the chord rhythm plays one chord tone per hit, cycling upwards
  double time_jitter_s = 0;    // humanisation: timing spread of non-kick notes
  double snare_late_s = 0;     // laid-back snare
};

// Which notes of the bar the bass plays a fifth above the chord root instead of the root.
enum class BassFifths { Never, OddBars, OddBeats };

// The oscillator renderer's waveforms: band-limited saw and square, triangle, a distorted
// saw (guitar), and harmonic sums for piano (decaying upper harmonics), organ and sine.
enum class Osc { Sine, Saw, Square, Triangle, Piano, Organ, Guitar };

struct Timbre {
  double kick_decay_s, kick_sweep_hz;
  Osc bass; double bass_cutoff_hz;
  Osc chords; double chord_attack_s, chord_cutoff_hz;
  Osc lead; double lead_vibrato;  // vibrato depth as a frequency ratio
  double hat_decay_s;
};

struct StyleMusic {
  // The song plan.
  double bpm_lo, bpm_hi;       // tempo drawn uniformly in this range
  double p_three;              // probability of 3/4 (else 4/4)
  double swing_lo, swing_hi;   // off-beat eighth position within the beat: 0.5 straight
  bool minor_likely;           // minor key with probability 0.75 (else 0.25)
  std::vector<std::vector<int>> progressions;  // scale degrees, one chord per bar
  // The arrangement.
  std::vector<Groove> grooves;  // one per meter the style plays, its bar 4·meter sixteenths long
  int chord_voices;             // chord tones stacked in thirds from the root
  BassFifths bass_fifths;
  int fill_tom_sixteenths;      // a section's closing fill: this many toms, then a beat of snares
  // The oscillator sound.
  Timbre timbre;

  // The groove whose bar is `meter` beats long, else the style's first.
  const Groove& groove(int meter) const {
    for (const Groove& g : grooves)
      if (g.kick.size() == size_t(4 * meter)) return g;
    return grooves.front();
  }
};

// The style's row of the table; throws std::runtime_error for a value outside the enum.
const StyleMusic& style_music(Style style);

}  // namespace dancenet::synth
