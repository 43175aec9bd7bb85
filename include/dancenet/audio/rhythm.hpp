// A song's rhythm in one call: its beats (tracked, tracked at a given tempo, or a user's) with
// their bars and 8-count phrases. What `dancenet beats --json` and `dancenet features` report,
// and the C API's dancenet_rhythm and Python's dancenet.rhythm return.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dancenet/audio/bars.hpp"
#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/features.hpp"

namespace dancenet::audio {

// What a caller reads before the song (a user's beats, a bar model file) is held here, so the
// options are checked before the analysis and then passed as they are.
struct RhythmOptions {
  double bpm = 0;                           // BeatOptions::bpm: track at this tempo; 0: estimate it
  std::optional<std::vector<double>> beats; // these beats, not tracked ones (bpm is then not read;
                                            // the callers refuse both)
  std::string beats_name = "beats";         // what the given beats are called in messages (their file)
  std::optional<BarModel> bar_model;        // none: default_bar_model()
};

struct Rhythm {
  BeatTrack beats;  // a song without a pulse has none (and no bars)
  BarTrack bars;
};

// Given beats are checked as beat_track_from_times checks them (std::runtime_error naming
// opt.beats_name: not increasing, fewer than 2, past the song's end); a tempo outside
// kMinGivenBpm..kMaxGivenBpm throws as track_beats does.
Rhythm track_rhythm(const Analysis& song, const RhythmOptions& opt = {});

}  // namespace dancenet::audio
