// Song file → dance file: the whole pipeline behind `dancenet generate` and `dancenet bench
// song`. Decode → features → beats (audio) → stage 1 key poses, stage 2 curves (dance.hpp)
// → the output format the file name asks for (export).
#pragma once

#include "dancenet/export/gltf.hpp"
#include "dancenet/generate/dance.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

namespace dancenet::generate {

struct SongFileOptions {
  std::string music;       // WAV, FLAC, OGG or MP3, any rate
  std::string model;       // checkpoint with both stages; empty: default_model_path()
  std::string out;         // .glb, .gltf, .bvh, .json or .png (exporter::export_formats)
  std::string start_pose;  // motion file whose first frame starts the dance; empty: by seed
  exporter::Sampling sampling = exporter::Sampling::linear;  // glTF keys; curves: .glb/.gltf only
  uint64_t seed = 0;
  int fps = 30;
  float variation = DanceOptions{}.variation;
  bool knot_slopes = DanceOptions{}.knot_slopes;  // curve slopes from the knots (DanceOptions)
  bool plant_feet = DanceOptions{}.plant_feet;    // feet planted by IK where they bear weight
};

struct SongFileSummary {
  size_t beats = 0;
  double tempo_bpm = 0;
  int frames = 0;
};

// The default model: data/default_model.safetensors of the installed tree this runs from, else
// of the source tree it was built from (core::resource_path).
std::string default_model_path();

// Writes options.out (atomically; nothing on failure). The output path and its format's
// options are checked before the song is read. Throws std::runtime_error naming the input
// and the problem: a missing folder, an unknown format or an option it cannot honour,
// unreadable music, no beats, a wrong or missing model, a start pose off the SMPL skeleton.
SongFileSummary generate_song_file(const SongFileOptions& options);

}  // namespace dancenet::generate
