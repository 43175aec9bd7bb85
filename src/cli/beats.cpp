// `dancenet beats MUSIC [--out FILE] [--json] [--tempo BPM]`: the beat times of a music file,
// one per line in seconds (3 decimals), or a JSON object with the bars and phrases as well.
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/command.hpp"
#include "dancenet/audio/bars.hpp"
#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/features.hpp"
#include "dancenet/audio/io.hpp"
#include "dancenet/generate/song_file.hpp"

namespace dancenet::cli {
namespace {

struct Args {
  std::string music, out;
  bool json = false;
  double tempo = 0;
};

int run(const Args& a) {
  generate::check_tempo(a.tempo);  // NaN passes the option's range check
  audio::Analysis an = audio::analyze_file(a.music);
  audio::BeatOptions opt;
  opt.bpm = a.tempo;
  const audio::BeatTrack bt = audio::track_beats(an, opt);
  if (bt.beats.empty())
    std::fprintf(stderr, "dancenet: warning: %s: no beat found (silence, or no steady pulse)\n", a.music.c_str());
  else if (bt.confidence < audio::kLowBeatConfidence)
    std::fprintf(stderr, "dancenet: warning: %s: unsure of the beat (confidence %.2f); check it, or give --tempo\n",
                 a.music.c_str(), bt.confidence);
  std::string text;
  if (a.json) {
    const audio::BarTrack bars = audio::track_bars(an, bt.beats);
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
                        sub.add_flag("--json", a->json,
                                     "Print {tempo_bpm, beats, confidence, beats_per_bar, bar_confidence, downbeats, beat_in_bar, "
                                     "phrase_starts, sample_rate, duration_s}");
                        sub.add_option("--tempo", a->tempo, "Track at this tempo (BPM) instead of estimating it")
                            ->check(CLI::Range(audio::kMinGivenBpm, audio::kMaxGivenBpm));
                        return [a] { return run(*a); };
                      }};

}  // namespace
}  // namespace dancenet::cli
