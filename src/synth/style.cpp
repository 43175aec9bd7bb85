// The synthetic dataset's styles: their names, and the one table of what each is musically
// (style_music.hpp), so the plan, the arrangement and the oscillator sound of a style are
// read from the same row.
#include "dancenet/synth/style.hpp"

#include "style_music.hpp"

#include <stdexcept>

namespace dancenet::synth {

const char* style_name(Style style) {
  switch (style) {
    case Style::House: return "house";
    case Style::HipHop: return "hiphop";
    case Style::PopRock: return "poprock";
    case Style::Waltz: return "waltz";
    case Style::Latin: return "latin";
    case Style::Ballad: return "ballad";
  }
  throw std::runtime_error("unknown style value");
}

Style parse_style(const std::string& name) {
  for (Style s : kAllStyles)
    if (name == style_name(s)) return s;
  throw std::runtime_error("unknown style '" + name +
                           "' (expected house, hiphop, poprock, waltz, latin or ballad)");
}

// Tempo ranges follow the usual ones of each genre (house ~120-130, boom-bap hip-hop 80-100,
// ...), clipped to the 80-160 BPM the dataset promises. Rows in the order of kAllStyles.
const StyleMusic& style_music(Style style) {
  // Function-local, so no other file's static initialiser can read it before it exists.
  static const StyleMusic table[kStyleCount] = {
      // house: four-on-the-floor, claps on 2 and 4, off-beat open hats and bass; saw stabs over a pad.
      {.bpm_lo = 118, .bpm_hi = 130, .p_three = 0.0, .swing_lo = 0.5, .swing_hi = 0.54, .minor_likely = true,
       .progressions = {{0, 5, 2, 6}, {0, 0, 5, 6}, {0, 3, 4, 3}},
       .grooves = {{.kick = "X...X...X...X...", .clap = "....X.......X...", .hat = "o.x.o.x.o.x.o.x.",
                    .open_hat = "..x...x...x...x.", .bass = "..x...x...x...x.", .chords = "...x..x....x..x.",
                    .lead = "x..x..x.x..x..x.", .pad_chords = true, .time_jitter_s = 0.003}},
       .chord_voices = 3, .bass_fifths = BassFifths::Never, .fill_tom_sixteenths = 0,
       .timbre = {0.22, 160, Osc::Saw, 700, Osc::Saw, 0.004, 2200, Osc::Saw, 0.0, 0.035}},
      // hiphop: boom-bap kick, laid-back snare, swung hats; long 808-like kick, sine sub, piano.
      {.bpm_lo = 80, .bpm_hi = 100, .p_three = 0.0, .swing_lo = 0.58, .swing_hi = 0.66, .minor_likely = true,
       .progressions = {{1, 4, 0, 0}, {0, 5, 3, 4}, {0, 3, 0, 6}},
       .grooves = {{.kick = "X.....x...x..o..", .snare = "....X.......X...", .hat = "x.x.x.x.x.x.x.x.",
                    .bass = "x.....x...x.....", .chords = "x.......x.......", .lead = "x...x.x.....x...",
                    .time_jitter_s = 0.007, .snare_late_s = 0.012}},
       .chord_voices = 4, .bass_fifths = BassFifths::Never, .fill_tom_sixteenths = 0,
       .timbre = {0.45, 110, Osc::Sine, 400, Osc::Piano, 0.003, 3000, Osc::Triangle, 0.004, 0.05}},
      // poprock: kick 1 and 3, snare 2 and 4, straight eighths, tom fills; distorted power chords.
      {.bpm_lo = 105, .bpm_hi = 160, .p_three = 0.0, .swing_lo = 0.5, .swing_hi = 0.52, .minor_likely = false,
       .progressions = {{0, 4, 5, 3}, {0, 3, 4, 4}, {5, 3, 0, 4}},
       .grooves = {{.kick = "X.......X.x.....", .snare = "....X.......X...", .hat = "x.x.x.x.x.x.x.x.",
                    .bass = "x.x.x.x.x.x.x.x.", .chords = "x.......x.x.x...", .lead = "x.x.x...x...x.x.",
                    .time_jitter_s = 0.004}},
       .chord_voices = 3, .bass_fifths = BassFifths::Never, .fill_tom_sixteenths = 4,
       .timbre = {0.18, 150, Osc::Saw, 900, Osc::Guitar, 0.003, 2500, Osc::Square, 0.006, 0.045}},
      // waltz: oom-pah-pah, the bass alternating root and fifth bar by bar; piano, sine lead.
      {.bpm_lo = 90, .bpm_hi = 150, .p_three = 1.0, .swing_lo = 0.5, .swing_hi = 0.5, .minor_likely = false,
       .progressions = {{0, 3, 4, 0}, {0, 0, 4, 4}, {0, 5, 1, 4}},
       .grooves = {{.kick = "X...........", .snare = "....o...o...", .hat = "x...x...x...", .bass = "x...........",
                    .chords = "....x...x...", .lead = "x...x...x.x.", .pad_chords = true, .time_jitter_s = 0.005}},
       .chord_voices = 3, .bass_fifths = BassFifths::OddBars, .fill_tom_sixteenths = 0,
       .timbre = {0.15, 120, Osc::Triangle, 600, Osc::Piano, 0.003, 3500, Osc::Sine, 0.008, 0.03}},
      // latin: kick on every beat, dembow rim, congas, shaker, a bass alternating beat by beat.
      {.bpm_lo = 92, .bpm_hi = 125, .p_three = 0.0, .swing_lo = 0.5, .swing_hi = 0.53, .minor_likely = true,
       .progressions = {{0, 3, 4, 0}, {0, 6, 5, 4}, {0, 3, 6, 2}},
       .grooves = {{.kick = "X...x...X...x...", .rim = "...x..x....x..x.", .conga = "..x.x..x..x.x..x",
                    .shaker = "xoxoxoxoxoxoxoxo", .bass = "x..x..x.x..x..x.", .chords = "x.xx.x.x.xx.x.x.",
                    .lead = "x..x..x...x.x...", .time_jitter_s = 0.005}},
       .chord_voices = 3, .bass_fifths = BassFifths::OddBeats, .fill_tom_sixteenths = 0,
       .timbre = {0.2, 130, Osc::Square, 500, Osc::Piano, 0.002, 3500, Osc::Triangle, 0.005, 0.03}},
      // ballad, in 4/4 or 3/4: soft kick, cross-stick, arpeggiated chords over an organ pad.
      {.bpm_lo = 80, .bpm_hi = 96, .p_three = 0.35, .swing_lo = 0.5, .swing_hi = 0.56, .minor_likely = false,
       .progressions = {{0, 5, 3, 4}, {0, 2, 3, 4}, {5, 3, 0, 4}},
       .grooves = {{.kick = "X.......x.......", .hat = "x.x.x.x.x.x.x.x.", .rim = "....x.......x...",
                    .bass = "x.......x.......", .chords = "x.x.x.x.x.x.x.x.", .lead = "x.....x.x...x...",
                    .pad_chords = true, .arpeggio = true, .time_jitter_s = 0.006, .snare_late_s = 0.006},
                   {.kick = "X...........", .hat = "x.x.x.x.x.x.", .rim = "........x...", .bass = "x...........",
                    .chords = "x.x.x.x.x.x.", .lead = "x.....x.x...", .pad_chords = true, .arpeggio = true,
                    .time_jitter_s = 0.006, .snare_late_s = 0.006}},
       .chord_voices = 4, .bass_fifths = BassFifths::Never, .fill_tom_sixteenths = 0,
       .timbre = {0.3, 100, Osc::Sine, 350, Osc::Organ, 0.08, 2000, Osc::Sine, 0.01, 0.06}},
  };
  const int i = static_cast<int>(style);
  if (i < 0 || i >= kStyleCount) throw std::runtime_error("unknown style value");
  return table[i];
}

}  // namespace dancenet::synth
