// `dancenet prepare`: a dataset folder → the training-pair cache (cache.hpp).
//
// Per pair: decode the music and compute its frame features (audio module), take its
// beats, read the dance (motion module) and turn it into pose vectors; the beats inside
// the dance become key frames (each beat time rounded to the nearest frame, as the curve
// fit does), the key poses are the pose vectors at those frames, the curve targets are the
// motion module's Hermite fit between consecutive key frames, and the per-beat and
// per-interval features are pooled at the beat times. The beats are the pair's written
// ones where it has them (synth: beats/<id>.json; at least 2, finite, strictly increasing,
// inside the music, else the pair is skipped), otherwise the audio beat tracker's; where
// both exist the tracker is still run and scored against the written beats (F-measure,
// ±70 ms), as a diagnostic.
//
// Resumable: each finished pair is written as a one-song part file (or a skip record) in
// CACHE.parts/, keyed by the pair's name and its files' sizes and modification times; a
// rerun reuses them and only does the rest. The final cache is written atomically, then
// the parts folder is removed.
#pragma once

#include "dancenet/data/cache.hpp"
#include "dancenet/data/discover.hpp"
#include "dancenet/data/progress.hpp"
#include "dancenet/motion/hermite.hpp"

#include <string>
#include <vector>

namespace dancenet::data {

struct PrepareOptions {
  Format format = Format::kSynth;
  std::string root, out;
  WindowSpec window;
  double test_fraction = 0.1;
  int subwindows = 4;
  motion::FitMethod fit = motion::FitMethod::kThirds;  // the curve targets (motion/hermite.hpp)
  // The music may end this much before the dance ends (decoder padding, rounding); a
  // shorter music file is a mismatched pair.
  double length_tolerance_s = 0.5;
  Progress::Mode progress = Progress::Mode::kAuto;
  bool keep_parts = false;  // keep CACHE.parts/ after success (tests, debugging)
};

// Why a pair was left out.
struct Skip {
  std::string file, reason;
};

struct PrepareSummary {
  int pairs = 0;           // pairs found
  int prepared = 0;        // in the cache
  int reused = 0;          // of those, taken from an earlier interrupted run's parts
  std::vector<Skip> skipped;  // pairs and unpaired files left out (each with a reason)
  int train_songs = 0, test_songs = 0, windows = 0, beats = 0;
  double mean_beat_f_measure = -1;  // tracker vs written beats, mean over songs that have them; −1: none
  nlohmann::json to_json() const;
};

// Prepares one pair (paths relative to `root`). Throws std::runtime_error with the reason
// when the pair must be skipped (corrupt file, no beats, bad written beats — the message
// names the beats file —, music shorter than the dance, ...).
SongData prepare_pair(const PairSource& pair, const PrepareOptions& options);

// The whole dataset: discovery, every pair (resuming from parts), assembly, the cache.
// Skips are printed as warnings on stderr as they happen. Throws when nothing usable is
// left (no pair prepared) or on an I/O failure of the cache itself.
PrepareSummary prepare_dataset(const PrepareOptions& options);

}  // namespace dancenet::data
