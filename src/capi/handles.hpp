// What the C API's opaque handles hold, and the steps its calls share. Private to src/capi.
#pragma once

#include "dancenet/dancenet.h"

#include "dancenet/audio/bars.hpp"
#include "dancenet/audio/features.hpp"
#include "dancenet/audio/rhythm.hpp"
#include "dancenet/generate/dance.hpp"
#include "dancenet/model/checkpoint.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

struct dancenet_model {
  dancenet::model::Checkpoint checkpoint;  // both stages (generate::load_dance_checkpoint)
};

struct dancenet_dance {
  dancenet::generate::Dance dance;
  std::string song_file;           // the music file's path, for the glTF asset; empty for PCM
  std::vector<float> roots;        // T × 3
  std::vector<float> rotations;    // T × J × 4, x y z w
  std::vector<float> key_poses;    // L × J × 7 (generate::key_poses)
  double beat_confidence = 0;      // the tracker's audio::BeatTrack::confidence for its beats
  // options.bar_model's model, which found dance.bars and marks its pages; none: the shipped one.
  std::optional<dancenet::audio::BarModel> bar_model;
};

struct dancenet_rhythm {
  dancenet::audio::Rhythm rhythm;
};

namespace dancenet::capi {

// The analysis of a caller's PCM buffer (audio::pcm_to_audio, then audio::analyze); a bad
// buffer is an argument failure.
audio::Analysis analyze_pcm(const float* samples, size_t frames, int channels, double sample_rate);

// The options' tempo and beats, checked as the command line checks --tempo and --beats (a
// tempo in 30..400 or 0, not both, at most kMaxBeatsInFile beats): argument failures.
void check_beat_options(double tempo_bpm, const double* beats, size_t beat_count);

// A caller's bar model file (`dancenet fit-bars --model`): none for NULL or "", else the model,
// a missing or bad file an I/O failure naming it. Every call that takes one reads it so.
std::optional<audio::BarModel> read_bar_model_option(const char* path);

// What the C API's PCM buffers are called in messages.
inline constexpr const char* kPcmName = "PCM buffer";

}  // namespace dancenet::capi
