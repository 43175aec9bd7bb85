// A song's rhythm for callers: its beats (tracked, at the caller's tempo, or the caller's),
// their bars and 8-count phrases (audio/bars.hpp), by the shipped bar model or a file's, as
// `dancenet beats --json` gives them.
#include "boundary.hpp"
#include "handles.hpp"

#include <memory>
#include <string>

namespace dancenet::capi {
namespace {

// The options as audio's, checked before the song is analysed: the tempo and beats
// (check_beat_options) and the bar model file (an I/O failure; "" is no file, as NULL).
audio::RhythmOptions rhythm_options_of(const dancenet_rhythm_options* o) {
  audio::RhythmOptions opt;
  if (!o) return opt;
  check_beat_options(o->tempo_bpm, o->beats, o->beat_count);
  opt.bpm = o->tempo_bpm;
  if (o->beats) opt.beats.emplace(o->beats, o->beats + o->beat_count), opt.beats_name = "options.beats";
  opt.bar_model = read_bar_model_option(o->bar_model);
  return opt;
}

// The caller's beats that do not fit the song are an argument failure.
dancenet_rhythm* make_rhythm(const audio::Analysis& song, const audio::RhythmOptions& opt) {
  auto rhythm = std::make_unique<dancenet_rhythm>();
  rhythm->rhythm = with_status(DANCENET_ERROR_ARGUMENT, [&] { return audio::track_rhythm(song, opt); });
  return rhythm.release();
}

}  // namespace
}  // namespace dancenet::capi

using dancenet::capi::boundary;
using dancenet::capi::require;
using dancenet::capi::view;
using dancenet::capi::with_status;

extern "C" {

dancenet_status dancenet_rhythm_options_init(dancenet_rhythm_options* options) {
  return boundary([&] {
    require(options, "options");
    *options = dancenet_rhythm_options{};
  });
}

dancenet_status dancenet_rhythm_file(const char* music_path, const dancenet_rhythm_options* options,
                                     dancenet_rhythm** rhythm) {
  return boundary([&] {
    require(rhythm, "rhythm");
    *rhythm = nullptr;
    require(music_path, "music_path");
    const dancenet::audio::RhythmOptions opt = dancenet::capi::rhythm_options_of(options);
    const dancenet::audio::Analysis song =
        with_status(DANCENET_ERROR_IO, [&] { return dancenet::audio::analyze_file(music_path); });
    *rhythm = dancenet::capi::make_rhythm(song, opt);
  });
}

dancenet_status dancenet_rhythm_pcm(const float* samples, size_t frames, int channels, double sample_rate,
                                    const dancenet_rhythm_options* options, dancenet_rhythm** rhythm) {
  return boundary([&] {
    require(rhythm, "rhythm");
    *rhythm = nullptr;
    require(samples, "samples");
    const dancenet::audio::RhythmOptions opt = dancenet::capi::rhythm_options_of(options);
    *rhythm = dancenet::capi::make_rhythm(dancenet::capi::analyze_pcm(samples, frames, channels, sample_rate), opt);
  });
}

void dancenet_rhythm_free(dancenet_rhythm* rhythm) { delete rhythm; }

dancenet_status dancenet_rhythm_get_info(const dancenet_rhythm* rhythm, dancenet_rhythm_info* info) {
  return boundary([&] {
    require(rhythm, "rhythm");
    require(info, "info");
    const dancenet::audio::Rhythm& r = rhythm->rhythm;
    info->beats = r.beats.beats.size();
    info->tempo_bpm = r.beats.tempo_bpm;
    info->confidence = r.beats.confidence;
    info->beats_per_bar = r.bars.beats_per_bar;
    info->bar_confidence = r.bars.confidence;
  });
}

dancenet_status dancenet_rhythm_beat_times(const dancenet_rhythm* rhythm, const double** data, size_t* count) {
  return view(rhythm, "rhythm", data, count, [](const dancenet_rhythm& r) -> const std::vector<double>& { return r.rhythm.beats.beats; });
}

dancenet_status dancenet_rhythm_beat_in_bar(const dancenet_rhythm* rhythm, const int** data, size_t* count) {
  return view(rhythm, "rhythm", data, count, [](const dancenet_rhythm& r) -> const std::vector<int>& { return r.rhythm.bars.beat_in_bar; });
}

dancenet_status dancenet_rhythm_beat_in_phrase(const dancenet_rhythm* rhythm, const int** data, size_t* count) {
  return view(rhythm, "rhythm", data, count,
              [](const dancenet_rhythm& r) -> const std::vector<int>& { return r.rhythm.bars.beat_in_phrase; });
}

dancenet_status dancenet_rhythm_downbeats(const dancenet_rhythm* rhythm, const double** data, size_t* count) {
  return view(rhythm, "rhythm", data, count, [](const dancenet_rhythm& r) -> const std::vector<double>& { return r.rhythm.bars.downbeats; });
}

dancenet_status dancenet_rhythm_phrase_starts(const dancenet_rhythm* rhythm, const double** data, size_t* count) {
  return view(rhythm, "rhythm", data, count,
              [](const dancenet_rhythm& r) -> const std::vector<double>& { return r.rhythm.bars.phrase_starts; });
}

}  // extern "C"
