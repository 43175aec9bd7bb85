// `dancenet fit-bars FOLDER... [--test FOLDER...] [--meters M,...] [--l2 X] [--leave-one-out] [--model FILE]
// [--cpp FILE]`:
// fits the bar model (bars.hpp, bar_fit.hpp) to songs whose downbeats are known and reports
// how well it finds them, on the true beats and on the tracked ones (--test: songs only
// scored). A folder is a `dancenet synth` dataset (index.json) or holds NAME.json files
// ({"beats", "downbeats"}, as tools/midi_songs.py writes) each beside a music file
// NAME.wav/.flac/.ogg/.mp3. --model writes the model as a file for --bar-model
// (bar_model_file.hpp); --cpp as the source of default_bar_model() (src/audio/bar_model.cpp;
// tools/fit-bars remakes it).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "cli/command.hpp"
#include "dancenet/audio/bar_fit.hpp"
#include "dancenet/audio/bar_model_file.hpp"
#include "dancenet/audio/bars.hpp"
#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/beats_file.hpp"
#include "dancenet/audio/io.hpp"

namespace dancenet::cli {
namespace {

namespace fs = std::filesystem;

struct Args {
  std::vector<std::string> folders, test;
  std::string model, cpp;
  std::vector<int> meters = audio::BarFitOptions{}.meters;
  double l2 = audio::BarFitOptions{}.l2;
  bool leave_one_out = false;
};

struct Song {
  std::string folder;  // labels the song in the report
  audio::KnownSong known;
  std::vector<double> beats, downbeats, tracked;
  audio::BarExample example;       // on the true beats
  audio::BarCues tracked_cues;
  bool fitted = true;  // false: a --test song, only scored
};

// The folder's songs (audio::find_known_songs), labelled by the folder's name ("out/midi/"
// too: its lexical filename is empty).
std::vector<Song> find_songs(const std::string& folder) {
  fs::path tidy = fs::path(folder).lexically_normal();
  if (tidy.filename().empty()) tidy = tidy.parent_path();
  const std::string label = tidy.filename().empty() ? folder : tidy.filename().string();
  std::vector<Song> songs;
  for (audio::KnownSong& k : audio::find_known_songs(folder)) {
    Song s;
    s.folder = label, s.known = std::move(k);
    songs.push_back(std::move(s));
  }
  return songs;
}

// "3 or 4", "3, 4 or 5": the meters, for the messages.
std::string meter_list(const std::vector<int>& meters) {
  std::string s;
  for (size_t i = 0; i < meters.size(); ++i)
    s += (i == 0 ? "" : i + 1 == meters.size() ? " or " : ", ") + std::to_string(meters[i]);
  return s;
}

double downbeat_f(const audio::BarModel& model, const audio::BarCues& cues, const std::vector<double>& beats,
                  const std::vector<double>& downbeats) {
  return audio::beat_f_measure(downbeats, audio::grid_downbeats(beats, audio::best_bar_grid(model, cues).grid));
}

// `values` as "a, b, c".
std::string joined(const double* values, int n) {
  std::string s;
  char num[32];
  for (int i = 0; i < n; ++i) {
    std::snprintf(num, sizeof num, "%.9g", values[i]);
    s += (i ? ", " : "") + std::string(num);
  }
  return s;
}

std::string cpp_source(const audio::BarModel& model, const std::map<std::string, int>& counts, double l2) {
  char num[32];
  std::snprintf(num, sizeof num, "%g", l2);
  std::string s =
      "// The shipped bar model (bars.hpp), written by `dancenet fit-bars --cpp`: remake it with\n"
      "// tools/fit-bars rather than editing it. Fitted with l2 " + std::string(num) + " on the songs of\n//  ";
  for (const auto& [folder, n] : counts) s += " " + folder + " (" + std::to_string(n) + "),";
  s.back() = '.';
  s += "\n#include \"dancenet/audio/bars.hpp\"\n\nnamespace dancenet::audio {\nnamespace {\n\n"
       "MeterTemplate meter(int m, double bias, std::vector<double> position, std::vector<double> repeat) {\n"
       "  MeterTemplate t;\n  t.beats_per_bar = m;\n  t.bias = bias;\n"
       "  t.position_weights = Eigen::Map<const decltype(t.position_weights)>(position.data(), m, kNumBarCues);\n"
       "  t.repeat_weights = Eigen::Map<const decltype(t.repeat_weights)>(repeat.data());\n  return t;\n}\n\n"
       "}  // namespace\n\nconst BarModel& default_bar_model() {\n"
       "  // meter(beats per bar, bias, position weights (a row of cues per position), repeat weights);\n"
       "  // the cues in BarCue's order.\n"
       "  static const BarModel model{{\n";
  for (const audio::MeterTemplate& t : model.meters) {
    std::snprintf(num, sizeof num, "%.9g", t.bias);
    s += "      meter(" + std::to_string(t.beats_per_bar) + ", " + num + ",\n            {";
    for (int k = 0; k < t.beats_per_bar; ++k)
      s += (k ? ",\n             " : "") + joined(t.position_weights.row(k).data(), audio::kNumBarCues);
    s += "},\n            {" + joined(t.repeat_weights.data(), audio::kNumBarCues) + "}),\n";
  }
  s += "  }};\n  return model;\n}\n\n}  // namespace dancenet::audio\n";
  return s;
}

int run(const Args& a) {
  for (size_t i = 0; i < a.meters.size(); ++i)
    if (std::count(a.meters.begin(), a.meters.begin() + i, a.meters[i]))
      throw std::runtime_error("--meters: " + std::to_string(a.meters[i]) + " is given twice");
  std::vector<Song> songs;
  for (const std::string& f : a.folders)
    for (Song& s : find_songs(f)) songs.push_back(std::move(s));
  for (const std::string& f : a.test)
    for (Song& s : find_songs(f)) s.fitted = false, s.folder += " (test)", songs.push_back(std::move(s));
  // Everything that can be checked before minutes of analysis is: the truth files, the grids
  // their bars lie on, whether enough songs are left for the fit, the output folders.
  std::map<std::string, int> counts;  // per fitted folder, the songs whose bars the fit can use
  std::vector<int> example_of(songs.size(), -1);  // song → its index in examples, −1 if unused
  int usable = 0;
  for (size_t i = 0; i < songs.size(); ++i) {
    Song& s = songs[i];
    const audio::KnownBars bars = audio::read_known_bars(s.known.truth);
    s.beats = bars.beats, s.downbeats = bars.downbeats;
    s.example.truth = audio::true_bar_grid(s.beats, s.downbeats, a.meters);
    if (!s.fitted) continue;
    if (s.example.truth.beats_per_bar) {
      ++counts[s.folder];
      example_of[i] = usable++;
    } else {
      std::fprintf(stderr,
                   "dancenet: %s: its downbeats after 5 s lie on no grid of %s beats, or it has fewer than two "
                   "bars of beats; left out of the fit\n",
                   s.known.truth.c_str(), meter_list(a.meters).c_str());
    }
  }
  std::string named;
  for (const std::string& f : a.folders) named += (named.empty() ? "" : ", ") + f;
  if (usable == 0)
    throw std::runtime_error(named + ": no song whose downbeats lie on a grid of " + meter_list(a.meters) + " beats");
  if (a.leave_one_out && usable < 2)
    throw std::runtime_error(named + ": --leave-one-out needs at least 2 songs the fit can use, found 1");
  for (const std::string& out : {a.model, a.cpp}) {
    if (out.empty()) continue;
    const fs::path parent = fs::absolute(out).parent_path();
    if (!fs::is_directory(parent)) throw std::runtime_error(out + ": no folder " + parent.string() + " to write into");
  }

  std::vector<audio::BarExample> examples;
  for (size_t i = 0; i < songs.size(); ++i) {
    Song& s = songs[i];
    const audio::Analysis an = audio::analyze_file(s.known.music);
    audio::beat_track_from_times(s.beats, an.duration(), s.known.truth);  // throws on beats past the end
    s.tracked = audio::track_beats(an).beats;
    s.example.cues = audio::bar_cues(an, s.beats);
    s.tracked_cues = audio::bar_cues(an, s.tracked);
    if (example_of[i] >= 0) examples.push_back(s.example);
  }
  audio::BarFitOptions opt;
  opt.meters = a.meters;
  opt.l2 = a.l2;
  const audio::BarFit fit = audio::fit_bar_model(examples, opt);
  std::printf("fitted on %zu songs in %d Newton steps, loss %.3f\n", examples.size(), fit.steps, fit.loss);

  // Downbeat F per folder: the fitted model (the songs it saw), and each song left out (a song
  // the fit could not use is scored by the whole fit, which did not see it either).
  struct Sums {
    double on_true = 0, on_tracked = 0, loo_true = 0, loo_tracked = 0;
    int n = 0;
    bool left_out = false;
  };
  std::map<std::string, Sums> sums;
  for (size_t i = 0; i < songs.size(); ++i) {
    const Song& s = songs[i];
    Sums& sum = sums[s.folder];
    const double t = downbeat_f(fit.model, s.example.cues, s.beats, s.downbeats);
    const double r = downbeat_f(fit.model, s.tracked_cues, s.tracked, s.downbeats);
    sum.on_true += t, sum.on_tracked += r, ++sum.n;
    std::printf("%-12s %-28s %d/%d  downbeat F %.3f (tracked beats %.3f)", s.folder.c_str(), s.known.name.c_str(),
                s.example.truth.beats_per_bar, s.example.truth.phase, t, r);
    if (a.leave_one_out && s.fitted) {
      audio::BarModel left = fit.model;
      if (example_of[i] >= 0) {
        std::vector<audio::BarExample> others = examples;
        others.erase(others.begin() + example_of[i]);
        left = audio::fit_bar_model(others, opt).model;
      }
      const double lt = downbeat_f(left, s.example.cues, s.beats, s.downbeats);
      const double lr = downbeat_f(left, s.tracked_cues, s.tracked, s.downbeats);
      sum.loo_true += lt, sum.loo_tracked += lr, sum.left_out = true;
      std::printf("  left out %.3f (%.3f)", lt, lr);
    }
    std::printf("\n");
  }
  for (const auto& [folder, sum] : sums) {
    std::printf("%-12s %3d songs: downbeat F %.3f, on the tracked beats %.3f", folder.c_str(), sum.n,
                sum.on_true / sum.n, sum.on_tracked / sum.n);
    if (sum.left_out) std::printf("; each left out %.3f, %.3f", sum.loo_true / sum.n, sum.loo_tracked / sum.n);
    std::printf("\n");
  }
  // A fit gone wrong (a weight past the reader's limits) writes neither file.
  if (!a.model.empty() || !a.cpp.empty()) audio::check_bar_model(fit.model, "the fitted bar model");
  if (!a.model.empty()) audio::write_bar_model(a.model, fit.model);
  if (!a.cpp.empty()) audio::write_text_file(a.cpp, cpp_source(fit.model, counts, a.l2));
  return 0;
}

const Command command{"fit-bars", "Fit the bar model to songs with known downbeats and report how it finds them", kFitBars,
                      [](CLI::App& sub) -> Runner {
                        auto a = std::make_shared<Args>();
                        sub.add_option("folders", a->folders,
                                       "Folders of songs: a synth dataset, or NAME.json {beats, downbeats} beside NAME.wav")
                            ->required();
                        sub.add_option("--test", a->test, "Folders of songs only scored, not fitted");
                        sub.add_option("--meters", a->meters,
                                       "The meters (beats per bar, 2..16, comma-separated; default 3,4) to fit and choose among")
                            ->delimiter(',')
                            ->check(CLI::Range(2, audio::kMaxBeatsPerBar));
                        sub.add_option("--l2", a->l2, "Penalty on the squared weights")->check(CLI::Range(1e-6, 1e6));
                        sub.add_flag("--leave-one-out", a->leave_one_out,
                                     "Also fit without each song in turn and report how that model finds its downbeats");
                        sub.add_option("--model", a->model,
                                       "Write the model as a bar model file (JSON), for --bar-model of beats and features");
                        sub.add_option("--cpp", a->cpp, "Write the model as the C++ source of default_bar_model()");
                        return [a] { return run(*a); };
                      }};

}  // namespace
}  // namespace dancenet::cli
