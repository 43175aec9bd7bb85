// `dancenet synth --out DIR [--songs N] [--seconds S] [--seed K] [--dances-per-song K]
// [--instruments gm|oscillators|mixed] [--soundfont FILE] [--moves all|real|authored]`: writes the synthetic
// music-and-dance dataset (docs/synth.md) and says how long it took.
#include "cli/bench.hpp"
#include "cli/command.hpp"

#include "dancenet/synth/dataset.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <omp.h>

namespace dancenet::cli {
namespace {

const Command command{
    "synth", "Write a synthetic music+dance dataset (six styles, true beats, PhantomDance JSON)", kSynth,
    [](CLI::App& sub) -> Runner {
      auto out = std::make_shared<std::string>();
      auto o = std::make_shared<synth::SynthOptions>();
      sub.add_option("--out", *out, "Output folder (created; existing files are replaced)")->required();
      sub.add_option("--songs", o->songs, "Number of songs (styles take turns)")->capture_default_str();
      sub.add_option("--seconds", o->seconds, "Length of each song in seconds")->capture_default_str();
      sub.add_option("--seed", o->seed, "Random seed: the same seed gives the same files")->capture_default_str();
      sub.add_option("--sample-rate", o->sample_rate, "Sample rate of the WAV files")->capture_default_str();
      sub.add_option("--dances-per-song", o->dances_per_song, "Dances drawn for each song (each another valid dance)")
          ->capture_default_str();
      auto mix = std::make_shared<std::string>(synth::instrument_mix_name(o->instruments));
      sub.add_option("--instruments", *mix, "Who plays: gm (General MIDI soundfont), oscillators, or mixed (1 in 5 oscillators)")
          ->capture_default_str();
      sub.add_option("--soundfont", o->soundfont, "General MIDI soundfont (.sf2); default: Debian's TimGM6mb or FluidR3_GM");
      auto moves = std::make_shared<std::string>(synth::move_source_name(o->moves));
      sub.add_option("--moves", *moves, "Moves the dances are made of: all, real (cut from capture) or authored")
          ->capture_default_str();
      return [=] {
        o->instruments = synth::parse_instrument_mix(*mix);
        o->moves = synth::parse_move_source(*moves);
        const bool tty = isatty(fileno(stderr));
        const auto t0 = std::chrono::steady_clock::now();
        synth::write_synth_dataset(*out, *o, [&](int done, int total) {
          if (tty) std::fprintf(stderr, "\rsynth: %d/%d songs", done, total);
        });
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (tty) std::fprintf(stderr, "\n");
        std::fprintf(stderr, "synth: wrote %d songs of %.0f s to %s in %.1f s\n", o->songs, o->seconds,
                     out->c_str(), s);
        return 0;
      };
    }};

// `dancenet bench synth`: the time to make one 30 s song (music, dance) in memory, one per
// style in turn, and what that means for the default 100-song dataset on this machine's
// threads (file writing not included; `dancenet synth` reports the whole run's time).
const BenchKind bench{"synth", "Synthesise one 30 s song of each style in memory", [](const BenchOptions& opt) {
  synth::SynthOptions o;
  BenchResult r;
  r.cpp_ms = time_median_ms(opt.repeats, [&] {
    for (int i = 0; i < synth::kStyleCount; ++i) (void)synth::make_synth_song(o, i);
  }) / synth::kStyleCount;
  r.details = {{"ms_per_song", r.cpp_ms}, {"threads", omp_get_max_threads()},
               {"projected_100_songs_s", 100 * r.cpp_ms / 1000.0 / omp_get_max_threads()}};
  return r;
}};

}  // namespace
}  // namespace dancenet::cli
