// Audio for callers: a file decoded (audio::load_audio), and the analysis of a buffer: beat
// times (`dancenet beats`) and frame features (`dancenet features`' frame_features), in
// blocks the caller releases with dancenet_free.
#include "boundary.hpp"
#include "handles.hpp"

#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/io.hpp"

#include <cstdlib>
#include <cstring>
#include <string>

namespace {

// A malloc'ed copy of `n` values (never null: a block of one when n is 0).
template <class T>
T* copy_out(const T* values, size_t n) {
  T* block = static_cast<T*>(std::malloc(n ? n * sizeof(T) : 1));
  if (!block) throw std::bad_alloc();
  if (n) std::memcpy(block, values, n * sizeof(T));
  return block;
}

}  // namespace

using dancenet::capi::boundary;
using dancenet::capi::require;
using dancenet::capi::with_status;

extern "C" {

dancenet_status dancenet_load_audio(const char* path, int sample_rate, float** samples, size_t* count) {
  return boundary([&] {
    require(samples, "samples");
    *samples = nullptr;
    require(count, "count");
    require(path, "path");
    const int rate = sample_rate == 0 ? dancenet::audio::kSampleRate : sample_rate;
    if (rate < 8000 || rate > 192000)
      throw dancenet::capi::Failure(DANCENET_ERROR_ARGUMENT, "sample_rate " + std::to_string(sample_rate) +
                                                                 " Hz is outside 8000..192000 Hz");
    const dancenet::audio::Audio a = with_status(DANCENET_ERROR_IO, [&] { return dancenet::audio::load_audio(path, rate); });
    *samples = copy_out(a.samples.data(), a.samples.size());
    *count = a.samples.size();
  });
}

dancenet_status dancenet_beats(const float* samples, size_t frames, int channels, double sample_rate, double** times,
                               size_t* count) {
  return boundary([&] {
    require(times, "times");
    *times = nullptr;
    require(count, "count");
    require(samples, "samples");
    const dancenet::audio::BeatTrack track =
        dancenet::audio::track_beats(dancenet::capi::analyze_pcm(samples, frames, channels, sample_rate));
    *times = copy_out(track.beats.data(), track.beats.size());
    *count = track.beats.size();
  });
}

dancenet_status dancenet_features(const float* samples, size_t frames, int channels, double sample_rate, float** features,
                                  size_t* rows, size_t* cols) {
  return boundary([&] {
    require(features, "features");
    *features = nullptr;
    require(rows, "rows");
    require(cols, "cols");
    require(samples, "samples");
    const dancenet::audio::Analysis a = dancenet::capi::analyze_pcm(samples, frames, channels, sample_rate);
    *features = copy_out(a.frames.data(), size_t(a.frames.size()));  // row-major (audio::Matrix)
    *rows = size_t(a.frames.rows());
    *cols = size_t(a.frames.cols());
  });
}

}  // extern "C"
