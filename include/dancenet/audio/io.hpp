// Decoding and writing audio files (libsndfile), mixing to mono and resampling (libsoxr).
//
// Reads anything libsndfile decodes: WAV (PCM 8/16/24/32, float), FLAC, OGG Vorbis, MP3,
// AIFF, ...; any channel count (mixed down by averaging, like librosa's to_mono) and any
// sample rate (resampled with soxr's high-quality setting, librosa's default "soxr_hq").
// Bad input throws std::runtime_error with one line naming the file and the problem.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "dancenet/audio/constants.hpp"

namespace dancenet::audio {

// A mono signal, samples in [-1, 1] (nominally), at `sample_rate` Hz.
struct Audio {
  std::vector<float> samples;
  int sample_rate = kSampleRate;
  double duration() const { return sample_rate > 0 ? double(samples.size()) / sample_rate : 0.0; }
};

// Decodes `path`, mixes to mono and resamples to `target_rate` Hz (8000..192000).
// Memory: the decoded output plus a fixed ~1 MB of buffers (the file is read in chunks).
// Throws on a missing file, a directory, an empty or undecodable file, a file with no
// samples, non-finite samples, or audio longer than kMaxDurationSeconds.
Audio load_audio(const std::string& path, int target_rate = kSampleRate);

// A caller's PCM buffer as load_audio reads a file: `frames` frames of `channels`
// interleaved float samples (1: mono, 2: stereo L R L R ..., up to 64) at `sample_rate` Hz
// (any rate in (0, 768000]), mixed to mono and resampled to `target_rate` Hz. `what` names the
// buffer in errors. Throws on a null or empty buffer, a bad channel count or rate, non-finite
// samples, or audio longer than kMaxDurationSeconds.
Audio pcm_to_audio(const std::string& what, const float* interleaved, size_t frames, int channels,
                   double sample_rate, int target_rate = kSampleRate);

// Writes a mono signal, format chosen by the extension: .wav (PCM 16), .flac (PCM 16),
// .ogg (Vorbis), .mp3 (MPEG layer III). Samples outside [-1, 1] are clipped. Written to a
// temporary file in the same folder and renamed, so a failed write leaves nothing behind.
// Throws on an unknown extension, non-finite samples, a bad rate, or an I/O failure.
void write_audio(const std::string& path, const std::vector<float>& mono, int sample_rate);

// Writes `text` to `path` through a temporary file in the same folder and a rename, so a
// reader never sees half a file (used for the beat and feature outputs of the CLI).
void write_text_file(const std::string& path, const std::string& text);

// Streaming decode: calls `sink(chunk, count)` with consecutive pieces of the mono,
// resampled signal (count > 0), so an hour of audio never has to be in memory at once.
// Returns the total number of samples delivered. Same errors as load_audio.
using SampleSink = std::function<void(const float* chunk, size_t count)>;
size_t stream_audio(const std::string& path, const SampleSink& sink, int target_rate = kSampleRate);

}  // namespace dancenet::audio
