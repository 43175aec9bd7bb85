// `dancenet beats MUSIC [--out FILE] [--json] [--tempo BPM | --beats FILE] [--bar-model FILE]`:
// the beat times of a music file, one per line in seconds (3 decimals), or a JSON object with
// the bars and phrases as well (of the given beats, with --beats).
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/command.hpp"
#include "cli/rhythm_options.hpp"
#include "dancenet/audio/io.hpp"

namespace dancenet::cli {
namespace {

struct Args {
  std::string music, out;
  bool json = false;
  RhythmArgs rhythm;
};

int run(const Args& a) {
  const audio::RhythmOptions rhythm_options = read_rhythm_options(a.rhythm);
  const audio::Analysis an = audio::analyze_file(a.music);
  const audio::Rhythm rhythm = song_rhythm(an, a.music, rhythm_options);
  const audio::BeatTrack& bt = rhythm.beats;
  const audio::BarTrack& bars = rhythm.bars;
  std::string text;
  if (a.json) {
    nlohmann::json j = {{"tempo_bpm", bt.tempo_bpm},
                        {"beats", bt.beats},
                        {"confidence", bt.confidence},
                        {"beats_per_bar", bars.beats_per_bar},
                        {"bar_confidence", bars.confidence},
                        {"downbeats", bars.downbeats},
                        {"beat_in_bar", bars.beat_in_bar},
                        {"phrase_starts", bars.phrase_starts},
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
                        auto* json = sub.add_flag("--json", a->json,
                                                  "Print {tempo_bpm, beats, confidence, beats_per_bar, bar_confidence, downbeats, "
                                                  "beat_in_bar, phrase_starts, sample_rate, duration_s}");
                        add_rhythm_options(sub, a->rhythm);
                        sub.get_option("--bar-model")->needs(json);  // the bars are in the JSON only
                        return [a] { return run(*a); };
                      }};

}  // namespace
}  // namespace dancenet::cli
