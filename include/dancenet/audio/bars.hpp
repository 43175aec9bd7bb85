// Bars and phrases on tracked beats: which beats are downbeats, how many beats a bar has,
// each beat's position in its bar, and the 8-count phrase starts choreographers count.
//
// Each beat gets a few cues (bar_cues): how much the harmony changes there, how strongly the
// bass, the whole spectrum and its top half rise there, and how loud it is. A bar grid (m beats
// per bar, the first downbeat at beat φ) is scored by a template learned from songs with
// known bars (BarModel): a weight per cue and position in the bar on the cue's mean over the
// beats at that position, plus weights on how much each cue repeats every m beats. Which
// positions carry which cue is what the template learns: harmony changes and bass on the
// downbeat, the snare's backbeat on 2 and 4, a quiet beat 3 in a shuffle. The grids' scores
// are a softmax over every (m, φ); the best grid wins and its probability is the confidence.
#pragma once

#include <string>
#include <vector>

#include "dancenet/audio/features.hpp"

namespace dancenet::audio {

// The per-beat cues, in this order; each is z-scored over the song.
enum BarCue {
  kHarmonyChange,      // 1 − cosine of the mean chroma of the beat's interval and the previous one's
  kHalfBarChange,      // the same between the two intervals before the beat and the two from it
  kBassOnset,          // onset envelope (dB) of mel bands 0–2 (centred at 80–240 Hz), peak within ±2 frames
  kBassLoudnessRise,   // the same of the magnitudes 10^(dB/20): loud bass notes and kicks count most
  kOnset,              // the onset envelope over all bands (Analysis::onset)
  kHighOnset,          // onset envelope (dB) of mel bands 20–39 (above ≈ 1.9 kHz): snare, hats, cymbals
  kLevel,              // mean log-mel level over the beat's first four frames (≈ 93 ms)
  kNumBarCues
};

// The cues' names, in BarCue's order: the columns of a bar model file (bar_model_file.hpp).
inline constexpr const char* kBarCueNames[kNumBarCues] = {
    "harmony_change", "half_bar_change", "bass_onset", "bass_loudness_rise", "onset", "high_onset", "level"};

// Beats × kNumBarCues, row i the cues of beat i (z-scored over the beats).
using BarCues = Eigen::Matrix<double, Eigen::Dynamic, kNumBarCues, Eigen::RowMajor>;

// `beats` in seconds, increasing; fewer than two beats give all-zero cues.
BarCues bar_cues(const Analysis& analysis, const std::vector<double>& beats);

// One candidate meter's template: position_weights(k, c) weighs cue c's mean over the beats at
// position k of the bar (0 = the downbeat); repeat_weights(c) the correlation of cue c with
// itself m beats later; bias is added to every grid of this meter.
struct MeterTemplate {
  int beats_per_bar = 4;
  Eigen::Matrix<double, Eigen::Dynamic, kNumBarCues, Eigen::RowMajor> position_weights;  // m × cues
  Eigen::Matrix<double, 1, kNumBarCues> repeat_weights;
  double bias = 0;
};

struct BarModel {
  std::vector<MeterTemplate> meters;  // one template per meter
};

// The model fitted by `dancenet fit-bars` on the synthetic corpus and the openttd-openmsx
// MIDI pieces (bar_model.cpp says which, and how to make it again).
const BarModel& default_bar_model();

struct BarOptions {
  const BarModel* model = nullptr;  // nullptr: default_bar_model()
  int bars_per_phrase = 2;          // 2 bars of 4/4: the dancer's "5, 6, 7, 8"
};

struct BarTrack {
  int beats_per_bar = 0;              // 0: too few beats (fewer than two bars of any meter)
  std::vector<int> beat_in_bar;       // per beat: 0 at a downbeat, 1, 2, ... after it
  std::vector<double> downbeats;      // seconds: the beats with beat_in_bar 0
  std::vector<int> beat_in_phrase;    // per beat: 0 at a phrase start .. bars_per_phrase·m − 1
  std::vector<double> phrase_starts;  // seconds
  double confidence = 0;              // the winning grid's softmax probability among all grids
};

// A bar grid: m beats per bar, the first downbeat at beat `phase` (0 ≤ phase < m).
struct BarGrid {
  int beats_per_bar = 0;
  int phase = 0;
};

// Every grid the model considers for `cues` (meters with at least two bars of beats), with
// its score (log-odds up to a constant); empty when there are too few beats.
std::vector<std::pair<BarGrid, double>> score_bar_grids(const BarModel& model, const BarCues& cues);

// The best-scoring grid and its softmax probability among all of them; beats_per_bar 0 (and
// probability 0) when there are too few beats.
struct BestGrid {
  BarGrid grid;
  double probability = 0;
};
BestGrid best_bar_grid(const BarModel& model, const BarCues& cues);

// The grid's downbeats among `beats`: beats[φ], beats[φ + m], ...
std::vector<double> grid_downbeats(const std::vector<double>& beats, const BarGrid& grid);

// The bars of `beats` (seconds, increasing, from track_beats or a user's file) in the song
// `analysis`. Beats before the first downbeat count up to it (a pickup); the phrase grid is
// the downbeat grid's one-in-bars_per_phrase subset whose starts score highest as downbeats
// (the template's first row), so a new section starts a phrase.
BarTrack track_bars(const Analysis& analysis, const std::vector<double>& beats, const BarOptions& opt = {});

}  // namespace dancenet::audio
