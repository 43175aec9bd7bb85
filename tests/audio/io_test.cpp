// Decoding, mixing, resampling and writing: round trips through every format libsndfile
// writes, and one clear error for each kind of bad input.
#include "dancenet/audio/io.hpp"
#include "dancenet/audio/encode.hpp"

#include "common/files.hpp"
#include "common/one_line.hpp"
#include "common/mutation_fuzz.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <ogg/ogg.h>
#include <sndfile.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>


namespace dancenet::audio {
namespace {

namespace fs = std::filesystem;

std::vector<float> sine(double freq, double seconds, int rate, double amp = 0.5) {
  std::vector<float> x(size_t(seconds * rate));
  for (size_t i = 0; i < x.size(); ++i) x[i] = float(amp * std::sin(2 * M_PI * freq * i / rate));
  return x;
}

// Writes interleaved float frames with libsndfile in the given format.
void write_raw(const std::string& path, const std::vector<float>& frames, int channels, int rate, int format) {
  SF_INFO info{};
  info.samplerate = rate;
  info.channels = channels;
  info.format = format;
  SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
  ASSERT_NE(f, nullptr) << sf_strerror(nullptr);
  sf_writef_float(f, frames.data(), frames.size() / channels);
  sf_close(f);
}

// Correlation of a decoded signal with the expected one, searching a small lag range
// (codecs such as MP3 add a delay).
double best_correlation(const std::vector<float>& got, const std::vector<float>& want, int max_lag) {
  double best = -1;
  for (int lag = 0; lag <= max_lag; ++lag) {
    double sxy = 0, sxx = 0, syy = 0;
    size_t n = std::min(want.size(), got.size() > size_t(lag) ? got.size() - lag : 0);
    for (size_t i = 2000; i + 2000 < n; ++i) {
      sxy += double(got[i + lag]) * want[i];
      sxx += double(got[i + lag]) * got[i + lag];
      syy += double(want[i]) * want[i];
    }
    if (sxx > 0 && syy > 0) best = std::max(best, sxy / std::sqrt(sxx * syy));
  }
  return best;
}

// load_audio refuses the file with one line that names it and, when given, says `problem`.
::testing::AssertionResult refused(const std::string& path, const std::string& problem = "") {
  return test::throws_one_clear_line([&] { load_audio(path); }, path, problem);
}

TEST(AudioIo, EveryWrittenFormatRoundTrips) {
  const test::TempDir dir;
  auto x = sine(440, 1.0, kSampleRate);
  for (std::string ext : {".wav", ".flac", ".ogg", ".mp3"}) {
    std::string path = dir.file("tone" + ext);
    write_audio(path, x, kSampleRate);
    Audio a = load_audio(path);
    EXPECT_EQ(a.sample_rate, kSampleRate);
    EXPECT_NEAR(a.duration(), 1.0, ext == ".mp3" ? 0.1 : 1e-3) << ext;
    EXPECT_GT(best_correlation(a.samples, x, 3000), ext == ".wav" || ext == ".flac" ? 0.9999 : 0.99) << ext;
  }
}

// A song-length Vorbis file: Debian 12's libsndfile crashes inside libvorbis when it is
// handed 3 minutes in one write, so write_audio (and encode_ogg_vorbis) write in blocks.
TEST(AudioIo, ThreeMinutesOfVorbisWriteAndReadBack) {
  const test::TempDir dir;
  const std::string path = dir.file("long.ogg");
  write_audio(path, sine(440, 180.0, kSampleRate), kSampleRate);
  EXPECT_NEAR(load_audio(path).duration(), 180.0, 1e-3);
}

// The same samples encode to the same bytes (libsndfile alone gives each stream a random
// serial number), and the rewritten pages' checksums hold: libogg's page reader takes every
// page (a wrong CRC is a gap, -1), all of one fixed serial, and the stream decodes whole.
TEST(AudioIo, VorbisInMemoryIsTheSameBytesEveryTime) {
  const std::vector<float> x = sine(440, 5.0, kSampleRate, 0.5);
  const std::string a = encode_ogg_vorbis("tone", x, kSampleRate, 0.1), b = encode_ogg_vorbis("tone", x, kSampleRate, 0.1);
  EXPECT_TRUE(a == b);
  ogg_sync_state sync;
  ogg_sync_init(&sync);
  char* buffer = ogg_sync_buffer(&sync, long(a.size()));
  std::memcpy(buffer, a.data(), a.size());
  ogg_sync_wrote(&sync, long(a.size()));
  ogg_page page;
  int pages = 0, result = 0;
  size_t bytes = 0;
  while ((result = ogg_sync_pageout(&sync, &page)) != 0) {
    ASSERT_EQ(result, 1) << "a page libogg refuses, after " << pages;
    EXPECT_EQ(ogg_page_serialno(&page), 0x646e6364) << "page " << pages;
    bytes += size_t(page.header_len + page.body_len);
    ++pages;
  }
  ogg_sync_clear(&sync);
  EXPECT_GT(pages, 2);
  EXPECT_EQ(bytes, a.size());
  const test::TempDir dir;
  const std::string path = dir.file("tone.ogg");
  std::ofstream(path, std::ios::binary) << a;
  EXPECT_NEAR(load_audio(path).duration(), 5.0, 1e-3);
}

TEST(AudioIo, PcmDepthsAndFloatDecodeAlike) {
  const test::TempDir dir;
  auto x = sine(300, 0.5, kSampleRate, 0.7);
  for (int sub : {SF_FORMAT_PCM_U8, SF_FORMAT_PCM_16, SF_FORMAT_PCM_24, SF_FORMAT_PCM_32, SF_FORMAT_FLOAT}) {
    std::string path = dir.file("d" + std::to_string(sub) + ".wav");
    write_raw(path, x, 1, kSampleRate, SF_FORMAT_WAV | sub);
    Audio a = load_audio(path);
    ASSERT_EQ(a.samples.size(), x.size());
    double tol = sub == SF_FORMAT_PCM_U8 ? 1.0 / 64 : 1e-4;
    for (size_t i = 0; i < x.size(); i += 97) EXPECT_NEAR(a.samples[i], x[i], tol) << sub;
  }
}

TEST(AudioIo, StereoIsAveragedToMono) {
  const test::TempDir dir;
  auto l = sine(200, 0.5, kSampleRate, 0.4), r = sine(500, 0.5, kSampleRate, 0.2);
  std::vector<float> inter(l.size() * 2);
  for (size_t i = 0; i < l.size(); ++i) inter[2 * i] = l[i], inter[2 * i + 1] = r[i];
  std::string path = dir.file("stereo.wav");
  write_raw(path, inter, 2, kSampleRate, SF_FORMAT_WAV | SF_FORMAT_FLOAT);
  Audio a = load_audio(path);
  ASSERT_EQ(a.samples.size(), l.size());
  for (size_t i = 0; i < l.size(); i += 101) EXPECT_NEAR(a.samples[i], 0.5f * (l[i] + r[i]), 1e-6);
}

TEST(AudioIo, ResamplesToTheTargetRate) {
  const test::TempDir dir;
  for (int rate : {8000, 44100, 48000, 96000}) {
    auto x = sine(1000, 2.0, rate);
    std::string path = dir.file("r" + std::to_string(rate) + ".flac");
    write_raw(path, x, 1, rate, SF_FORMAT_FLAC | SF_FORMAT_PCM_24);
    Audio a = load_audio(path);
    EXPECT_NEAR(double(a.samples.size()), 2.0 * kSampleRate, 2) << rate;
    EXPECT_GT(best_correlation(a.samples, sine(1000, 2.0, kSampleRate), 200), 0.999) << rate;
  }
  // Content above the new Nyquist frequency is filtered out, not aliased.
  auto high = sine(15000, 1.0, 44100);
  std::string path = dir.file("high.wav");
  write_raw(path, high, 1, 44100, SF_FORMAT_WAV | SF_FORMAT_FLOAT);
  Audio a = load_audio(path);
  double rms = 0;
  for (float s : a.samples) rms += double(s) * s;
  EXPECT_LT(std::sqrt(rms / a.samples.size()), 1e-3);
}

TEST(AudioIo, StreamingDeliversTheSameSamplesAsLoading) {
  const test::TempDir dir;
  auto x = sine(440, 3.0, 44100);
  std::string path = dir.file("s.wav");
  write_raw(path, x, 1, 44100, SF_FORMAT_WAV | SF_FORMAT_PCM_16);
  Audio a = load_audio(path);
  std::vector<float> streamed;
  size_t calls = 0;
  size_t n = stream_audio(path, [&](const float* p, size_t k) {
    ++calls;
    streamed.insert(streamed.end(), p, p + k);
  });
  EXPECT_EQ(n, a.samples.size());
  EXPECT_EQ(streamed, a.samples);
  EXPECT_GT(calls, 1u);  // chunked, not one buffer
}

TEST(AudioIo, BadInputsGiveOneLineErrors) {
  const test::TempDir dir;
  EXPECT_TRUE(refused(dir.file("missing.wav"), "no such file"));
  EXPECT_TRUE(refused(dir.path(), "directory"));
  std::string empty = dir.file("empty.wav");
  std::ofstream(empty).close();
  EXPECT_TRUE(refused(empty, "empty"));

  std::string good = dir.file("good.wav");
  write_audio(good, sine(440, 0.2, kSampleRate), kSampleRate);
  std::string bytes;
  {
    std::ifstream in(good, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::string truncated = dir.file("truncated.wav");
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, 20);
  EXPECT_TRUE(refused(truncated, "not a readable audio file"));

  std::string junk = dir.file("junk.mp3");
  {
    std::mt19937 rng(1);
    std::ofstream out(junk, std::ios::binary);
    out << "this is not audio at all\n";
    for (int i = 0; i < 4000; ++i) out.put(char(rng() % 26 + 'a'));
  }
  EXPECT_TRUE(refused(junk));

  std::string zero = dir.file("zero.wav");
  write_raw(zero, {}, 1, kSampleRate, SF_FORMAT_WAV | SF_FORMAT_PCM_16);
  EXPECT_TRUE(refused(zero, "no audio samples"));

  std::string nan = dir.file("nan.wav");
  std::vector<float> x = sine(440, 0.1, kSampleRate);
  x[100] = std::nanf("");
  write_raw(nan, x, 1, kSampleRate, SF_FORMAT_WAV | SF_FORMAT_FLOAT);
  EXPECT_TRUE(refused(nan, "non-finite"));
}

TEST(AudioIo, WriteRefusesBadRequestsAndLeavesNothing) {
  const test::TempDir dir;
  auto x = sine(440, 0.1, kSampleRate);
  EXPECT_THROW(write_audio(dir.file("a.xyz"), x, kSampleRate), std::runtime_error);
  EXPECT_THROW(write_audio(dir.file("a.wav"), x, 12), std::runtime_error);
  EXPECT_THROW(write_audio(dir.file("a.wav"), {}, kSampleRate), std::runtime_error);
  x[3] = INFINITY;
  EXPECT_THROW(write_audio(dir.file("a.wav"), x, kSampleRate), std::runtime_error);
  EXPECT_THROW(write_audio(dir.file("no/such/dir/a.wav"), sine(440, 0.1, kSampleRate), kSampleRate),
               std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

}  // namespace
}  // namespace dancenet::audio

namespace dancenet::audio {
namespace {

// Random byte mutations of small valid files: decoding either works or throws a
// std::runtime_error naming the file; it never crashes or hangs.
TEST(AudioIo, MutatedFilesDecodeOrFailCleanly) {
  const test::TempDir dir;
  std::vector<float> x(2205);
  for (size_t i = 0; i < x.size(); ++i) x[i] = float(0.3 * std::sin(0.05 * i));
  unsigned seed = 42;
  for (std::string ext : {".wav", ".flac", ".ogg"}) {
    SCOPED_TRACE(ext);
    const std::string clean = dir.file("clean" + ext);
    write_audio(clean, x, kSampleRate);
    test::Mutations m;
    m.seed = seed++;
    m.files = 60;
    m.max_edits = 8;
    m.max_erase = 16;
    const test::FuzzOutcome outcome =
        test::fuzz_mutations(test::read_bytes(clean), dir.file("mutant" + ext), m, [](const std::string& p) {
          for (float s : load_audio(p).samples) ASSERT_TRUE(std::isfinite(s));
        });
    EXPECT_GT(outcome.rejected, 0);  // the mutations do reach the error paths
  }
}

}  // namespace
}  // namespace dancenet::audio
