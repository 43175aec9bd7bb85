// The options by which `dancenet beats` and `dancenet features` choose a song's beats and bars
// (--tempo BPM | --beats FILE, --bar-model FILE), and the rhythm they then give.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "dancenet/audio/rhythm.hpp"

namespace dancenet::cli {

struct RhythmArgs {
  double tempo = 0;        // track at this tempo (BPM); 0: estimate it
  std::string beats_file;  // not empty: these beats (audio::read_beats_file), not tracked ones
  std::string bar_model;   // not empty: this bar model file (audio::read_bar_model)
};

// Adds --tempo, --beats (excluding each other) and --bar-model to `sub`.
void add_rhythm_options(CLI::App& sub, RhythmArgs& args);

// The options with the files they name read and checked, before the song is analysed (a bad
// file fails fast).
audio::RhythmOptions read_rhythm_options(const RhythmArgs& args);

// audio::track_rhythm with `opt`; tracked beats warn on stderr, naming `music`, when none is
// found or the tracker is unsure.
audio::Rhythm song_rhythm(const audio::Analysis& song, const std::string& music, const audio::RhythmOptions& opt);

}  // namespace dancenet::cli
