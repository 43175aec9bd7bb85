// `dancenet prepare --format phantomdance|aistpp|bvh|synth --root DIR --out CACHE`: builds
// the training-pair cache from a dataset folder (data/prepare.hpp) and prints a summary.
#include "cli/command.hpp"
#include "dancenet/data/prepare.hpp"

#include <cstdio>
#include <memory>

namespace dancenet::cli {
namespace {

const Command command{
    "prepare", "Turn a dataset folder into the training-pair cache", kPrepare, [](CLI::App& sub) -> Runner {
      auto o = std::make_shared<data::PrepareOptions>();
      auto format = std::make_shared<std::string>();
      auto fit = std::make_shared<std::string>("thirds");
      auto json = std::make_shared<bool>(false);
      sub.add_option("--format", *format, "Dataset layout (docs/data.md)")
          ->required()
          ->check(CLI::IsMember({"phantomdance", "aistpp", "bvh", "synth"}));
      sub.add_option("--root", o->root, "Dataset folder")->required();
      sub.add_option("--out", o->out, "Cache file to write")->required();
      sub.add_option("--window-beats", o->window.beats, "Training window length L in beats")
          ->capture_default_str()
          ->check(CLI::Range(2, 4096));
      sub.add_option("--hop-beats", o->window.hop, "Beats between window starts (overlap = L - hop)")
          ->capture_default_str()
          ->check(CLI::Range(1, 4096));
      sub.add_option("--test-fraction", o->test_fraction, "Share of songs held out for testing")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 0.95));
      sub.add_option("--subwindows", o->subwindows, "Feature sub-windows per beat interval (S)")
          ->capture_default_str()
          ->check(CLI::Range(1, 16));
      sub.add_option("--fit", *fit, "Curve fit of the stage-2 targets: thirds, paper, lsq or continuous (docs/motion.md)")
          ->capture_default_str()
          ->check(CLI::IsMember({"thirds", "paper", "lsq", "continuous"}));
      sub.add_flag("--keep-parts", o->keep_parts, "Keep CACHE.parts/ (per-song results) after success");
      sub.add_flag("--json", *json, "Print the summary as one JSON object");
      return [=] {
        o->format = data::parse_format(*format);
        o->fit = motion::parse_fit_method(*fit);
        const data::PrepareSummary s = data::prepare_dataset(*o);
        if (*json) {
          std::printf("%s\n", s.to_json().dump().c_str());
          return 0;
        }
        std::printf("%s: %d songs (%d train, %d test), %d beats, %d windows of %d beats (hop %d)\n", o->out.c_str(),
                    s.prepared, s.train_songs, s.test_songs, s.beats, s.windows, o->window.beats, o->window.hop);
        std::printf("pairs found %d, prepared %d (%d reused from an interrupted run), skipped %zu\n", s.pairs,
                    s.prepared, s.reused, s.skipped.size());
        for (const auto& k : s.skipped) std::printf("  skipped %s: %s\n", k.file.c_str(), k.reason.c_str());
        if (s.mean_beat_f_measure >= 0)
          std::printf("beat tracker vs true beats: mean F-measure %.3f (±70 ms)\n", s.mean_beat_f_measure);
        return 0;
      };
    }};

}  // namespace
}  // namespace dancenet::cli
