// `dancenet generate MUSIC [--model FILE] --out FILE.(glb|gltf|bvh|json) [--seed K]
// [--fps 30|60] [--start-pose FILE] [--sampling linear|curves] [--variation X]`: a song in, a dance out.
// decode → features → beats → stage 1 (key poses) → stage 2 (curves) → motion → export.
#include "cli/generate.hpp"

#include "cli/command.hpp"

#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/features.hpp"
#include "dancenet/data/dance.hpp"
#include "dancenet/export/export.hpp"
#include "dancenet/export/hermite.hpp"
#include "dancenet/model/checkpoint.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/pose.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace dancenet::cli {

namespace fs = std::filesystem;

std::string default_model_path() { return std::string(DANCENET_SOURCE_DIR) + "/data/default_model.safetensors"; }

GenerateSummary generate_file(const GenerateArgs& a) {
  // Check the output path before the work, so a typo costs nothing.
  const fs::path out(a.out);
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (!fs::is_directory(dir)) throw std::runtime_error(a.out + ": folder " + dir.string() + " does not exist");
  const exporter::Sampling sampling = exporter::parse_sampling(a.sampling);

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

  data::DanceOptions opt;
  opt.fps = float(a.fps);
  opt.seed = a.seed;
  opt.variation = a.variation;
  if (!a.start_pose.empty()) {
    const motion::Motion m = motion::read_motion(a.start_pose);
    if (m.skeleton.joints() != 24) throw std::runtime_error(a.start_pose + ": the start pose must be on the SMPL skeleton");
    opt.start_pose = motion::to_pose_vectors(m).row(0).transpose();
  }
  const data::Dance dance = data::generate_dance(ckpt, song, beats, opt);

  exporter::ExportOptions eo;
  eo.gltf.sampling = sampling;
  eo.gltf.song = fs::path(a.music).filename().string();
  eo.gltf.tempo_bpm = dance.tempo_bpm;
  exporter::MotionTracks tracks;
  if (sampling == exporter::Sampling::curves) {
    tracks = exporter::tracks_from_curves(dance.curves, dance.motion.skeleton.joints());
    eo.gltf.tracks = &tracks;
  }
  exporter::export_motion(a.out, dance.motion, eo);
  return {beats.beats.size(), beats.tempo_bpm, dance.motion.frames()};
}

namespace {

int run_generate(const GenerateArgs& a) {
  const GenerateSummary s = generate_file(a);
  std::fprintf(stderr, "dancenet: %s: %zu beats at %.1f BPM, %d frames at %d fps -> %s\n", a.music.c_str(), s.beats,
               s.tempo_bpm, s.frames, a.fps, a.out.c_str());
  return 0;
}

const Command command{
    "generate", "Generate a dance for a song (glTF, BVH or JSON)", kGenerate, [](CLI::App& sub) -> Runner {
      auto a = std::make_shared<GenerateArgs>();
      sub.add_option("music", a->music, "Music file (WAV, FLAC, OGG, MP3)")->required();
      sub.add_option("--model", a->model, "Model checkpoint (default: the model shipped in data/)");
      sub.add_option("--out", a->out, std::string("Output file: ") + exporter::export_formats())->required();
      sub.add_option("--seed", a->seed, "Seed: different seeds give different dances");
      sub.add_option("--fps", a->fps, "Output frame rate")->check(CLI::IsMember({30, 60}));
      sub.add_option("--variation", a->variation, "Spread of the key-pose sampling (0: the model's mean dance)")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 3.0));
      sub.add_option("--start-pose", a->start_pose, "Motion file whose first frame starts the dance");
      sub.add_option("--sampling", a->sampling, "glTF keys: linear (per frame) or curves (CUBICSPLINE)")
          ->check(CLI::IsMember({"linear", "curves"}));
      return [a] { return run_generate(*a); };
    }};

}  // namespace
}  // namespace dancenet::cli
