// `dancenet eval --motions DIR --reference DIR [--json]`: scores dances made elsewhere (our
// JSON, PhantomDance JSON, AIST++ pkl, BVH) against ground-truth files of the same names and
// prints the Table-1-style table of the eval module (docs/eval.md), or DESIGN.md's JSON.
// The music beats of each song come from the `beats` field of its ground-truth (else its
// generated) JSON file; a generated dance at another frame rate is resampled to its ground
// truth's.
#include "cli/command.hpp"

#include "dancenet/eval/evaluate.hpp"
#include "dancenet/eval/from_motion.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/pose.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>

namespace dancenet::cli {
namespace {

namespace fs = std::filesystem;

bool is_motion_file(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".json" || ext == ".pkl" || ext == ".bvh";
}

// Motion files of a folder by stem (name without extension), sorted.
std::map<std::string, fs::path> motion_files(const std::string& dir, const char* option) {
  if (!fs::is_directory(dir)) throw std::runtime_error(std::string(option) + " " + dir + ": not a directory");
  std::map<std::string, fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file() || !is_motion_file(e.path())) continue;
    const std::string stem = e.path().stem().string();
    if (out.count(stem))
      throw std::runtime_error(dir + ": two motion files for '" + stem + "' (" + out[stem].filename().string() +
                               ", " + e.path().filename().string() + ")");
    out[stem] = e.path();
  }
  if (out.empty()) throw std::runtime_error(std::string(option) + " " + dir + ": no motion files (.json, .pkl, .bvh)");
  return out;
}

struct Options {
  std::string motions, reference, ba = "fact", npss = "power";
  bool json = false, slip = false, baselines = false;
  double kinetic_frame_time = 1.0 / 30.0;
};

int run(const Options& o) {
  eval::EvalOptions options;
  options.beat_align = eval::beat_align_variant(o.ba);
  options.npss_spectrum = o.npss == "reference" ? eval::NpssSpectrum::kReferenceRealPart : eval::NpssSpectrum::kPower;
  options.features.kinetic.acceleration_slip = o.slip;
  options.features.kinetic.frame_time = o.kinetic_frame_time;

  const auto generated_files = motion_files(o.motions, "--motions");
  const auto reference_files = motion_files(o.reference, "--reference");
  std::vector<eval::Sequence> generated, truth;
  for (const auto& [stem, path] : generated_files) {
    const auto ref = reference_files.find(stem);
    if (ref == reference_files.end())
      throw std::runtime_error(path.string() + ": no ground-truth file '" + stem + ".*' in " + o.reference);
    motion::Motion made = motion::read_motion(path.string());
    const motion::Motion real = motion::read_motion(ref->second.string());
    if (made.fps != real.fps) made = motion::resample(made, real.fps);  // e.g. 30 fps output, 60 fps AIST++
    eval::Sequence g = eval::sequence_from_motion(made, stem);
    eval::Sequence r = eval::sequence_from_motion(real, stem);
    if (r.beats.empty()) r.beats = g.beats;
    if (r.beats.empty())
      throw std::runtime_error(ref->second.string() + ": no music beats (neither it nor " + path.string() +
                               " has a JSON 'beats' field)");
    g.beats = r.beats;
    generated.push_back(std::move(g));
    truth.push_back(std::move(r));
  }
  eval::EvalTable table = eval::evaluate(generated, truth, options);
  if (o.baselines) eval::add_baselines(table, truth);
  if (o.json) {
    std::printf("%s\n", eval::to_json(table).dump().c_str());
  } else {
    std::printf("%d songs (BA: %s, NPSS: %s)\n%s", table.songs, o.ba.c_str(),
                o.npss == "reference" ? "reference real-part" : "|F|^2", eval::format_table(table).c_str());
  }
  return 0;
}

const Command command{
    "eval", "Score dances against ground truth: NPSS, PFD, VFD, PVar, BC, BA, FID_k/g, Div_k/g, PFC", kEval,
    [](CLI::App& sub) -> Runner {
      auto o = std::make_shared<Options>();
      sub.add_option("--motions", o->motions, "Folder of generated dances (.json, .pkl, .bvh)")->required();
      sub.add_option("--reference", o->reference, "Folder of ground-truth dances with the same file names")->required();
      sub.add_flag("--json", o->json, "Print one JSON object");
      sub.add_option("--ba", o->ba, "Beat alignment variant")->check(CLI::IsMember({"fact", "bailando"}));
      sub.add_option("--npss", o->npss, "NPSS spectrum: power (|F|^2) or reference (Re(F)^2, the published code)")
          ->check(CLI::IsMember({"power", "reference"}));
      sub.add_flag("--baselines", o->baselines, "Also score the mean-pose and random-key-pose baselines");
      sub.add_flag("--acceleration-slip", o->slip, "Kinetic features with the released code's precedence slip");
      sub.add_option("--kinetic-frame-time", o->kinetic_frame_time, "Kinetic features' frame time in s (Bailando: 1/30)")
          ->check(CLI::PositiveNumber);
      return [o] { return run(*o); };
    }};

}  // namespace
}  // namespace dancenet::cli
