// generate_song_file: a song file to a dance file, checks first so a typo costs nothing.
#include "dancenet/generate/song_file.hpp"

#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/features.hpp"
#include "dancenet/core/resources.hpp"
#include "dancenet/export/export.hpp"
#include "dancenet/model/checkpoint.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/pose.hpp"

#include <filesystem>
#include <stdexcept>

namespace dancenet::generate {

namespace fs = std::filesystem;

std::string default_model_path() { return core::resource_path("data/default_model.safetensors"); }

SongFileSummary generate_song_file(const SongFileOptions& a) {
  const fs::path out(a.out);
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (!fs::is_directory(dir)) throw std::runtime_error(a.out + ": folder " + dir.string() + " does not exist");
  exporter::ExportOptions eo;
  eo.gltf.sampling = a.sampling;
  exporter::check_export(a.out, eo);

  const audio::Analysis song = audio::analyze_file(a.music);
  const audio::BeatTrack beats = audio::track_beats(song);
  if (beats.beats.size() < 2)
    throw std::runtime_error(a.music + ": no beat found (silence or music without a pulse); nothing written");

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
  exporter::export_motion(a.out, dance.motion, eo);
  return {beats.beats.size(), beats.tempo_bpm, dance.motion.frames()};
}

}  // namespace dancenet::generate
