// The C API given bad input: every call returns a status and leaves a one-line message naming
// the input and the problem, outputs cleared; nothing crashes, aborts or throws across.
#include "capi_song.hpp"
#include "common/command.hpp"
#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace dancenet {
namespace {

using test::capi_default_model;
using test::capi_song;

// `status` is `want` and the thread's message is one clear line naming `input` and `problem`.
::testing::AssertionResult fails(dancenet_status status, dancenet_status want, const std::string& input,
                                 const std::string& problem = "") {
  if (status != want)
    return ::testing::AssertionFailure() << "status " << status << ", want " << want << " (" << dancenet_last_error() << ")";
  return test::is_one_clear_line(dancenet_last_error(), input, problem);
}

const std::vector<float> kSecond(22050, 0.1f);

TEST(CApiBadInput, NullPointersAreArgumentErrors) {
  dancenet_dance* d = reinterpret_cast<dancenet_dance*>(1);
  EXPECT_TRUE(fails(dancenet_generate_file(capi_default_model(), nullptr, nullptr, &d), DANCENET_ERROR_ARGUMENT,
                    "music_path", "must not be NULL"));
  EXPECT_EQ(d, nullptr);
  EXPECT_TRUE(fails(dancenet_generate_file(nullptr, capi_song().c_str(), nullptr, &d), DANCENET_ERROR_ARGUMENT, "model"));
  EXPECT_TRUE(fails(dancenet_generate_file(capi_default_model(), capi_song().c_str(), nullptr, nullptr),
                    DANCENET_ERROR_ARGUMENT, "dance"));
  EXPECT_TRUE(fails(dancenet_generate_pcm(capi_default_model(), nullptr, 100, 1, 22050, nullptr, &d),
                    DANCENET_ERROR_ARGUMENT, "samples"));
  EXPECT_TRUE(fails(dancenet_model_open(nullptr, nullptr), DANCENET_ERROR_ARGUMENT, "model"));
  EXPECT_TRUE(fails(dancenet_options_init(nullptr), DANCENET_ERROR_ARGUMENT, "options"));
  dancenet_dance_info info;
  EXPECT_TRUE(fails(dancenet_dance_get_info(nullptr, &info), DANCENET_ERROR_ARGUMENT, "dance"));
  double confidence = 0;
  EXPECT_TRUE(fails(dancenet_dance_beat_confidence(nullptr, &confidence), DANCENET_ERROR_ARGUMENT, "dance"));
  const float* view = nullptr;
  size_t n = 0;
  EXPECT_TRUE(fails(dancenet_dance_rotations(nullptr, &view, &n), DANCENET_ERROR_ARGUMENT, "dance"));
  EXPECT_TRUE(fails(dancenet_export_file(nullptr, "x.glb", DANCENET_SAMPLING_LINEAR), DANCENET_ERROR_ARGUMENT, "dance"));
  EXPECT_TRUE(fails(dancenet_export_player(nullptr, "x.html", nullptr), DANCENET_ERROR_ARGUMENT, "dance"));
  double* times = reinterpret_cast<double*>(1);
  EXPECT_TRUE(fails(dancenet_beats(nullptr, 10, 1, 22050, &times, &n), DANCENET_ERROR_ARGUMENT, "samples"));
  EXPECT_EQ(times, nullptr);
  EXPECT_TRUE(fails(dancenet_features(kSecond.data(), kSecond.size(), 1, 22050, nullptr, &n, &n), DANCENET_ERROR_ARGUMENT,
                    "features"));
  dancenet_rhythm* r = reinterpret_cast<dancenet_rhythm*>(1);
  EXPECT_TRUE(fails(dancenet_rhythm_file(nullptr, nullptr, &r), DANCENET_ERROR_ARGUMENT, "music_path"));
  EXPECT_EQ(r, nullptr);
  EXPECT_TRUE(fails(dancenet_rhythm_file(capi_song().c_str(), nullptr, nullptr), DANCENET_ERROR_ARGUMENT, "rhythm"));
  EXPECT_TRUE(fails(dancenet_rhythm_pcm(nullptr, 10, 1, 22050, nullptr, &r), DANCENET_ERROR_ARGUMENT, "samples"));
  EXPECT_TRUE(fails(dancenet_rhythm_options_init(nullptr), DANCENET_ERROR_ARGUMENT, "options"));
  dancenet_rhythm_info rhythm_info;
  EXPECT_TRUE(fails(dancenet_rhythm_get_info(nullptr, &rhythm_info), DANCENET_ERROR_ARGUMENT, "rhythm"));
  const int* positions = nullptr;
  EXPECT_TRUE(fails(dancenet_rhythm_beat_in_bar(nullptr, &positions, &n), DANCENET_ERROR_ARGUMENT, "rhythm"));
  dancenet_rhythm_free(nullptr);
  dancenet_model_free(nullptr);  // no-ops
  dancenet_dance_free(nullptr);
  dancenet_free(nullptr);
}

TEST(CApiBadInput, BadBuffersAreArgumentErrorsNamingTheBuffer) {
  std::vector<float> nan = kSecond;
  nan[1000] = std::numeric_limits<float>::quiet_NaN();
  dancenet_dance* d = nullptr;
  double* times = nullptr;
  size_t n = 0;
  const dancenet_model* m = capi_default_model();
  ASSERT_NE(m, nullptr) << dancenet_last_error();
  EXPECT_TRUE(fails(dancenet_generate_pcm(m, kSecond.data(), 0, 1, 22050, nullptr, &d), DANCENET_ERROR_ARGUMENT,
                    "PCM buffer", "no audio samples"));
  EXPECT_TRUE(fails(dancenet_generate_pcm(m, nan.data(), nan.size(), 1, 22050, nullptr, &d), DANCENET_ERROR_ARGUMENT,
                    "PCM buffer", "non-finite"));
  EXPECT_TRUE(fails(dancenet_beats(nan.data(), nan.size() / 2, 2, 44100, &times, &n), DANCENET_ERROR_ARGUMENT,
                    "PCM buffer", "non-finite"));
  for (double rate : {0.0, -44100.0, std::nan(""), 1e12, std::numeric_limits<double>::infinity()})
    EXPECT_TRUE(fails(dancenet_beats(kSecond.data(), kSecond.size(), 1, rate, &times, &n), DANCENET_ERROR_ARGUMENT,
                      "PCM buffer", "unsupported sample rate"))
        << rate;
  EXPECT_TRUE(fails(dancenet_beats(kSecond.data(), kSecond.size(), 1, 1.0, &times, &n), DANCENET_ERROR_ARGUMENT,
                    "PCM buffer", "longer than the limit"));  // 22050 samples at 1 Hz: six hours
  for (int channels : {0, -1, 65})
    EXPECT_TRUE(fails(dancenet_beats(kSecond.data(), kSecond.size(), channels, 22050, &times, &n), DANCENET_ERROR_ARGUMENT,
                      "PCM buffer", "channel count"))
        << channels;
  EXPECT_EQ(d, nullptr);
  EXPECT_EQ(times, nullptr);
}

TEST(CApiBadInput, SilenceHasNoBeatsToDanceTo) {
  const std::vector<float> silence(22050 * 4, 0.0f);
  dancenet_dance* d = nullptr;
  EXPECT_TRUE(fails(dancenet_generate_pcm(capi_default_model(), silence.data(), silence.size(), 1, 22050, nullptr, &d),
                    DANCENET_ERROR_FAILED, "PCM buffer", "no beat found"));
  EXPECT_EQ(d, nullptr);
}

TEST(CApiBadInput, BadOptionsAreArgumentErrors) {
  dancenet_options o;
  dancenet_options_init(&o);
  o.fps = 45;
  dancenet_dance* d = nullptr;
  EXPECT_TRUE(fails(dancenet_generate_file(capi_default_model(), capi_song().c_str(), &o, &d), DANCENET_ERROR_ARGUMENT,
                    "options.fps", "30 or 60"));
  dancenet_options_init(&o);
  o.variation = std::nanf("");
  EXPECT_TRUE(fails(dancenet_generate_file(capi_default_model(), capi_song().c_str(), &o, &d), DANCENET_ERROR_ARGUMENT,
                    "options.variation"));
  EXPECT_EQ(d, nullptr);
}

// The command line's message for `generate SONG OPTION` (its stderr line without "dancenet: ").
std::string cli_message(const std::string& option) {
  const test::TempDir tmp;
  const test::CommandResult r = test::run_dancenet("generate '" + capi_song() + "' " + option + " --out '" + tmp.file("x.json") + "'");
  EXPECT_EQ(r.status, 1) << r;
  const std::string prefix = "dancenet: ";
  return r.err.rfind(prefix, 0) == 0 ? r.err.substr(prefix.size(), r.err.find('\n') - prefix.size()) : r.err;
}

TEST(CApiBadInput, SilenceHasARhythmWithoutBeats) {
  const std::vector<float> silence(22050 * 4, 0.0f);
  dancenet_rhythm* r = nullptr;
  ASSERT_EQ(dancenet_rhythm_pcm(silence.data(), silence.size(), 1, 22050, nullptr, &r), DANCENET_OK) << dancenet_last_error();
  dancenet_rhythm_info info;
  ASSERT_EQ(dancenet_rhythm_get_info(r, &info), DANCENET_OK);
  EXPECT_EQ(info.beats, 0u);
  EXPECT_EQ(info.beats_per_bar, 0);
  const double* downbeats = reinterpret_cast<const double*>(1);
  size_t n = 7;
  ASSERT_EQ(dancenet_rhythm_downbeats(r, &downbeats, &n), DANCENET_OK);
  EXPECT_EQ(n, 0u);
  EXPECT_TRUE(fails(dancenet_rhythm_downbeats(r, nullptr, &n), DANCENET_ERROR_ARGUMENT, "data"));
  dancenet_rhythm_free(r);
}

// A rhythm's options are checked as a dance's, before the song is read; its bar model file is
// an I/O error naming the file.
TEST(CApiBadInput, BadRhythmOptionsAreErrorsNamingTheOption) {
  const test::TempDir tmp;
  dancenet_rhythm* r = nullptr;
  // Each call fails and clears the handle it was given.
  auto failed = [&](dancenet_status s) {
    const bool cleared = r == nullptr;
    r = reinterpret_cast<dancenet_rhythm*>(1);
    return cleared ? s : dancenet_status(-1);  // a status no call returns: fails() reports it
  };
  r = reinterpret_cast<dancenet_rhythm*>(1);
  dancenet_rhythm_options o;
  dancenet_rhythm_options_init(&o);
  o.tempo_bpm = 500;
  EXPECT_TRUE(fails(failed(dancenet_rhythm_file(tmp.file("none.wav").c_str(), &o, &r)), DANCENET_ERROR_ARGUMENT, "tempo 500 BPM",
                    "is not in 30..400"));
  const std::vector<double> beats = {1.0, 2.0, 30.0};
  o.beats = beats.data();
  o.beat_count = beats.size();
  o.tempo_bpm = 120;
  EXPECT_TRUE(fails(failed(dancenet_rhythm_file(capi_song().c_str(), &o, &r)), DANCENET_ERROR_ARGUMENT, "options.beats",
                    "excludes options.tempo_bpm"));
  o.tempo_bpm = 0;
  EXPECT_TRUE(fails(failed(dancenet_rhythm_file(capi_song().c_str(), &o, &r)), DANCENET_ERROR_ARGUMENT, "options.beats",
                    "is after the end of the song"));
  o.beats = nullptr;
  const std::string missing = tmp.file("missing.json"), corrupt = tmp.write("corrupt.json", "{\"format\": \"dancenet-bar-model\"");
  o.bar_model = missing.c_str();
  EXPECT_TRUE(fails(failed(dancenet_rhythm_file(tmp.file("none.wav").c_str(), &o, &r)), DANCENET_ERROR_IO, missing, "cannot open bar model"));
  o.bar_model = corrupt.c_str();
  EXPECT_TRUE(fails(failed(dancenet_rhythm_pcm(kSecond.data(), kSecond.size(), 1, 22050, &o, &r)), DANCENET_ERROR_IO, corrupt,
                    "not valid JSON"));
  o.bar_model = nullptr;
  EXPECT_TRUE(fails(failed(dancenet_rhythm_file(tmp.file("none.wav").c_str(), &o, &r)), DANCENET_ERROR_IO, tmp.file("none.wav"),
                    "no such file"));
  EXPECT_TRUE(fails(failed(dancenet_rhythm_pcm(kSecond.data(), kSecond.size(), 1, -5, &o, &r)), DANCENET_ERROR_ARGUMENT, "PCM buffer"));
}

// A bad tempo or bad beats of the caller: an argument error, no dance, and the command line's
// message for `generate --tempo` / `--beats` with the same values (the beats named options.beats
// where the command line names its file).
TEST(CApiBadInput, BadTempiAndBeatsAreArgumentErrorsInTheCommandLinesWords) {
  dancenet_dance* d = reinterpret_cast<dancenet_dance*>(1);
  dancenet_options o;
  for (const double tempo : {std::nan(""), 500.0, 5.0, -120.0, double(INFINITY)}) {
    dancenet_options_init(&o);
    o.tempo_bpm = tempo;
    EXPECT_TRUE(fails(dancenet_generate_file(capi_default_model(), capi_song().c_str(), &o, &d), DANCENET_ERROR_ARGUMENT,
                      "tempo", "BPM is not in 30..400"))
        << tempo;
    EXPECT_EQ(d, nullptr);
  }
  for (const char* tempo : {"nan", "500"}) {
    o.tempo_bpm = std::stod(tempo);
    dancenet_generate_file(capi_default_model(), capi_song().c_str(), &o, &d);
    const std::string api = dancenet_last_error();
    EXPECT_EQ(api, cli_message(std::string("--tempo ") + tempo));
  }

  const test::TempDir tmp;
  const std::vector<std::vector<double>> bad = {{1.0, 2.0, 1.5}, {1.0}, {}, {0.5, NAN, 2.0}, {-1.0, 1.0}, {1.0, 2.0, 30.0}};
  const char* problems[] = {"is not after the beat before it", "1 beat(s); at least 2 are needed",
                            "0 beat(s); at least 2 are needed", "is not a time", "is not a time",
                            "is after the end of the song"};
  for (size_t i = 0; i < bad.size(); ++i) {
    dancenet_options_init(&o);
    const double none = 0;
    o.beats = bad[i].empty() ? &none : bad[i].data();  // not NULL: the caller's (empty) list
    o.beat_count = bad[i].size();
    EXPECT_TRUE(fails(dancenet_generate_file(capi_default_model(), capi_song().c_str(), &o, &d), DANCENET_ERROR_ARGUMENT,
                      "options.beats", problems[i]))
        << i;
    EXPECT_EQ(d, nullptr);
    const std::string api = dancenet_last_error();
    std::string lines;
    for (double t : bad[i]) lines += std::to_string(t) + "\n";
    const bool has_nan = std::any_of(bad[i].begin(), bad[i].end(), [](double t) { return std::isnan(t); });
    if (bad[i].empty() || has_nan) continue;  // a file cannot be empty or say "nan" as a number (other messages)
    const std::string file = tmp.write("beats" + std::to_string(i) + ".txt", lines);
    std::string cli = cli_message("--beats '" + file + "'");
    cli.replace(0, file.size(), "options.beats");
    EXPECT_EQ(api, cli) << i;
  }
  dancenet_options_init(&o);
  o.beats = bad[0].data();
  o.beat_count = bad[0].size();
  o.tempo_bpm = 120;
  EXPECT_TRUE(fails(dancenet_generate_file(capi_default_model(), capi_song().c_str(), &o, &d), DANCENET_ERROR_ARGUMENT,
                    "options.beats", "excludes options.tempo_bpm"));
  o.tempo_bpm = 0;
  o.beat_count = 200000;
  EXPECT_TRUE(fails(dancenet_generate_file(capi_default_model(), capi_song().c_str(), &o, &d), DANCENET_ERROR_ARGUMENT,
                    "options.beats", "more than the limit"));
  EXPECT_EQ(d, nullptr);
}

TEST(CApiBadInput, MissingAndCorruptFilesAreIoErrorsNamingTheFile) {
  const test::TempDir tmp;
  dancenet_model* m = reinterpret_cast<dancenet_model*>(1);
  const std::string garbage = tmp.write("garbage.safetensors", std::string(5000, 'x'));
  EXPECT_TRUE(fails(dancenet_model_open(garbage.c_str(), &m), DANCENET_ERROR_IO, garbage));
  EXPECT_EQ(m, nullptr);
  // The shipped model cut short: a header that promises more bytes than there are.
  std::ifstream in(DANCENET_SOURCE_DIR "/data/default_model.safetensors", std::ios::binary);
  std::string head(100000, '\0');
  in.read(head.data(), head.size());
  const std::string truncated = tmp.write("truncated.safetensors", head);
  EXPECT_TRUE(fails(dancenet_model_open(truncated.c_str(), &m), DANCENET_ERROR_IO, truncated));
  const std::string missing = tmp.file("missing.safetensors");
  EXPECT_TRUE(fails(dancenet_model_open(missing.c_str(), &m), DANCENET_ERROR_IO, missing));
  dancenet_dance* d = nullptr;
  EXPECT_TRUE(fails(dancenet_generate_file(capi_default_model(), missing.c_str(), nullptr, &d), DANCENET_ERROR_IO, missing,
                    "no such file"));
  EXPECT_TRUE(fails(dancenet_generate_file(capi_default_model(), garbage.c_str(), nullptr, &d), DANCENET_ERROR_IO, garbage));
  EXPECT_EQ(d, nullptr);
  float* samples = reinterpret_cast<float*>(1);
  size_t n = 0;
  EXPECT_TRUE(fails(dancenet_load_audio(missing.c_str(), 0, &samples, &n), DANCENET_ERROR_IO, missing, "no such file"));
  EXPECT_EQ(samples, nullptr);
  EXPECT_TRUE(fails(dancenet_load_audio(capi_song().c_str(), 7, &samples, &n), DANCENET_ERROR_ARGUMENT, "sample_rate 7"));
}

TEST(CApiBadInput, BadExportsAreErrorsAndWriteNothing) {
  const test::TempDir tmp;
  dancenet_dance* d = nullptr;
  ASSERT_EQ(dancenet_generate_file(capi_default_model(), capi_song().c_str(), nullptr, &d), DANCENET_OK) << dancenet_last_error();
  const std::string nofolder = tmp.file("no/such/dance.glb");
  EXPECT_TRUE(fails(dancenet_export_file(d, nofolder.c_str(), DANCENET_SAMPLING_LINEAR), DANCENET_ERROR_ARGUMENT, nofolder,
                    "does not exist"));
  const std::string usd = tmp.file("dance.usd"), bvh = tmp.file("dance.bvh");  // .usd: no such writer
  EXPECT_TRUE(fails(dancenet_export_file(d, usd.c_str(), DANCENET_SAMPLING_LINEAR), DANCENET_ERROR_ARGUMENT, usd));
  EXPECT_TRUE(fails(dancenet_export_file(d, bvh.c_str(), DANCENET_SAMPLING_CURVES), DANCENET_ERROR_ARGUMENT, bvh));
  EXPECT_TRUE(fails(dancenet_export_file(d, bvh.c_str(), 7), DANCENET_ERROR_ARGUMENT, "sampling 7"));
  EXPECT_TRUE(fails(dancenet_export_file(d, bvh.c_str(), -1), DANCENET_ERROR_ARGUMENT, "sampling -1"));
  EXPECT_TRUE(std::filesystem::is_empty(tmp.path()));
  void* data = reinterpret_cast<void*>(1);
  size_t size = 0;
  EXPECT_TRUE(fails(dancenet_export_memory(d, "gltf", DANCENET_SAMPLING_LINEAR, &data, &size), DANCENET_ERROR_ARGUMENT,
                    "gltf"));
  EXPECT_EQ(data, nullptr);
  for (const char* format : {"", "../x.glb", "usd"})
    EXPECT_TRUE(fails(dancenet_export_memory(d, format, DANCENET_SAMPLING_LINEAR, &data, &size), DANCENET_ERROR_ARGUMENT,
                      "")) << format;
  // The caller gave no path, so a message names the export, not the private file it goes through.
  EXPECT_TRUE(fails(dancenet_export_memory(d, ".usd", DANCENET_SAMPLING_LINEAR, &data, &size), DANCENET_ERROR_ARGUMENT,
                    "cannot write the .usd export in memory: unknown output format"));
  EXPECT_EQ(std::string(dancenet_last_error()).find("dancenet-export-"), std::string::npos) << dancenet_last_error();
  const char* name = nullptr;
  EXPECT_TRUE(fails(dancenet_dance_joint(d, 24, &name, nullptr, nullptr), DANCENET_ERROR_ARGUMENT, "joint 24"));
  dancenet_dance_free(d);
}

// Random buffers, layouts and rates (NaN, infinities, huge values among the samples): a valid
// buffer is analysed, any other is an argument error with a message; nothing crashes.
TEST(CApiBadInput, RandomBuffersNeverCrash) {
  std::mt19937 rng(22);
  const double rates[] = {0, -1, std::nan(""), INFINITY, 1e9, 8000, 22050, 44100, 96000};
  const float specials[] = {NAN, INFINITY, -INFINITY, 1e30f, -1e30f, 0};
  int analysed = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const int channels = int(rng() % 5) - 1 + (rng() % 10 == 0 ? 64 : 0);
    const size_t frames = rng() % 3000;
    const double rate = rates[rng() % std::size(rates)];
    std::vector<float> x(std::max<size_t>(1, frames * std::max(channels, 1)));
    std::normal_distribution<float> normal(0, 0.3f);
    for (float& v : x) v = normal(rng);
    if (rng() % 3 == 0) x[rng() % x.size()] = specials[rng() % std::size(specials)];  // one odd sample
    double* times = nullptr;
    size_t n = 0;
    bool finite = true;
    for (size_t i = 0; i < frames * std::max(channels, 0); ++i) finite = finite && std::isfinite(x[i]);
    const bool valid = channels >= 1 && channels <= 64 && rate > 0 && rate <= 768000 && frames > 0 && finite;
    const dancenet_status s = dancenet_beats(x.data(), frames, channels, rate, &times, &n);
    ASSERT_EQ(s, valid ? DANCENET_OK : DANCENET_ERROR_ARGUMENT) << trial << ": " << dancenet_last_error();
    analysed += valid;
    if (s == DANCENET_OK) EXPECT_NE(times, nullptr);
    else EXPECT_TRUE(test::is_one_clear_line(dancenet_last_error(), "PCM buffer")) << trial;
    dancenet_free(times);
  }
  EXPECT_GE(analysed, 20);  // both kinds were drawn
  EXPECT_LE(analysed, 130);
}

TEST(CApiBadInput, TheMessageIsPerThread) {
  dancenet_options_init(nullptr);
  const std::string here = dancenet_last_error();
  std::string there = "unset";
  std::thread([&] { there = dancenet_last_error(); }).join();
  EXPECT_EQ(there, "");
  EXPECT_EQ(dancenet_last_error(), here);
  EXPECT_NE(here, "");
}

TEST(CApi, TheVersionIsTheProjects) {
  EXPECT_STREQ(dancenet_version(), DANCENET_PROJECT_VERSION);
}

}  // namespace
}  // namespace dancenet
