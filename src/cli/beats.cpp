// `dancenet beats MUSIC [--out FILE] [--json]`: the beat times of a music file, one per
// line in seconds (3 decimals), or DESIGN.md's JSON object.
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/command.hpp"
#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/features.hpp"
#include "dancenet/audio/io.hpp"

namespace dancenet::cli {
namespace {

struct Args {
  std::string music, out;
  bool json = false;
};

int run(const Args& a) {
  audio::Analysis an = audio::analyze_file(a.music);
  audio::BeatTrack bt = audio::track_beats(an);
  if (bt.beats.empty())
    std::fprintf(stderr, "dancenet: warning: %s: no beat found (silence, or no steady pulse)\n", a.music.c_str());
  std::string text;
  if (a.json) {
    nlohmann::json j = {{"tempo_bpm", bt.tempo_bpm},
                        {"beats", bt.beats},
                        {"sample_rate", audio::kSampleRate},
                        {"duration_s", an.duration()}};
    text = j.dump() + "\n";
  } else {
    char line[32];
    for (double t : bt.beats) {
      std::snprintf(line, sizeof line, "%.3f\n", t);
      text += line;
    }
  }
  if (a.out.empty()) std::fputs(text.c_str(), stdout);
  else audio::write_text_file(a.out, text);
  return 0;
}

const Command command{"beats", "Beat times (seconds) of a music file", kBeats, [](CLI::App& sub) -> Runner {
                        auto a = std::make_shared<Args>();
                        sub.add_option("music", a->music, "Music file (WAV, FLAC, OGG, MP3, ...)")->required();
                        sub.add_option("--out", a->out, "Write to this file instead of stdout");
                        sub.add_flag("--json", a->json,
                                     "Print {\"tempo_bpm\", \"beats\", \"sample_rate\", \"duration_s\"}");
                        return [a] { return run(*a); };
                      }};

}  // namespace
}  // namespace dancenet::cli
