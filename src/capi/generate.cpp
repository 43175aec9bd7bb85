// Models and generation: dancenet_model_open, dancenet_generate_file / _pcm, and the
// options (the bar model among them), through the steps `dancenet generate` takes (generate/song_file.hpp).
#include "boundary.hpp"
#include "handles.hpp"

#include "dancenet/audio/bar_model_file.hpp"
#include "dancenet/audio/beats_file.hpp"
#include "dancenet/audio/io.hpp"
#include "dancenet/generate/song_file.hpp"

#include <memory>
#include <optional>
#include <string>

namespace dancenet::capi {
namespace {

// The options' beats: the caller's times (their checks: increasing, at least 2, within the
// song: an argument failure) or tracked ones (at the caller's tempo, which dance_options
// checked; no pulse is DANCENET_ERROR_FAILED), in messages as the CLI's.
audio::BeatTrack beats_of(const audio::Analysis& song, const std::string& name, const dancenet_options* o) {
  if (!o || !o->beats) return generate::dance_beats(song, name, o ? o->tempo_bpm : 0, nullptr, "");
  const std::vector<double> given(o->beats, o->beats + o->beat_count);
  return with_status(DANCENET_ERROR_ARGUMENT, [&] { return generate::dance_beats(song, name, 0, &given, "options.beats"); });
}

// The C options as the CLI's (its checks: fps 30 or 60, variation 0..3, a tempo or beats but
// not both: check_beat_options), then as DanceOptions.
generate::DanceOptions dance_options(const dancenet_options* o) {
  dancenet_options d;
  dancenet_options_init(&d);
  if (!o) o = &d;
  check_beat_options(o->tempo_bpm, o->beats, o->beat_count);
  if (o->fps != 30 && o->fps != 60)
    throw Failure(DANCENET_ERROR_ARGUMENT, "options.fps must be 30 or 60, not " + std::to_string(o->fps));
  if (!(o->variation >= 0 && o->variation <= 3))
    throw Failure(DANCENET_ERROR_ARGUMENT, "options.variation must be in 0..3, not " + std::to_string(o->variation));
  generate::SongFileOptions f;
  f.seed = o->seed;
  f.fps = o->fps;
  f.variation = o->variation;
  f.knot_slopes = o->knot_slopes != 0;
  f.plant_feet = o->plant_feet != 0;
  return generate::dance_options(f);
}

// The dance for an analysed song, as a handle with its flat views; its bars by `bar_model`.
dancenet_dance* make_dance(const dancenet_model* m, const audio::Analysis& song, const std::string& name,
                           const std::string& song_file, const dancenet_options* o, generate::DanceOptions opt,
                           std::optional<audio::BarModel> bar_model) {
  const audio::BeatTrack beats = beats_of(song, name, o);
  auto d = std::make_unique<dancenet_dance>();
  d->bar_model = std::move(bar_model);
  opt.bar_model = d->bar_model ? &*d->bar_model : nullptr;
  d->dance = generate::generate_dance(m->checkpoint, song, beats, opt);
  d->song_file = song_file;
  d->beat_confidence = beats.confidence;
  const motion::Motion& mo = d->dance.motion;
  d->roots.reserve(size_t(mo.frames()) * 3);
  for (const Eigen::Vector3f& p : mo.root_positions) d->roots.insert(d->roots.end(), p.data(), p.data() + 3);
  d->rotations.reserve(mo.local_rotations.size() * 4);
  for (const Eigen::Quaternionf& q : mo.local_rotations)
    d->rotations.insert(d->rotations.end(), q.coeffs().data(), q.coeffs().data() + 4);  // x y z w
  d->key_poses = generate::key_poses(d->dance);
  return d.release();
}

}  // namespace

void check_beat_options(double tempo_bpm, const double* beats, size_t beat_count) {
  with_status(DANCENET_ERROR_ARGUMENT, [&] { generate::check_tempo(tempo_bpm); });
  if (beats && tempo_bpm != 0) throw Failure(DANCENET_ERROR_ARGUMENT, "options.beats excludes options.tempo_bpm");
  if (beats && beat_count > audio::kMaxBeatsInFile)
    throw Failure(DANCENET_ERROR_ARGUMENT, "options.beats: " + std::to_string(beat_count) +
                                               " beats, more than the limit of " + std::to_string(audio::kMaxBeatsInFile));
}

std::optional<audio::BarModel> read_bar_model_option(const char* path) {
  if (!path || !*path) return std::nullopt;
  return with_status(DANCENET_ERROR_IO, [&] { return audio::read_bar_model(path); });
}

audio::Analysis analyze_pcm(const float* samples, size_t frames, int channels, double sample_rate) {
  const audio::Audio a = with_status(DANCENET_ERROR_ARGUMENT, [&] {
    return audio::pcm_to_audio(kPcmName, samples, frames, channels, sample_rate);
  });
  return audio::analyze(a.samples);
}

}  // namespace dancenet::capi

using dancenet::capi::boundary;
using dancenet::capi::require;
using dancenet::capi::with_status;

extern "C" {

dancenet_status dancenet_options_init(dancenet_options* options) {
  return boundary([&] {
    require(options, "options");
    const dancenet::generate::SongFileOptions cli;  // `dancenet generate`'s defaults
    options->seed = cli.seed;
    options->fps = cli.fps;
    options->variation = cli.variation;
    options->knot_slopes = cli.knot_slopes;
    options->plant_feet = cli.plant_feet;
    options->tempo_bpm = cli.tempo_bpm;
    options->beats = nullptr;
    options->beat_count = 0;
    options->bar_model = nullptr;
  });
}

dancenet_status dancenet_model_open(const char* path, dancenet_model** model) {
  return boundary([&] {
    require(model, "model");
    *model = nullptr;
    auto m = std::make_unique<dancenet_model>();
    m->checkpoint = with_status(DANCENET_ERROR_IO, [&] { return dancenet::generate::load_dance_checkpoint(path ? path : ""); });
    *model = m.release();
  });
}

void dancenet_model_free(dancenet_model* model) { delete model; }

dancenet_status dancenet_generate_file(const dancenet_model* model, const char* music_path,
                                       const dancenet_options* options, dancenet_dance** dance) {
  return boundary([&] {
    require(dance, "dance");
    *dance = nullptr;
    require(model, "model");
    require(music_path, "music_path");
    const dancenet::generate::DanceOptions opt = dancenet::capi::dance_options(options);
    auto bars = dancenet::capi::read_bar_model_option(options ? options->bar_model : nullptr);  // before the song
    const dancenet::audio::Analysis song =
        with_status(DANCENET_ERROR_IO, [&] { return dancenet::audio::analyze_file(music_path); });
    *dance = dancenet::capi::make_dance(model, song, music_path, music_path, options, opt, std::move(bars));
  });
}

dancenet_status dancenet_generate_pcm(const dancenet_model* model, const float* samples, size_t frames, int channels,
                                      double sample_rate, const dancenet_options* options, dancenet_dance** dance) {
  return boundary([&] {
    require(dance, "dance");
    *dance = nullptr;
    require(model, "model");
    require(samples, "samples");
    const dancenet::generate::DanceOptions opt = dancenet::capi::dance_options(options);
    auto bars = dancenet::capi::read_bar_model_option(options ? options->bar_model : nullptr);  // before the song
    const dancenet::audio::Analysis song = dancenet::capi::analyze_pcm(samples, frames, channels, sample_rate);
    *dance = dancenet::capi::make_dance(model, song, dancenet::capi::kPcmName, "", options, opt, std::move(bars));
  });
}

void dancenet_dance_free(dancenet_dance* dance) { delete dance; }

}  // extern "C"
