// Song file → dance file: the whole pipeline behind `dancenet generate` and `dancenet bench
// song`. Decode → features → beats (audio) → stage 1 key poses, stage 2 curves (dance.hpp)
// → the output format the file name asks for (export).
#pragma once

#include "dancenet/export/gltf.hpp"
#include "dancenet/generate/dance.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace dancenet::generate {

struct SongFileOptions {
  std::string music;       // WAV, FLAC, OGG or MP3, any rate
  std::string model;       // checkpoint with both stages; empty: default_model_path()
  std::string out;         // .glb, .gltf, .fbx, .bvh, .json or .png (exporter::export_formats)
  std::string start_pose;  // motion file whose first frame starts the dance; empty: by seed
  exporter::Sampling sampling = exporter::Sampling::linear;  // glTF/FBX keys; curves: .glb/.gltf/.fbx only
  uint64_t seed = 0;
  int fps = 30;
  float variation = DanceOptions{}.variation;
  bool knot_slopes = DanceOptions{}.knot_slopes;  // curve slopes from the knots (DanceOptions)
  bool plant_feet = DanceOptions{}.plant_feet;    // feet planted by IK where they bear weight
  double tempo_bpm = 0;    // > 0: the beats are tracked at this tempo (audio::BeatOptions::bpm)
  std::string beats_file;  // not empty: the dance's beats are these (audio::read_beats_file)
  // When set, the dance goes here instead of to `out`'s format (`dancenet generate
  // --character` puts it on a character); the caller has checked `out`.
  std::function<void(const motion::Motion&)> write;
};

struct SongFileSummary {
  size_t beats = 0;
  double tempo_bpm = 0;
  int frames = 0;
};

// The default model: data/default_model.safetensors of the source tree this was built from.
std::string default_model_path();

// Writes options.out (atomically; nothing on failure). The output path and its format's
// options are checked before the song is read. Throws std::runtime_error naming the input
// and the problem: a missing folder, an unknown format or an option it cannot honour,
// unreadable music, no beats, a bad beats file or one with beats past the song's end, a wrong
// or missing model, a start pose off the SMPL skeleton. Warns on stderr when the tracker is
// unsure of the beat (BeatTrack::confidence).
SongFileSummary generate_song_file(const SongFileOptions& options);

}  // namespace dancenet::generate
