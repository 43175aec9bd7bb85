// `dancenet generate MUSIC [--model FILE] --out FILE.(glb|gltf|fbx|bvh|json|png|html|mp4|gif) [--seed K]
// [--fps 30|60] [--start-pose FILE] [--sampling linear|curves] [--variation X]
// [--slopes knots|model] [--feet planted|free] [--tempo BPM | --beats FILE] [--bar-model FILE]
// [--character FILE [--bone-map FILE]] [--size WxH] [--seconds S]`: a song in, a dance out
// (on the user's own character with --character: retarget/dance_file.hpp; a video with the
// song: export/video.hpp). Option parsing, the video's progress bar and the summary line
// only; the pipeline is generate/song_file.hpp.
#include "cli/command.hpp"

#include "dancenet/audio/beats.hpp"
#include "dancenet/core/text.hpp"
#include "dancenet/data/progress.hpp"
#include "dancenet/export/export.hpp"
#include "dancenet/generate/song_file.hpp"
#include "dancenet/retarget/dance_file.hpp"

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

namespace dancenet::cli {
namespace {

struct GenerateArgs {
  generate::SongFileOptions file;
  std::string sampling = exporter::sampling_name(generate::SongFileOptions{}.sampling);
  std::string slopes = "knots";
  std::string feet = "planted";
  std::string character, bone_map;
  std::string size;  // --size WxH (videos)
};

int run_generate(GenerateArgs a) {
  a.file.sampling = exporter::parse_sampling(a.sampling);
  a.file.knot_slopes = a.slopes == "knots";
  a.file.plant_feet = a.feet == "planted";
  const std::string ext = core::lower_extension(a.file.out);
  const bool video = ext == ".mp4" || ext == ".gif";
  if (!video && (!a.size.empty() || a.file.video.seconds > 0))
    throw std::runtime_error("--size and --seconds apply to .mp4 and .gif only, not to '" + a.file.out + "'");
  if (!a.size.empty()) exporter::parse_video_size(a.size, a.file.video);
  std::unique_ptr<data::Progress> progress;
  if (video)
    a.file.video.progress = [&progress](int done, int total) {
      if (!progress) progress = std::make_unique<data::Progress>("video", total);
      progress->update(done);
      if (done == total) progress->finish();
    };
  std::shared_ptr<retarget::CharacterTarget> target;
  if (!a.character.empty()) {
    target = std::make_shared<retarget::CharacterTarget>(retarget::prepare_character(a.character, a.bone_map, a.file.out));
    a.file.write = [target, &a](const motion::Motion& m) { retarget::write_dance(*target, m, a.file.music); };
  }
  const generate::SongFileSummary s = generate::generate_song_file(a.file);
  std::fprintf(stderr, "dancenet: %s: %zu beats at %.1f BPM, %d frames at %d fps -> %s\n", a.file.music.c_str(),
               s.beats, s.tempo_bpm, s.frames, a.file.fps, a.file.out.c_str());
  if (s.beat_confidence < audio::kLowBeatConfidence)
    std::fprintf(stderr, "dancenet: warning: %s: unsure of the beat (confidence %.2f); give --tempo or --beats if the dance is off it\n",
                 a.file.music.c_str(), s.beat_confidence);
  return 0;
}

const Command command{
    "generate", "Generate a dance for a song (glTF, FBX, BVH, JSON, a PNG contact sheet, a web player page or a video)", kGenerate,
    [](CLI::App& sub) -> Runner {
      auto a = std::make_shared<GenerateArgs>();
      generate::SongFileOptions& f = a->file;
      sub.add_option("music", f.music, "Music file (WAV, FLAC, OGG, MP3)")->required();
      sub.add_option("--model", f.model, "Model checkpoint (default: the model shipped in data/)");
      sub.add_option("--out", f.out, std::string("Output file: ") + exporter::export_formats())->required();
      sub.add_option("--seed", f.seed, "Seed: different seeds give different dances");
      sub.add_option("--fps", f.fps, "Output frame rate")->check(CLI::IsMember({30, 60}));
      sub.add_option("--variation", f.variation, "Spread of the key-pose sampling (0: the model's mean dance)")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 3.0));
      sub.add_option("--slopes", a->slopes, "Curve slopes: knots (Catmull-Rom through the predicted knots) or model (as predicted)")
          ->capture_default_str()
          ->check(CLI::IsMember({"knots", "model"}));
      sub.add_option("--feet", a->feet, "Feet: planted (held by leg IK where they bear weight) or free (as generated)")
          ->capture_default_str()
          ->check(CLI::IsMember({"planted", "free"}));
      // Its range is checked by generate::check_tempo, the C API's check too (one message for both).
      auto* tempo = sub.add_option("--tempo", f.tempo_bpm, "Track the beats at this tempo (BPM, 30..400) instead of estimating it");
      sub.add_option("--beats", f.beats_file, "Dance on these beat times (a file `dancenet beats` writes, or JSON)")
          ->excludes(tempo);
      sub.add_option("--bar-model", f.bar_model, "With --out X.html or X.json: find the bars it marks with this bar model file (`dancenet fit-bars --model`)");
      sub.add_option("--start-pose", f.start_pose, "Motion file whose first frame starts the dance");
      sub.add_option("--sampling", a->sampling, "Animation keys: linear (per frame) or curves (glTF CUBICSPLINE, FBX cubic keys; .glb/.gltf/.fbx only)")
          ->check(CLI::IsMember({"linear", "curves"}));
      sub.add_option("--character", a->character, "Your rigged character (.glb, .gltf, .vrm): the dance is added to it; --out .glb, .gltf or .vrm");
      sub.add_option("--bone-map", a->bone_map, "With --character: JSON {\"SMPL or VRM joint\": \"bone name\"} overriding the mapping");
      sub.add_option("--size", a->size, "Video size WIDTHxHEIGHT (.mp4, .gif; default 1280x720)");
      sub.add_option("--seconds", f.video.seconds, "Video: only the first S seconds (default: .mp4 the whole song, .gif 4)")
          ->check(CLI::Range(0.0, 36000.0));
      return [a] { return run_generate(*a); };
    }};

}  // namespace
}  // namespace dancenet::cli
