// `dancenet synth --out DIR [--songs N] [--seconds S] [--seed K]`: writes the synthetic
// music-and-dance dataset (docs/synth.md) and says how long it took.
#include "cli/command.hpp"

#include "dancenet/data/synth_dataset.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>

namespace dancenet::cli {
namespace {

const Command command{
    "synth", "Write a synthetic music+dance dataset (six styles, true beats, PhantomDance JSON)", kSynth,
    [](CLI::App& sub) -> Runner {
      auto out = std::make_shared<std::string>();
      auto o = std::make_shared<data::SynthOptions>();
      sub.add_option("--out", *out, "Output folder (created; existing files are replaced)")->required();
      sub.add_option("--songs", o->songs, "Number of songs (styles take turns)")->capture_default_str();
      sub.add_option("--seconds", o->seconds, "Length of each song in seconds")->capture_default_str();
      sub.add_option("--seed", o->seed, "Random seed: the same seed gives the same files")->capture_default_str();
      sub.add_option("--sample-rate", o->sample_rate, "Sample rate of the WAV files")->capture_default_str();
      return [=] {
        const bool tty = isatty(fileno(stderr));
        const auto t0 = std::chrono::steady_clock::now();
        data::write_synth_dataset(*out, *o, [&](int done, int total) {
          if (tty) std::fprintf(stderr, "\rsynth: %d/%d songs", done, total);
        });
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (tty) std::fprintf(stderr, "\n");
        std::fprintf(stderr, "synth: wrote %d songs of %.0f s to %s in %.1f s\n", o->songs, o->seconds,
                     out->c_str(), s);
        return 0;
      };
    }};

}  // namespace
}  // namespace dancenet::cli
