// The onset envelope's local autocorrelation window by window (a tempogram), and the beat
// period it implies at each moment of a song whose tempo changes (a tempo step between
// sections, a ritardando, a DJ mix).
//
// Windows are Hann-weighted, mean-removed and normalised at lag 0, one a second; windows far
// quieter than the loudest (silence, a held note) are marked unused.
#pragma once

#include <vector>

#include "dancenet/audio/beats.hpp"

namespace dancenet::audio {

struct Tempogram {
  int window = 0;                        // frames per window (= its lags 0 .. window−1)
  std::vector<int> centres;              // frame at each window's centre, one a second
  std::vector<std::vector<double>> acf;  // per window: normalised autocorrelation by lag
  std::vector<bool> used;                // false: too quiet to measure a period
};

Tempogram tempogram(const std::vector<float>& onset, int window);

struct LocalTempoOptions {
  double range_octaves = 1.0;  // the path stays within this of the song's period, either way
  double jump_cost = 4.0;      // per octave of change between windows a second apart
  // A change needs two neighbouring stretches of min_windows or more, their tempi min_change
  // or more apart, each tempo's score in the other's stretch below max_held times its own.
  double min_change = 0.08;
  int min_windows = 4;
  double max_held = 0.9;
};

// The beat period (frames, per frame of the envelope) around the song's one `period`: the
// Viterbi path through the tempogram's lags within range_octaves of it, scoring each window's
// lag by its autocorrelation plus half that at twice the lag (the duple support of Ellis's
// tempo rule), weighted by estimate_tempo's log-normal prior (`prior`), less jump_cost per
// octave of change from one window to the next; interpolated between window centres. Unless
// the path shows a change (LocalTempoOptions), every frame gets `period` exactly, so a steady
// song is tracked as before.
std::vector<double> local_period(const Tempogram& tg, int frames, double period, const TempoOptions& prior,
                                 const LocalTempoOptions& opt = {});

}  // namespace dancenet::audio
