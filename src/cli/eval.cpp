// `dancenet eval (--model FILE | --motions DIR) [--data CACHE [--split test] | --reference DIR]
// [--vocabulary FILE] [--json]`: scores dances against ground truth and prints the Table-1-style table of the eval
// module (docs/eval.md), or DESIGN.md's JSON, followed by the motion statistics
// (eval/motion_stats.hpp) of the generated dances and of the ground truth.
// - --model with --data: generates a dance for every song of the cache's split from its
//   cached features and beats, and scores it against the song's ground truth (the cached
//   key poses and curves, evaluated at the dance's frame rate).
// - --motions with --data: dances made elsewhere (our JSON, PhantomDance JSON, AIST++ pkl,
//   BVH), one file per song named after it, against the same ground truth.
// - --motions with --reference: against ground-truth files of the same names.
// - --motions alone: no scoring, only the motion statistics of the folder's dances (a
//   `dancenet synth` folder: every dance of its index with its written beats; real
//   mocap, a dataset, generated dances), e.g. `dancenet eval --motions data/mocap`.
// The music beats of each song come from the `beats` field of its ground-truth (else its
// generated) JSON file; a generated dance at another frame rate is resampled to its ground
// truth's. --vocabulary adds the nearest-style accuracy (eval/style.hpp) of the generated
// dances and of the ground truth against the songs' style labels (synthetic caches).
// A folder's `clips.json` (data/mocap_clips.hpp) is a clip catalogue, not a motion: the motion
// statistics load the clips it lists corrected by it (true rate, bad frames dropped); a file on
// another skeleton than SMPL is retargeted and scaled to human height for them (load_stats_motion).
#include "cli/command.hpp"
#include "dancenet/core/json_file.hpp"
#include "dancenet/core/text.hpp"
#include "dancenet/core/threads.hpp"

#include "dancenet/data/cache.hpp"
#include "dancenet/data/mocap_clips.hpp"
#include "dancenet/eval/evaluate.hpp"
#include "dancenet/eval/from_motion.hpp"
#include "dancenet/eval/motion_stats.hpp"
#include "dancenet/eval/style.hpp"
#include "dancenet/generate/cache_song.hpp"
#include "dancenet/generate/dance.hpp"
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
  const std::string ext = core::lower_extension(p.string());
  return ext == ".json" || ext == ".pkl" || ext == ".bvh";
}

// Motion files of a folder by stem (name without extension), sorted; a clip catalogue
// (clips.json) is not one.
std::map<std::string, fs::path> motion_files(const std::string& dir, const char* option) {
  if (!fs::is_directory(dir)) throw std::runtime_error(std::string(option) + " " + dir + ": not a directory");
  std::map<std::string, fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file() || !is_motion_file(e.path()) || e.path().filename() == "clips.json") continue;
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
  std::string model, data, split = "test", motions, reference, ba = "fact", npss = "power", vocabulary;
  bool json = false, slip = false, baselines = false;
  double kinetic_frame_time = 1.0 / 30.0;
  float variation = generate::DanceOptions{}.variation;
};

using NamedStats = std::vector<std::pair<std::string, eval::MotionStats>>;

// One song to score: the generated dance against the ground truth, and both dances' motion
// statistics. Songs are loaded (or generated) on every core, one per thread, into their own
// slot, and kept in file or cache order, so the figures do not depend on the thread count.
struct Song {
  eval::Sequence generated, truth;
  std::string style;  // --data only: the song's style label
  eval::MotionStats generated_stats, truth_stats;
};

// The songs to score: generated[i] against truth[i], and both dances' motion statistics.
struct Songs {
  std::vector<eval::Sequence> generated, truth;
  std::vector<std::string> styles;  // --data only: each song's style label
  NamedStats generated_stats, truth_stats;
  void add(std::vector<Song>&& songs) {
    for (Song& s : songs) {
      generated_stats.emplace_back(s.generated.name, std::move(s.generated_stats));
      truth_stats.emplace_back(s.truth.name, std::move(s.truth_stats));
      generated.push_back(std::move(s.generated));
      truth.push_back(std::move(s.truth));
      styles.push_back(std::move(s.style));
    }
  }
};

// The motion statistics of `m` (on the SMPL skeleton) with the song's music beats.
eval::MotionStats stats_with_beats(motion::Motion m, const std::vector<double>& beats, const std::string& what) {
  m.beats = beats;
  return eval::motion_stats(m, what);
}

// --motions DIR --reference DIR: files paired by name.
void folder_pairs(const Options& o, Songs& songs) {
  const auto generated_files = motion_files(o.motions, "--motions");
  const auto reference_files = motion_files(o.reference, "--reference");
  const auto generated_clips = data::read_clip_catalogue(o.motions);
  const auto reference_clips = data::read_clip_catalogue(o.reference);
  for (const auto& [stem, path] : generated_files)
    if (!reference_files.count(stem))
      throw std::runtime_error(path.string() + ": no ground-truth file '" + stem + ".*' in " + o.reference);
  const std::vector<std::pair<std::string, fs::path>> files(generated_files.begin(), generated_files.end());
  std::vector<Song> scored(files.size());
  core::parallel_for_each(int(files.size()), [&](int i) {
    const auto& [stem, path] = files[i];
    const fs::path& ref = reference_files.at(stem);
    motion::Motion made = motion::read_motion(path.string());
    const motion::Motion real = motion::read_motion(ref.string());
    if (made.fps != real.fps) made = motion::resample(made, real.fps);  // e.g. 30 fps output, 60 fps AIST++
    Song& song = scored[i];
    song.generated = eval::sequence_from_motion(made, stem);
    song.truth = eval::sequence_from_motion(real, stem);
    eval::Sequence &g = song.generated, &r = song.truth;
    if (r.beats.empty()) r.beats = g.beats;
    if (r.beats.empty())
      throw std::runtime_error(ref.string() + ": no music beats (neither it nor " + path.string() +
                               " has a JSON 'beats' field)");
    g.beats = r.beats;
    song.generated_stats = stats_with_beats(eval::load_stats_motion(path.string(), generated_clips), r.beats, path.string());
    song.truth_stats = stats_with_beats(eval::load_stats_motion(ref.string(), reference_clips), r.beats, ref.string());
  });
  songs.add(std::move(scored));
}

// --data CACHE: the ground truth of every song of the split, and either a dance generated
// by --model from the song's cached features or the --motions file named after the song.
void cache_pairs(const Options& o, Songs& songs) {
  const data::Cache cache = data::Cache::open(o.data);
  const data::Split split = o.split == "train" ? data::Split::kTrain : data::Split::kTest;
  std::unique_ptr<model::Checkpoint> ckpt;
  generate::DanceModel dance_model;
  if (!o.model.empty()) {
    ckpt = std::make_unique<model::Checkpoint>(model::load_checkpoint(o.model));
    dance_model = generate::dance_model(*ckpt);
  }
  const auto files = o.model.empty() ? motion_files(o.motions, "--motions") : std::map<std::string, fs::path>{};
  const auto clips = o.model.empty() ? data::read_clip_catalogue(o.motions) : std::vector<data::ClipInfo>{};
  std::vector<int> picked;  // the split's songs, in cache order
  for (int i = 0; i < cache.num_songs(); ++i)
    if (cache.song(i).split == split) picked.push_back(i);
  std::vector<Song> scored(picked.size());
  core::parallel_for_each(int(picked.size()), [&](int k) {
    const data::SongView s = cache.song(picked[k]);
    const motion::Motion real = generate::ground_truth_dance(s);
    const std::vector<double>& beats = real.beats;
    motion::Motion made;
    Song& song = scored[k];
    if (ckpt) {
      generate::DanceOptions opt;
      opt.variation = o.variation;
      made = generate::generate_song_dance(dance_model, cache, s, opt).motion;
      song.generated_stats = stats_with_beats(made, beats, s.name);
    } else {
      const auto f = files.find(s.name);
      if (f == files.end()) throw std::runtime_error(o.motions + ": no dance for song '" + s.name + "' of " + o.data);
      made = motion::read_motion(f->second.string());
      if (made.fps != real.fps) made = motion::resample(made, real.fps);
      song.generated_stats = stats_with_beats(eval::load_stats_motion(f->second.string(), clips), beats, f->second.string());
    }
    song.generated = eval::sequence_from_motion(made, s.name);
    song.truth = eval::sequence_from_motion(real, s.name);
    song.generated.beats = song.truth.beats;
    song.truth_stats = eval::motion_stats(real, s.name);
    song.style = s.style;
  });
  songs.add(std::move(scored));
  if (songs.truth.size() < 2)
    throw std::runtime_error(o.data + ": the " + o.split + " split has " + std::to_string(songs.truth.size()) +
                             " song(s); scoring needs at least 2");
}

// --vocabulary: the nearest-style accuracy (eval/style.hpp) of the generated dances and of
// their ground truth, against the songs' style labels, each of which the vocabulary must list.
nlohmann::json style_accuracy(const Options& o, const Songs& songs) {
  const eval::StyleVocabulary vocabulary = eval::read_style_vocabulary(o.vocabulary);
  for (size_t i = 0; i < songs.truth.size(); ++i) {
    const std::string& style = songs.styles[i];
    if (style.empty())
      throw std::runtime_error(o.data + ": song '" + songs.truth[i].name + "' has no style label for --vocabulary");
    if (!vocabulary.styles.count(style))
      throw std::runtime_error(o.vocabulary + ": no style '" + style + "' (the style of song '" + songs.truth[i].name + "')");
  }
  return {{"generated", eval::style_accuracy(songs.generated, songs.styles, vocabulary)},
          {"ground_truth", eval::style_accuracy(songs.truth, songs.styles, vocabulary)},
          {"songs", songs.truth.size()}};
}

// A `dancenet synth` folder (its index.json): every dance with its written beats.
bool synth_folder_stats(const std::string& dir, NamedStats& dances) {
  const fs::path index = fs::path(dir) / "index.json";
  if (!fs::is_regular_file(index)) return false;
  const nlohmann::json j = core::read_json_file(index.string(), "synth index");
  if (!j.is_object() || j.value("format", "") != "dancenet-synth") return false;
  const nlohmann::json& items = j.at("items");
  dances.resize(items.size());
  core::parallel_for_each(int(items.size()), [&](int i) {
    const nlohmann::json& item = items[size_t(i)];
    const std::string motion_path = (fs::path(dir) / item.at("motion").get<std::string>()).string();
    const std::string beats_path = (fs::path(dir) / item.at("beats").get<std::string>()).string();
    motion::Motion m = motion::read_motion(motion_path);
    m.beats = core::read_json_file(beats_path, "beats file").at("beats").get<std::vector<double>>();
    dances[i] = {item.at("id").get<std::string>(), eval::motion_stats(m, motion_path)};
  });
  return true;
}

// --motions DIR alone: the motion statistics of every dance in the folder (a folder of
// motion files, with clips.json when it holds catalogued clips, or a `dancenet synth` folder).
int motion_stats_only(const Options& o) {
  NamedStats dances;
  if (!synth_folder_stats(o.motions, dances)) {
    const auto found = motion_files(o.motions, "--motions");
    const std::vector<std::pair<std::string, fs::path>> files(found.begin(), found.end());
    const auto clips = data::read_clip_catalogue(o.motions);
    dances.resize(files.size());
    core::parallel_for_each(int(files.size()), [&](int i) {
      const std::string path = files[i].second.string();
      dances[i] = {files[i].second.filename().string(), eval::motion_stats(eval::load_stats_motion(path, clips), path)};
    });
  }
  const size_t count = dances.size();
  const eval::SetStats set = eval::set_stats(std::move(dances));
  if (o.json) {
    std::printf("%s\n", nlohmann::json{{"motion_stats", eval::to_json(set)}}.dump().c_str());
  } else {
    std::printf("%s", eval::format_motion_stats(set, "motion statistics of " + o.motions + ", " +
                                                         std::to_string(count) + " dance(s)")
                          .c_str());
  }
  return 0;
}

int run(const Options& o) {
  eval::EvalOptions options;
  options.beat_align = eval::beat_align_variant(o.ba);
  options.npss_spectrum = o.npss == "reference" ? eval::NpssSpectrum::kReferenceRealPart : eval::NpssSpectrum::kPower;
  options.features.kinetic.acceleration_slip = o.slip;
  options.features.kinetic.frame_time = o.kinetic_frame_time;

  Songs songs;
  if (!o.data.empty()) {
    cache_pairs(o, songs);
  } else {
    folder_pairs(o, songs);
  }
  eval::EvalTable table = eval::evaluate(songs.generated, songs.truth, options);
  if (o.baselines) eval::add_baselines(table, songs.truth);
  const nlohmann::json styled = o.vocabulary.empty() ? nlohmann::json() : style_accuracy(o, songs);
  const eval::SetStats generated_stats = eval::set_stats(std::move(songs.generated_stats));
  const eval::SetStats truth_stats = eval::set_stats(std::move(songs.truth_stats));
  if (o.json) {
    nlohmann::json out = eval::to_json(table);
    if (!styled.is_null()) out["style_accuracy"] = styled;
    out["motion_stats"] = {{"generated", eval::to_json(generated_stats)}, {"ground_truth", eval::to_json(truth_stats)}};
    std::printf("%s\n", out.dump().c_str());
  } else {
    std::printf("%d songs (BA: %s, NPSS: %s)\n%s", table.songs, o.ba.c_str(),
                o.npss == "reference" ? "reference real-part" : "|F|^2", eval::format_table(table).c_str());
    if (!styled.is_null())
      std::printf("style accuracy (nearest key-pose vocabulary): generated %.3f, ground truth %.3f (%d songs)\n",
                  styled["generated"].get<double>(), styled["ground_truth"].get<double>(), styled["songs"].get<int>());
    std::printf("\n%s\n%s", eval::format_motion_stats(generated_stats, "motion statistics: generated").c_str(),
                eval::format_motion_stats(truth_stats, "motion statistics: ground truth").c_str());
  }
  return 0;
}

const Command command{
    "eval",
    "Score dances against ground truth (NPSS, PFD, VFD, PVar, BC, BA, FID_k/g, Div_k/g, PFC) and report motion statistics",
    kEval,
    [](CLI::App& sub) -> Runner {
      auto o = std::make_shared<Options>();
      auto* model = sub.add_option("--model", o->model, "Model checkpoint: generate a dance for every song of --data");
      auto* motions = sub.add_option("--motions", o->motions, "Folder of generated dances (.json, .pkl, .bvh)");
      auto* data = sub.add_option("--data", o->data, "Prepared cache whose songs are the ground truth");
      auto* reference = sub.add_option("--reference", o->reference, "Folder of ground-truth dances with the same file names");
      sub.add_option("--split", o->split, "Cache split to score")->check(CLI::IsMember({"test", "train"}));
      model->excludes(motions)->needs(data);
      data->excludes(reference);
      reference->needs(motions);
      sub.callback([o, model, motions, data, reference] {
        if (!*model && !*motions) throw CLI::ValidationError("eval", "give --model FILE or --motions DIR");
        if (!*data && !*reference && o->baselines)
          throw CLI::ValidationError("eval", "--baselines needs ground truth: give --data CACHE or --reference DIR");
      });
      sub.add_flag("--json", o->json, "Print one JSON object");
      sub.add_option("--ba", o->ba, "Beat alignment variant")->check(CLI::IsMember({"fact", "bailando"}));
      sub.add_option("--npss", o->npss, "NPSS spectrum: power (|F|^2) or reference (Re(F)^2, the published code)")
          ->check(CLI::IsMember({"power", "reference"}));
      sub.add_option("--variation", o->variation, "With --model: spread of the key-pose sampling (generate's option)")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 3.0));
      sub.add_flag("--baselines", o->baselines, "Also score the mean-pose and random-key-pose baselines");
      sub.add_option("--vocabulary", o->vocabulary,
                     "Style vocabulary JSON (synth's vocabulary.json): report the nearest-style accuracy")
          ->needs(data)
          ->check(CLI::ExistingFile);
      sub.add_flag("--acceleration-slip", o->slip, "Kinetic features with the released code's precedence slip");
      sub.add_option("--kinetic-frame-time", o->kinetic_frame_time, "Kinetic features' frame time in s (Bailando: 1/30)")
          ->check(CLI::PositiveNumber);
      return [o] { return o->data.empty() && o->reference.empty() ? motion_stats_only(*o) : run(*o); };
    }};

}  // namespace
}  // namespace dancenet::cli
