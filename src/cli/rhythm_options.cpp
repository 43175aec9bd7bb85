// --tempo, --beats and --bar-model of `dancenet beats` and `dancenet features` (rhythm_options.hpp).
#include "cli/rhythm_options.hpp"

#include <cstdio>

#include "dancenet/audio/bar_model_file.hpp"
#include "dancenet/audio/beats_file.hpp"
#include "dancenet/generate/song_file.hpp"

namespace dancenet::cli {

void add_rhythm_options(CLI::App& sub, RhythmArgs& args) {
  auto* tempo = sub.add_option("--tempo", args.tempo, "Track at this tempo (BPM, 30..400) instead of estimating it")
                    ->check(CLI::Range(audio::kMinGivenBpm, audio::kMaxGivenBpm));
  sub.add_option("--beats", args.beats_file, "Use these beat times (a file `dancenet beats` writes, or JSON) instead of tracking")
      ->excludes(tempo);
  sub.add_option("--bar-model", args.bar_model, "Find the bars with this bar model file (`dancenet fit-bars --model`)");
}

audio::RhythmOptions read_rhythm_options(const RhythmArgs& args) {
  generate::check_tempo(args.tempo);  // NaN passes the option's range check
  audio::RhythmOptions opt;
  opt.bpm = args.tempo;
  if (!args.beats_file.empty()) opt.beats = audio::read_beats_file(args.beats_file), opt.beats_name = args.beats_file;
  if (!args.bar_model.empty()) opt.bar_model = audio::read_bar_model(args.bar_model);
  return opt;
}

audio::Rhythm song_rhythm(const audio::Analysis& song, const std::string& music, const audio::RhythmOptions& opt) {
  audio::Rhythm r = audio::track_rhythm(song, opt);
  if (opt.beats) return r;
  if (r.beats.beats.empty())
    std::fprintf(stderr, "dancenet: warning: %s: no beat found (silence, or no steady pulse)\n", music.c_str());
  else if (r.beats.confidence < audio::kLowBeatConfidence)
    std::fprintf(stderr, "dancenet: warning: %s: unsure of the beat (confidence %.2f); check it, or give --tempo or --beats\n",
                 music.c_str(), r.beats.confidence);
  return r;
}

}  // namespace dancenet::cli
