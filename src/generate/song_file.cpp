// generate_song_file: a song file to a dance file, checks first so a typo costs nothing.
#include "dancenet/generate/song_file.hpp"

#include "dancenet/audio/bar_model_file.hpp"
#include "dancenet/audio/bars.hpp"
#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/beats_file.hpp"
#include "dancenet/audio/features.hpp"
#include "dancenet/core/resources.hpp"
#include "dancenet/core/text.hpp"
#include "dancenet/export/export.hpp"
#include "dancenet/model/checkpoint.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/pose.hpp"

#include <filesystem>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace dancenet::generate {

namespace fs = std::filesystem;

std::string default_model_path() { return core::resource_path("data/default_model.safetensors"); }

void check_dance_output(const std::string& out_path, exporter::Sampling sampling, const std::string& song_file,
                        const exporter::VideoOptions& video) {
  const fs::path out(out_path);
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (!fs::is_directory(dir)) throw std::runtime_error(out_path + ": folder " + dir.string() + " does not exist");
  exporter::ExportOptions eo;
  eo.gltf.sampling = sampling;
  eo.player.music = song_file;
  eo.video = video;
  exporter::check_export(out_path, eo);
}

model::Checkpoint load_dance_checkpoint(const std::string& path) {
  const std::string model_path = path.empty() ? default_model_path() : path;
  if (path.empty() && !fs::exists(model_path))
    throw std::runtime_error(model_path + ": the default model is missing; tools/train-default makes it");
  model::Checkpoint ckpt = model::load_checkpoint(model_path);
  if (!ckpt.stage1 || !ckpt.stage2)
    throw std::runtime_error(model_path + ": a dance needs both stages, the file holds only stage " +
                             std::to_string(ckpt.stage1 ? 1 : 2));
  return ckpt;
}

DanceOptions dance_options(const SongFileOptions& a) {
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
  return opt;
}

void check_tempo(double bpm) {
  if (bpm == 0 || (bpm >= kMinTempoBpm && bpm <= kMaxTempoBpm)) return;
  std::ostringstream m;
  m << "tempo " << bpm << " BPM is not in " << kMinTempoBpm << ".." << kMaxTempoBpm;
  throw std::runtime_error(m.str());
}

audio::BeatTrack dance_beats(const audio::Analysis& song, const std::string& song_name, double tempo_bpm,
                             const std::vector<double>* given, const std::string& given_name) {
  if (given) return audio::beat_track_from_times(*given, song.duration(), given_name);
  check_tempo(tempo_bpm);
  audio::BeatOptions tracking;
  tracking.bpm = tempo_bpm;
  return song_beats(song, song_name, tracking);
}

audio::BeatTrack song_beats(const audio::Analysis& song, const std::string& name, const audio::BeatOptions& opt) {
  audio::BeatTrack beats = audio::track_beats(song, opt);
  if (beats.beats.size() < 2)
    throw std::runtime_error(name + ": no beat found (silence or music without a pulse); nothing written");
  return beats;
}

void export_dance(const std::string& out, const Dance& dance, const std::string& song_file, exporter::Sampling sampling,
                  const exporter::VideoOptions& video, const audio::BarModel* bar_model) {
  exporter::ExportOptions eo;
  eo.video = video;
  if (eo.video.music.empty()) eo.video.music = song_file;
  eo.gltf.sampling = sampling;
  eo.gltf.song = fs::path(song_file).filename().string();
  eo.gltf.tempo_bpm = dance.tempo_bpm;
  eo.curves = &dance.curves;
  eo.player.music = song_file;
  eo.player.bar_model = bar_model;
  eo.bars = dance.bars;
  exporter::export_motion(out, dance.motion, eo);
}

SongFileSummary generate_song_file(const SongFileOptions& a) {
  exporter::VideoOptions video = a.video;
  if (video.music.empty()) video.music = a.music;
  check_tempo(a.tempo_bpm);
  if (!a.write) check_dance_output(a.out, a.sampling, a.music, video);
  const std::vector<double> given = a.beats_file.empty() ? std::vector<double>{} : audio::read_beats_file(a.beats_file);
  // Only a web player page and a dance file mark bars; a model for any other output is a
  // mistake, not a no-op.
  std::optional<audio::BarModel> bar_model;
  if (!a.bar_model.empty()) {
    const std::string ext = core::lower_extension(a.out);
    if (a.write || (ext != ".html" && ext != ".json"))
      throw std::runtime_error(a.bar_model + ": a bar model marks the bars of a web player page (.html) or a dance "
                               "file (.json), not of '" + a.out + "'");
    bar_model = audio::read_bar_model(a.bar_model);
  }
  const audio::Analysis song = audio::analyze_file(a.music);
  // The user's beats, or tracked ones (at the user's tempo if given); before the model: no
  // pulse, no load.
  const audio::BeatTrack beats = dance_beats(song, a.music, a.tempo_bpm, a.beats_file.empty() ? nullptr : &given, a.beats_file);
  const model::Checkpoint ckpt = load_dance_checkpoint(a.model);
  DanceOptions options = dance_options(a);
  options.bar_model = bar_model ? &*bar_model : nullptr;
  const Dance dance = generate_dance(ckpt, song, beats, options);
  if (a.write)
    a.write(dance.motion);
  else
    export_dance(a.out, dance, a.music, a.sampling, video, options.bar_model);
  return {beats.beats.size(), beats.tempo_bpm, dance.motion.frames(), beats.confidence};
}

}  // namespace dancenet::generate
