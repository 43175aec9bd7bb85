// Bars and phrases on tracked beats: which beats are downbeats, how many beats a bar has,
// each beat's position in its bar, and the 8-count phrase starts choreographers count.
//
// A bar starts where the harmony changes (chords change on the bar more than within it),
// the bass plays and the onsets are strong. Each beat gets one score, a weighted sum of
// those three cues (each z-scored over the song); for every candidate meter m and phase φ the
// bar grid's contrast is the mean score of the beats i ≡ φ (mod m) minus that of the others,
// and the best (meter, phase) wins, 4 beats per bar preferred on a near tie.
#pragma once

#include <vector>

#include "dancenet/audio/features.hpp"

namespace dancenet::audio {

struct BarOptions {
  std::vector<int> meters = {3, 4};  // candidate beats per bar
  double prefer_four = 0.05;         // contrast bonus for 4 beats per bar (z-score units)
  double harmony_weight = 1.0;       // chroma change from the previous beat to this one
  double bass_weight = 0.5;          // bass onset (mel bands below ≈ 200 Hz) at the beat
  double onset_weight = 0.25;        // onset strength at the beat
  int bars_per_phrase = 2;           // 2 bars of 4/4: the dancer's "5, 6, 7, 8"
};

struct BarTrack {
  int beats_per_bar = 0;              // 0: too few beats (fewer than two bars of the meter)
  std::vector<int> beat_in_bar;       // per beat: 0 at a downbeat, 1, 2, ... after it
  std::vector<double> downbeats;      // seconds: the beats with beat_in_bar 0
  std::vector<int> beat_in_phrase;    // per beat: 0 at a phrase start .. bars_per_phrase·m − 1
  std::vector<double> phrase_starts;  // seconds
  double contrast = 0;                // the winning grid's contrast (z-score units): how clear
};

// The bars of `beats` (seconds, increasing, from track_beats or a user's file) in the song
// `analysis`. Beats before the first downbeat count up to it (a pickup); the phrase grid is
// the downbeat grid's one-in-bars_per_phrase subset whose starts have the most harmony
// change and onset, so a new section starts a phrase.
BarTrack track_bars(const Analysis& analysis, const std::vector<double>& beats, const BarOptions& opt = {});

}  // namespace dancenet::audio
