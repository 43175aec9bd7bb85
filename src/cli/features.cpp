// `dancenet features MUSIC --out FILE.json [--tempo BPM | --beats FILE] [--bar-model FILE]`:
// frame, per-beat and per-interval features of a music file, with the beats they are pooled
// on and their bars (layout in docs/audio.md).
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/command.hpp"
#include "cli/rhythm_options.hpp"
#include "dancenet/audio/io.hpp"
#include "dancenet/audio/segments.hpp"

namespace dancenet::cli {
namespace {

struct Args {
  std::string music, out;
  int sub_windows = audio::kDefaultSubWindows;
  RhythmArgs rhythm;
};

nlohmann::json matrix_json(const audio::Matrix& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    rows.push_back(std::vector<float>(m.row(r).data(), m.row(r).data() + m.cols()));
  return {{"shape", {m.rows(), m.cols()}}, {"data", rows}};
}

int run(const Args& a) {
  const audio::RhythmOptions rhythm_options = read_rhythm_options(a.rhythm);
  const audio::Analysis an = audio::analyze_file(a.music);
  const audio::Rhythm rhythm = song_rhythm(an, a.music, rhythm_options);  // no beat: the beat features are empty
  const audio::BeatTrack& bt = rhythm.beats;
  const audio::BarTrack& bars = rhythm.bars;
  using namespace audio;
  nlohmann::json j = {
      {"music", a.music},
      {"sample_rate", kSampleRate},
      {"n_fft", kNfft},
      {"hop", kHop},
      {"frame_rate", kFrameRate},
      {"duration_s", an.duration()},
      {"tempo_bpm", bt.tempo_bpm},
      {"beats", bt.beats},
      {"beats_per_bar", bars.beats_per_bar},
      {"beat_in_bar", bars.beat_in_bar},
      {"beat_in_phrase", bars.beat_in_phrase},
      {"sub_windows", a.sub_windows},
      {"layout",
       {{"mfcc", {kMfccOffset, kMfccOffset + kMfcc}},
        {"delta", {kDeltaOffset, kDeltaOffset + kMfcc}},
        {"delta2", {kDelta2Offset, kDelta2Offset + kMfcc}},
        {"log_energy", {kEnergyOffset, kEnergyOffset + 1}},
        {"chroma", {kChromaOffset, kChromaOffset + kChroma}}}},
      {"frame_features", matrix_json(an.frames)},
      {"beat_features", matrix_json(beat_features(an.frames, bt.beats))},
      {"interval_features", matrix_json(interval_features(an.frames, bt.beats, a.sub_windows))},
  };
  write_text_file(a.out, j.dump() + "\n");
  return 0;
}

const Command command{
    "features", "Frame, per-beat and per-interval features of a music file (JSON)", kFeatures,
    [](CLI::App& sub) -> Runner {
      auto a = std::make_shared<Args>();
      sub.add_option("music", a->music, "Music file (WAV, FLAC, OGG, MP3, ...)")->required();
      sub.add_option("--out", a->out, "Output JSON file")->required();
      sub.add_option("--sub-windows", a->sub_windows, "Sub-windows S per beat interval")->check(CLI::Range(1, 64));
      add_rhythm_options(sub, a->rhythm);
      return [a] { return run(*a); };
    }};

}  // namespace
}  // namespace dancenet::cli
