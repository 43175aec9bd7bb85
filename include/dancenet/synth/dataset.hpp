// The synthetic dance dataset: songs of every style with their dances, written to a folder
// that `dancenet prepare --format synth` reads. Layout (docs/synth.md):
//   DIR/index.json             what was made (seed, options) and one entry per song
//   DIR/music/<id>.wav         the song, mono PCM16
//   DIR/motion/<id>.json       a dance, PhantomDance JSON (30 fps); with several dances per
//                              song, <id> = synth_00042 (dance 0), synth_00042_d1, ... all on
//                              the same music/synth_00042.wav
//   DIR/beats/<id>.json        true beats, downbeats, tempo, meter, style, sections, moves
//   DIR/vocabulary.json        every style's key poses (local rotations), for style checks
// The same options give byte-identical files, whatever the number of threads.
#pragma once

#include "dancenet/synth/dance.hpp"
#include "dancenet/synth/instruments.hpp"
#include "dancenet/synth/music.hpp"
#include "dancenet/synth/score.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace dancenet::synth {

struct SynthOptions {
  int songs = 100;          // 1..100000
  double seconds = 30;      // length of each song, 4..600 s
  uint64_t seed = 1;
  int sample_rate = 22050;  // of the WAV files
  float fps = 30;           // of the dances (PhantomDance's rate)
  int dances_per_song = 1;  // 1..16: each another valid dance drawn for the same music
  InstrumentMix instruments = InstrumentMix::Mixed;  // who plays: General MIDI, oscillators or both
  std::string soundfont;    // General MIDI soundfont; "" = default_soundfont()
  MoveSource moves = MoveSource::Real;  // which moves the dances are made of
};

struct SynthSong {
  std::string id;           // "synth_00042"
  SongPlan plan;
  std::vector<Note> notes;
  Instruments instruments;  // who plays this song
  std::vector<float> audio; // plan.duration_s seconds at options.sample_rate
  std::vector<Dance> dances;  // options.dances_per_song dances of the same music
};

// Song `index` of the dataset (its style cycles through kAllStyles, so every style gets an
// equal share). A pure function of (options, index).
SynthSong make_synth_song(const SynthOptions& options, int index);

// Makes every song (in parallel across songs) and writes the folder. Each file is written
// to a temporary name and renamed; index.json is written last, so a folder with an
// index.json is complete. `progress(done, total)` is called after each song (from one
// thread at a time). Throws std::runtime_error naming the folder or option on failure.
void write_synth_dataset(const std::string& dir, const SynthOptions& options,
                         const std::function<void(int, int)>& progress = {});

}  // namespace dancenet::synth
