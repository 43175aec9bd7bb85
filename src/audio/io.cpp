// Decoding (libsndfile, in chunks), mono mix-down, resampling (libsoxr, streaming) and
// writing of audio files.
#include "dancenet/audio/io.hpp"

#include "dancenet/core/text.hpp"
#include "sndfile_blocks.hpp"

#include <sndfile.h>
#include <unistd.h>
#include <soxr.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <system_error>

namespace dancenet::audio {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw std::runtime_error(path + ": " + problem);
}

void check_rate(const std::string& what, int rate) {
  if (rate < 8000 || rate > 192000)
    fail(what, "sample rate " + std::to_string(rate) + " Hz is outside 8000..192000 Hz");
}

struct SndfileCloser {
  void operator()(SNDFILE* f) const { sf_close(f); }
};
using SndfileHandle = std::unique_ptr<SNDFILE, SndfileCloser>;

struct SoxrDeleter {
  void operator()(soxr_t s) const { soxr_delete(s); }
};
using SoxrHandle = std::unique_ptr<std::remove_pointer_t<soxr_t>, SoxrDeleter>;

// The checks libsndfile cannot phrase well: a missing path, a folder, an empty file.
void check_file(const std::string& path) {
  std::error_code ec;
  auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) fail(path, "no such file");
  if (fs::is_directory(status)) fail(path, "is a directory, not an audio file");
  if (fs::file_size(path, ec) == 0) fail(path, "empty file (0 bytes)");
}

// The channel count and rate of a source (a file's header, a caller's buffer).
void check_layout(const std::string& what, int channels, double rate) {
  if (channels <= 0 || channels > 64) fail(what, "unsupported channel count " + std::to_string(channels));
  if (!(rate > 0 && rate <= 768000)) {
    char hz[32];
    std::snprintf(hz, sizeof hz, "%.10g", rate);  // a file's integer rate as it is; NaN as "nan"
    fail(what, std::string("unsupported sample rate ") + hz + " Hz");
  }
}

// `frames` interleaved frames of `channels` samples → their mean (librosa's to_mono).
void mix_to_mono(const std::string& what, const float* interleaved, size_t frames, int channels, float* mono) {
  for (size_t i = 0; i < frames; ++i) {
    float s = 0;
    for (int c = 0; c < channels; ++c) s += interleaved[i * channels + c];
    s /= float(channels);
    if (!std::isfinite(s)) fail(what, "contains non-finite (NaN or infinite) samples");
    mono[i] = s;
  }
}

// Pushes mono input at the file's rate through soxr (or straight through when the rates
// agree) and hands the output to the sink.
class Resampler {
 public:
  Resampler(const std::string& path, double in_rate, double out_rate, const SampleSink& sink)
      : path_(path), sink_(sink), out_(kOutChunk) {
    if (in_rate == out_rate) return;
    soxr_error_t err = nullptr;
    soxr_io_spec_t io = soxr_io_spec(SOXR_FLOAT32_I, SOXR_FLOAT32_I);
    soxr_quality_spec_t q = soxr_quality_spec(SOXR_HQ, 0);
    // One thread: the analysis is a pipeline stage of its own, and soxr's OpenMP threads
    // only contend with the caller's.
    soxr_runtime_spec_t rt = soxr_runtime_spec(1);
    soxr_.reset(soxr_create(in_rate, out_rate, 1, &err, &io, &q, &rt));
    if (err || !soxr_) fail(path, std::string("cannot create the resampler: ") + (err ? err : "?"));
  }

  void push(const float* in, size_t n) {
    if (!soxr_) {
      deliver(in, n);
      return;
    }
    while (n > 0) {
      size_t used = 0, made = 0;
      soxr_error_t err = soxr_process(soxr_.get(), in, n, &used, out_.data(), out_.size(), &made);
      if (err) fail(path_, std::string("resampling failed: ") + err);
      deliver(out_.data(), made);
      in += used;
      n -= used;
    }
  }

  // Flushes the resampler's delay line (soxr: a null input means end of stream).
  void finish() {
    if (!soxr_) return;
    for (;;) {
      size_t made = 0;
      soxr_error_t err = soxr_process(soxr_.get(), nullptr, 0, nullptr, out_.data(), out_.size(), &made);
      if (err) fail(path_, std::string("resampling failed: ") + err);
      if (made == 0) break;
      deliver(out_.data(), made);
    }
  }

  size_t delivered() const { return total_; }

 private:
  static constexpr size_t kOutChunk = 1 << 16;
  void deliver(const float* p, size_t n) {
    if (n == 0) return;
    total_ += n;
    sink_(p, n);
  }
  std::string path_;
  const SampleSink& sink_;
  SoxrHandle soxr_;
  std::vector<float> out_;
  size_t total_ = 0;
};

}  // namespace

size_t stream_audio(const std::string& path, const SampleSink& sink, int target_rate) {
  check_rate("target rate", target_rate);
  check_file(path);
  SF_INFO info{};
  std::string error;
  SndfileHandle file(open_sndfile([&] { return sf_open(path.c_str(), SFM_READ, &info); }, error));
  if (!file) fail(path, "not a readable audio file (" + error + ")");
  check_layout(path, info.channels, info.samplerate);
  // info.frames is the header's claim (unknown for some streams: then it is huge or 0);
  // the decoded count is what is checked, as the samples arrive.
  const double max_frames = kMaxDurationSeconds * info.samplerate;
  if (info.frames > 0 && info.frames != SF_COUNT_MAX && double(info.frames) > max_frames)
    fail(path, "audio lasts " + std::to_string(int(info.frames / info.samplerate / 60)) +
                   " minutes, longer than the limit of " + std::to_string(int(kMaxDurationSeconds / 60)) +
                   " minutes");

  Resampler resampler(path, info.samplerate, target_rate, sink);
  const int ch = info.channels;
  constexpr sf_count_t kChunkFrames = 8192;
  std::vector<float> interleaved(size_t(kChunkFrames) * ch), mono(kChunkFrames);
  double decoded = 0;
  for (;;) {
    sf_count_t got = sf_readf_float(file.get(), interleaved.data(), kChunkFrames);
    if (got <= 0) break;
    mix_to_mono(path, interleaved.data(), size_t(got), ch, mono.data());
    decoded += double(got);
    if (decoded > max_frames)
      fail(path, "audio is longer than the limit of " + std::to_string(int(kMaxDurationSeconds / 60)) +
                     " minutes");
    resampler.push(mono.data(), size_t(got));
  }
  if (sf_error(file.get()) != SF_ERR_NO_ERROR)
    fail(path, std::string("decoding failed: ") + sf_strerror(file.get()));
  if (decoded == 0) fail(path, "contains no audio samples (zero-length audio)");
  resampler.finish();
  return resampler.delivered();
}

Audio pcm_to_audio(const std::string& what, const float* interleaved, size_t frames, int channels, double sample_rate,
                   int target_rate) {
  check_rate("target rate", target_rate);
  check_layout(what, channels, sample_rate);
  if (!interleaved || frames == 0) fail(what, "contains no audio samples (zero-length audio)");
  if (double(frames) > kMaxDurationSeconds * sample_rate)
    fail(what, "audio is longer than the limit of " + std::to_string(int(kMaxDurationSeconds / 60)) + " minutes");
  Audio audio;
  audio.sample_rate = target_rate;
  const SampleSink sink = [&](const float* p, size_t n) { audio.samples.insert(audio.samples.end(), p, p + n); };
  Resampler resampler(what, sample_rate, target_rate, sink);
  constexpr size_t kChunkFrames = 8192;
  std::vector<float> mono(kChunkFrames);
  for (size_t at = 0; at < frames; at += kChunkFrames) {
    const size_t n = std::min(kChunkFrames, frames - at);
    mix_to_mono(what, interleaved + at * channels, n, channels, mono.data());
    resampler.push(mono.data(), n);
  }
  resampler.finish();
  if (audio.samples.empty()) fail(what, "too short to resample to " + std::to_string(target_rate) + " Hz");
  return audio;
}

Audio load_audio(const std::string& path, int target_rate) {
  Audio audio;
  audio.sample_rate = target_rate;
  stream_audio(path, [&](const float* p, size_t n) { audio.samples.insert(audio.samples.end(), p, p + n); },
               target_rate);
  audio.samples.shrink_to_fit();
  return audio;
}

void write_audio(const std::string& path, const std::vector<float>& mono, int sample_rate) {
  check_rate(path, sample_rate);
  const std::string ext = core::lower_extension(path);
  int format = 0;
  if (ext == ".wav") format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  else if (ext == ".flac") format = SF_FORMAT_FLAC | SF_FORMAT_PCM_16;
  else if (ext == ".ogg") format = SF_FORMAT_OGG | SF_FORMAT_VORBIS;
  else if (ext == ".mp3") format = SF_FORMAT_MPEG | SF_FORMAT_MPEG_LAYER_III;
  else fail(path, "unknown audio extension '" + ext + "' (use .wav, .flac, .ogg or .mp3)");
  for (float s : mono)
    if (!std::isfinite(s)) fail(path, "refusing to write non-finite (NaN or infinite) samples");
  if (mono.empty()) fail(path, "refusing to write zero-length audio");

  // The temporary keeps the real extension last: some formats are checked by name.
  fs::path target(path);
  fs::path tmp = target.parent_path() / (".tmp-" + target.stem().string() + "-" +
                                          std::to_string(::getpid()) + target.extension().string());
  SF_INFO info{};
  info.samplerate = sample_rate;
  info.channels = 1;
  info.format = format;
  {
    std::string error;
    SndfileHandle file(open_sndfile([&] { return sf_open(tmp.c_str(), SFM_WRITE, &info); }, error));
    if (!file) fail(path, "cannot write: " + error);
    sf_command(file.get(), SFC_SET_CLIPPING, nullptr, SF_TRUE);
    if (!write_in_blocks(file.get(), mono.data(), mono.size())) {
      std::string why = sf_strerror(file.get());
      file.reset();
      fs::remove(tmp);
      fail(path, "write failed: " + why);
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp);
    fail(path, "cannot rename the written file into place: " + ec.message());
  }
}

void write_text_file(const std::string& path, const std::string& text) {
  fs::path target(path);
  fs::path tmp = target.parent_path() / (".tmp-" + target.filename().string() + "-" + std::to_string(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) fail(path, "cannot write (cannot create a file in its folder)");
    out << text;
    out.close();
    if (!out) {
      fs::remove(tmp);
      fail(path, "write failed");
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp);
    fail(path, "cannot rename the written file into place: " + ec.message());
  }
}

}  // namespace dancenet::audio
