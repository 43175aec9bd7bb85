// A small synthetic corpus for the tests that need real songs, beats and dances but no data
// set on disk: a `dancenet synth` folder (synth::write_synth_dataset) and, for the tests that
// train, validate or score, the cache `prepare` makes of it. Each is made once per test
// program, on first use (it is the slow part), in a folder removed when the program ends;
// a test file names its corpus in one function that always asks for the same numbers:
//   const test::SynthCorpus& corpus() { return test::synth_corpus({6, 8, 7}, test::SynthPrepare{{16, 8}, 0.5}); }
#pragma once

#include "common/temp_dir.hpp"

#include "dancenet/data/prepare.hpp"
#include "dancenet/motion/hermite.hpp"
#include "dancenet/synth/dataset.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

namespace dancenet::test {

// The songs: synth::SynthOptions with these numbers, its defaults otherwise (one dance per
// song, styles cycling through the six).
struct SynthSongs {
  int songs = 3;
  double seconds = 10;
  uint64_t seed = 1;
};

// How the cache is prepared: data::PrepareOptions with these (synth format, silent), its
// defaults otherwise.
struct SynthPrepare {
  data::WindowSpec window;
  double test_fraction = 0.1;
  motion::FitMethod fit = motion::FitMethod::kThirds;
};

struct SynthCorpus {
  std::string root;        // the synth folder, named "synth": index.json, music/, motion/, beats/
  std::string vocabulary;  // root/vocabulary.json, every style's poses (eval/style.hpp)
  std::string cache;       // the prepared cache beside root; "" when none was asked for
};

// The corpus of `songs`, with the cache `prepare` describes when given. Each distinct set of
// songs has a folder of its own (root's parent, where a test may put folders of its own
// beside root), and each distinct preparation of them a cache in it, so asking again with the
// same numbers returns the same paths without making anything.
inline const SynthCorpus& synth_corpus(const SynthSongs& songs, const std::optional<SynthPrepare>& prepare = {}) {
  static const TempDir folder;
  static std::map<std::string, SynthCorpus> made;
  const auto number = [](double v) {  // 8, 0.25
    std::ostringstream s;
    s << v;
    return s.str();
  };
  const std::string songs_key =
      std::to_string(songs.songs) + "x" + number(songs.seconds) + "s_seed" + std::to_string(songs.seed);
  const std::string cache_key =
      prepare ? "window" + std::to_string(prepare->window.beats) + "_" + std::to_string(prepare->window.hop) + "_test" +
                    number(prepare->test_fraction) + "_" + motion::fit_method_name(prepare->fit)
              : "";
  const std::string key = songs_key + "/" + cache_key;
  if (const auto found = made.find(key); found != made.end()) return found->second;

  SynthCorpus c;
  c.root = folder.file(songs_key) + "/synth";
  c.vocabulary = c.root + "/vocabulary.json";
  if (!std::filesystem::exists(c.root + "/index.json")) {  // index.json is written last
    synth::SynthOptions o;
    o.songs = songs.songs;
    o.seconds = songs.seconds;
    o.seed = songs.seed;
    synth::write_synth_dataset(c.root, o);
  }
  if (prepare) {
    data::PrepareOptions o;
    o.format = data::Format::kSynth;
    o.root = c.root;
    o.out = folder.file(songs_key) + "/" + cache_key + ".cache";
    o.window = prepare->window;
    o.test_fraction = prepare->test_fraction;
    o.fit = prepare->fit;
    o.progress = data::Progress::Mode::kSilent;
    data::prepare_dataset(o);
    c.cache = o.out;
  }
  return made.emplace(key, std::move(c)).first->second;
}

}  // namespace dancenet::test
