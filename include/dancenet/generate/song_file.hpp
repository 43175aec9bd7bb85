// Song file → dance file: the whole pipeline behind `dancenet generate` and `dancenet bench
// song`. Decode → features → beats (audio) → stage 1 key poses, stage 2 curves (dance.hpp)
// → the output format the file name asks for (export).
#pragma once

#include "dancenet/audio/beats.hpp"
#include "dancenet/export/gltf.hpp"
#include "dancenet/export/video.hpp"
#include "dancenet/generate/dance.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace dancenet::audio {
struct BarModel;  // audio/bars.hpp
}

namespace dancenet::generate {

struct SongFileOptions {
  std::string music;       // WAV, FLAC, OGG or MP3, any rate
  std::string model;       // checkpoint with both stages; empty: default_model_path()
  std::string out;         // .glb, .gltf, .fbx, .bvh, .json, .png, .html, .mp4 or .gif (exporter::export_formats)
  std::string start_pose;  // motion file whose first frame starts the dance; empty: by seed
  exporter::Sampling sampling = exporter::Sampling::linear;  // glTF/FBX keys; curves: .glb/.gltf/.fbx only
  uint64_t seed = 0;
  int fps = 30;
  float variation = DanceOptions{}.variation;
  bool knot_slopes = DanceOptions{}.knot_slopes;  // curve slopes from the knots (DanceOptions)
  bool plant_feet = DanceOptions{}.plant_feet;    // feet planted by IK where they bear weight
  double tempo_bpm = 0;    // kMinTempoBpm..kMaxTempoBpm: the beats are tracked at this tempo; 0: estimated
  std::string beats_file;  // not empty: the dance's beats are these (audio::read_beats_file)
  // Not empty: the bars of a web player page (.html) or a dance file (.json: "bars", "phrases")
  // by this bar model file (audio::read_bar_model, `dancenet fit-bars --model`); the other
  // outputs mark no bars and refuse it. Empty: the shipped model.
  std::string bar_model;
  exporter::VideoOptions video;  // .mp4 / .gif: size, seconds, progress; music: `music` when empty
  // When set, the dance goes here instead of to `out`'s format (`dancenet generate
  // --character` puts it on a character); the caller has checked `out`.
  std::function<void(const motion::Motion&)> write;
};

// The tempi a user may give (`generate --tempo`, the C API's options.tempo_bpm).
inline constexpr double kMinTempoBpm = audio::kMinGivenBpm, kMaxTempoBpm = audio::kMaxGivenBpm;

struct SongFileSummary {
  size_t beats = 0;
  double tempo_bpm = 0;
  int frames = 0;
  double beat_confidence = 0;  // the tracker's BeatTrack::confidence; 1 for the user's beats
};

// The default model: data/default_model.safetensors of the installed tree this runs from, else
// of the source tree it was built from (core::resource_path).
std::string default_model_path();

// Writes options.out (atomically; nothing on failure). The output path and its format's
// options are checked before the song is read. Throws std::runtime_error naming the input
// and the problem: a missing folder, an unknown format or an option it cannot honour,
// unreadable music, no beats, a bad beats file or one with beats past the song's end, a bad bar
// model file or one for an output other than .html and .json, a wrong or missing model, a start pose off
// the SMPL skeleton. The summary carries the beat
// confidence for the caller to warn on. It is the steps below, in this order, and
// generate_dance; the C API (dancenet/dancenet.h) calls the same.
SongFileSummary generate_song_file(const SongFileOptions& options);

// Checks, before any work, that `out`'s folder exists and its format takes `sampling` (and,
// for a video, `video`: exporter::check_video).
void check_dance_output(const std::string& out, exporter::Sampling sampling, const std::string& song_file,
                        const exporter::VideoOptions& video = {});

// The checkpoint generation reads: `path`, or the default model when it is empty. Throws
// naming the file when it is missing, unreadable, or lacks one of the two stages.
model::Checkpoint load_dance_checkpoint(const std::string& path);

// options' generation settings (fps, seed, variation, slopes, feet) as DanceOptions, with the
// start pose read from options.start_pose when it is set (first frame, SMPL skeleton).
DanceOptions dance_options(const SongFileOptions& options);

// Throws std::runtime_error "tempo X BPM is not in 30..400" unless `bpm` is 0 (none given:
// the tracker estimates it) or in kMinTempoBpm..kMaxTempoBpm; NaN and infinities are not.
void check_tempo(double bpm);

// The beats a dance of `song` is made on: `*given` (a user's beat times, named `given_name` in
// messages: the beats file) when `given` is not null, checked as audio::beat_track_from_times
// checks them (increasing, at least 2, none past the song's end); else tracked (song_beats) at
// `tempo_bpm` when it is not 0 (check_tempo first). Both at once is a mistake the caller reports.
audio::BeatTrack dance_beats(const audio::Analysis& song, const std::string& song_name, double tempo_bpm,
                             const std::vector<double>* given, const std::string& given_name);

// The beats of a song's analysis (audio::track_beats with `options`). Throws naming `song` (the
// file, or what the samples are called) when fewer than 2 are found: no dance can be made.
// A library prints nothing: callers warn on BeatTrack::confidence (kLowBeatConfidence).
audio::BeatTrack song_beats(const audio::Analysis& analysis, const std::string& song,
                            const audio::BeatOptions& options = {});

// Writes `dance` to `out` as generate does (format by extension, exporter::export_motion):
// glTF keys by `sampling` (curves: the dance's own curves), the glTF asset naming the song's
// file name (`song_file`'s last component; empty: none) and tempo; a .html page embeds the song itself;
// a video with `video`, its sound `song_file` unless video.music names another; a page's bars
// by `bar_model` (nullptr: the shipped model); a .json's the dance's own (Dance::bars).
void export_dance(const std::string& out, const Dance& dance, const std::string& song_file,
                  exporter::Sampling sampling, const exporter::VideoOptions& video = {},
                  const audio::BarModel* bar_model = nullptr);

}  // namespace dancenet::generate
