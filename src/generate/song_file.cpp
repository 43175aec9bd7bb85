// generate_song_file: a song file to a dance file, checks first so a typo costs nothing.
#include "dancenet/generate/song_file.hpp"

#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/beats_file.hpp"
#include "dancenet/audio/features.hpp"
#include "dancenet/export/export.hpp"
#include "dancenet/model/checkpoint.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/pose.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace dancenet::generate {

namespace fs = std::filesystem;

std::string default_model_path() { return std::string(DANCENET_SOURCE_DIR) + "/data/default_model.safetensors"; }

namespace {

// The dance's beats: the user's file, else tracked (at the user's tempo if given).
audio::BeatTrack song_beats(const audio::Analysis& song, const std::vector<double>& given, const SongFileOptions& a) {
  if (!given.empty()) return audio::beat_track_from_times(given, song.duration(), a.beats_file);
  audio::BeatOptions opt;
  opt.bpm = a.tempo_bpm;
  audio::BeatTrack beats = audio::track_beats(song, opt);
  if (beats.beats.size() < 2)
    throw std::runtime_error(a.music + ": no beat found (silence or music without a pulse); nothing written");
  if (beats.confidence < audio::kLowBeatConfidence)
    std::fprintf(stderr, "dancenet: warning: %s: unsure of the beat (confidence %.2f); give --tempo or --beats if the dance is off it\n",
                 a.music.c_str(), beats.confidence);
  return beats;
}

}  // namespace

SongFileSummary generate_song_file(const SongFileOptions& a) {
  const fs::path out(a.out);
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (!fs::is_directory(dir)) throw std::runtime_error(a.out + ": folder " + dir.string() + " does not exist");
  exporter::ExportOptions eo;
  eo.gltf.sampling = a.sampling;
  if (!a.write) exporter::check_export(a.out, eo);

  const std::vector<double> given = a.beats_file.empty() ? std::vector<double>{} : audio::read_beats_file(a.beats_file);
  const audio::Analysis song = audio::analyze_file(a.music);
  const audio::BeatTrack beats = song_beats(song, given, a);

  const std::string model_path = a.model.empty() ? default_model_path() : a.model;
  if (a.model.empty() && !fs::exists(model_path))
    throw std::runtime_error(model_path + ": the default model is missing; tools/train-default makes it");
  const model::Checkpoint ckpt = model::load_checkpoint(model_path);
  if (!ckpt.stage1 || !ckpt.stage2)
    throw std::runtime_error(model_path + ": a dance needs both stages, the file holds only stage " +
                             std::to_string(ckpt.stage1 ? 1 : 2));

  DanceOptions opt;
  opt.fps = float(a.fps);
  opt.seed = a.seed;
  opt.variation = a.variation;
  opt.knot_slopes = a.knot_slopes;
  opt.plant_feet = a.plant_feet;
  if (!a.start_pose.empty()) {
    const motion::Motion m = motion::read_motion(a.start_pose);
    if (m.skeleton.joints() != 24) throw std::runtime_error(a.start_pose + ": the start pose must be on the SMPL skeleton");
    opt.start_pose = motion::to_pose_vectors(m).row(0).transpose();
  }
  const Dance dance = generate_dance(ckpt, song, beats, opt);

  eo.gltf.song = fs::path(a.music).filename().string();
  eo.gltf.tempo_bpm = dance.tempo_bpm;
  eo.curves = &dance.curves;
  if (a.write)
    a.write(dance.motion);
  else
    exporter::export_motion(a.out, dance.motion, eo);
  return {beats.beats.size(), beats.tempo_bpm, dance.motion.frames()};
}

}  // namespace dancenet::generate
