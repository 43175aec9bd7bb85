// The C API against the command line and the library it wraps: a dance from a file is the one
// `dancenet generate` writes, byte for byte; from PCM the same as from the file it was read
// from; the views agree with the dance; memory export equals file export; a dance's bars and a
// player page by the caller's bar model are the command line's; beats and features
// equal the audio module's, a rhythm `dancenet beats --json`; two threads generating with one
// model both get the right dance.
#include "capi_song.hpp"
#include "common/command.hpp"
#include "common/files.hpp"
#include "common/flat_bar_model.hpp"
#include "common/temp_dir.hpp"

#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/features.hpp"
#include "dancenet/audio/io.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace dancenet {
namespace {

using test::capi_default_model;
using test::capi_song;

struct DanceDeleter {
  void operator()(dancenet_dance* d) const { dancenet_dance_free(d); }
};
using DancePtr = std::unique_ptr<dancenet_dance, DanceDeleter>;

DancePtr dance_of_file(uint64_t seed) {
  dancenet_options o;
  EXPECT_EQ(dancenet_options_init(&o), DANCENET_OK);
  o.seed = seed;
  dancenet_dance* d = nullptr;
  EXPECT_EQ(dancenet_generate_file(capi_default_model(), capi_song().c_str(), &o, &d), DANCENET_OK) << dancenet_last_error();
  return DancePtr(d);
}

// A bar model file whose cues are not this build's: read_bar_model refuses it.
std::string write_broken_bar_model(const test::TempDir& tmp) {
  return tmp.write("broken.json", R"({"format": "dancenet-bar-model", "version": 1, "cues": ["level"]})");
}

template <class T, class Handle>
std::vector<T> copy(dancenet_status (*get)(const Handle*, const T**, size_t*), const Handle* d) {
  const T* p = nullptr;
  size_t n = 0;
  EXPECT_EQ(get(d, &p, &n), DANCENET_OK) << dancenet_last_error();
  return std::vector<T>(p, p + n);
}

TEST(CApiGenerate, AFileDanceIsWhatTheCommandLineWritesByteForByte) {
  ASSERT_NE(capi_default_model(), nullptr) << dancenet_last_error();
  const test::TempDir tmp;
  const DancePtr d = dance_of_file(5);
  ASSERT_TRUE(d);
  for (const char* ext : {".glb", ".json", ".bvh"}) {
    const std::string cli = tmp.file(std::string("cli") + ext), api = tmp.file(std::string("api") + ext);
    const test::CommandResult r = test::run_dancenet("generate '" + capi_song() + "' --seed 5 --out '" + cli + "'");
    ASSERT_EQ(r.status, 0) << r;
    ASSERT_EQ(dancenet_export_file(d.get(), api.c_str(), DANCENET_SAMPLING_LINEAR), DANCENET_OK) << dancenet_last_error();
    EXPECT_TRUE(test::read_bytes(cli) == test::read_bytes(api)) << ext << " differs from the command line's";
  }
  const std::string cli = tmp.file("cli_curves.glb"), api = tmp.file("api_curves.glb");
  ASSERT_EQ(test::run_dancenet("generate '" + capi_song() + "' --seed 5 --sampling curves --out '" + cli + "'").status, 0);
  ASSERT_EQ(dancenet_export_file(d.get(), api.c_str(), DANCENET_SAMPLING_CURVES), DANCENET_OK) << dancenet_last_error();
  EXPECT_TRUE(test::read_bytes(cli) == test::read_bytes(api));
}

// dancenet_export_player is `generate --out X.html --bar-model FILE`, byte for byte (a model of
// one meter of 5 beats, so its bars are not the shipped model's); without a model it is
// dancenet_export_file's page. Not .html, a PCM dance (no song to embed) or a bad model file:
// an error naming it, and nothing written.
TEST(CApiGenerate, APlayerPageMarksTheBarsOfTheCallersModel) {
  const test::TempDir tmp;
  const std::string five = test::write_flat_bar_model(tmp.file("five.json"), 5);
  const DancePtr d = dance_of_file(5);
  ASSERT_TRUE(d);
  const std::string cli = tmp.file("cli.html"), api = tmp.file("api.html"), plain = tmp.file("plain.html");
  const test::CommandResult r =
      test::run_dancenet("generate '" + capi_song() + "' --seed 5 --out '" + cli + "' --bar-model '" + five + "'");
  ASSERT_EQ(r.status, 0) << r;
  ASSERT_EQ(dancenet_export_player(d.get(), api.c_str(), five.c_str()), DANCENET_OK) << dancenet_last_error();
  EXPECT_TRUE(test::read_bytes(cli) == test::read_bytes(api));
  EXPECT_NE(test::read_bytes(api).find("\"beats_per_bar\":5"), std::string::npos);
  ASSERT_EQ(dancenet_export_player(d.get(), plain.c_str(), nullptr), DANCENET_OK) << dancenet_last_error();
  const std::string shipped = tmp.file("shipped.html");
  ASSERT_EQ(dancenet_export_file(d.get(), shipped.c_str(), DANCENET_SAMPLING_LINEAR), DANCENET_OK) << dancenet_last_error();
  EXPECT_TRUE(test::read_bytes(plain) == test::read_bytes(shipped));

  const std::string glb = tmp.file("x.glb"), page = tmp.file("x.html"), missing = tmp.file("none.json");
  EXPECT_EQ(dancenet_export_player(d.get(), glb.c_str(), five.c_str()), DANCENET_ERROR_ARGUMENT);
  EXPECT_NE(std::string(dancenet_last_error()).find(glb), std::string::npos) << dancenet_last_error();
  EXPECT_EQ(dancenet_export_player(d.get(), page.c_str(), missing.c_str()), DANCENET_ERROR_IO);
  EXPECT_NE(std::string(dancenet_last_error()).find(missing), std::string::npos) << dancenet_last_error();
  const std::string broken = write_broken_bar_model(tmp);
  EXPECT_EQ(dancenet_export_player(d.get(), page.c_str(), broken.c_str()), DANCENET_ERROR_IO);
  EXPECT_NE(std::string(dancenet_last_error()).find(broken), std::string::npos) << dancenet_last_error();
  EXPECT_EQ(dancenet_export_player(d.get(), nullptr, nullptr), DANCENET_ERROR_ARGUMENT);
  const audio::Audio song = audio::load_audio(capi_song());
  dancenet_dance* raw = nullptr;
  ASSERT_EQ(dancenet_generate_pcm(capi_default_model(), song.samples.data(), song.samples.size(), 1, song.sample_rate, nullptr, &raw),
            DANCENET_OK) << dancenet_last_error();
  const DancePtr pcm(raw);
  EXPECT_EQ(dancenet_export_player(pcm.get(), page.c_str(), five.c_str()), DANCENET_ERROR_ARGUMENT);
  EXPECT_NE(std::string(dancenet_last_error()).find("needs the song"), std::string::npos) << dancenet_last_error();
  EXPECT_FALSE(std::filesystem::exists(glb));
  EXPECT_FALSE(std::filesystem::exists(page));
}

// options.bar_model is `generate --bar-model`: the dance's bars are the model's (a flat model of
// 5 beats: every fifth beat a downbeat, every other downbeat a phrase), its .json and its page
// (dancenet_export_file, dancenet_export_player without a model) the command line's bytes, and
// a PCM dance has the same bars. A missing or bad model file: DANCENET_ERROR_IO naming it, no dance.
TEST(CApiGenerate, TheOptionsBarModelFindsTheDancesBarsAndMarksItsFiles) {
  const test::TempDir tmp;
  const std::string five = test::write_flat_bar_model(tmp.file("five.json"), 5);
  dancenet_options o;
  ASSERT_EQ(dancenet_options_init(&o), DANCENET_OK);
  EXPECT_EQ(o.bar_model, nullptr);
  o.seed = 5;
  o.bar_model = five.c_str();
  dancenet_dance* raw = nullptr;
  ASSERT_EQ(dancenet_generate_file(capi_default_model(), capi_song().c_str(), &o, &raw), DANCENET_OK) << dancenet_last_error();
  const DancePtr d(raw);
  const std::vector<double> beats = copy(dancenet_dance_beat_times, d.get());
  const std::vector<double> downbeats = copy(dancenet_dance_downbeats, d.get());
  const std::vector<double> phrases = copy(dancenet_dance_phrase_starts, d.get());
  ASSERT_GE(downbeats.size(), 3u);
  const size_t first = std::find(beats.begin(), beats.end(), downbeats[0]) - beats.begin();
  ASSERT_LT(first, 5u);
  for (size_t k = 0; k < downbeats.size(); ++k) EXPECT_EQ(downbeats[k], beats.at(first + 5 * k)) << k;
  EXPECT_GE(first + 5 * downbeats.size(), beats.size()) << "a downbeat left out at the end";
  ASSERT_FALSE(phrases.empty());
  const size_t phase = std::find(downbeats.begin(), downbeats.end(), phrases[0]) - downbeats.begin();
  ASSERT_LT(phase, 2u);
  for (size_t k = 0; k < phrases.size(); ++k) EXPECT_EQ(phrases[k], downbeats.at(phase + 2 * k)) << k;
  const DancePtr shipped = dance_of_file(5);
  EXPECT_NE(copy(dancenet_dance_downbeats, shipped.get()), downbeats) << "the shipped model's bars";
  EXPECT_EQ(copy(dancenet_dance_rotations, shipped.get()), copy(dancenet_dance_rotations, d.get())) << "same dance";

  for (const char* ext : {".json", ".html"}) {
    const std::string cli = tmp.file(std::string("cli") + ext), api = tmp.file(std::string("api") + ext);
    const test::CommandResult r =
        test::run_dancenet("generate '" + capi_song() + "' --seed 5 --out '" + cli + "' --bar-model '" + five + "'");
    ASSERT_EQ(r.status, 0) << r;
    ASSERT_EQ(dancenet_export_file(d.get(), api.c_str(), DANCENET_SAMPLING_LINEAR), DANCENET_OK) << dancenet_last_error();
    EXPECT_TRUE(test::read_bytes(cli) == test::read_bytes(api)) << ext << " differs from the command line's";
  }
  const nlohmann::json file = nlohmann::json::parse(test::read_bytes(tmp.file("api.json")));
  EXPECT_EQ(file.at("bars").get<std::vector<double>>(), downbeats);
  EXPECT_EQ(file.at("phrases").get<std::vector<double>>(), phrases);
  const std::string page = tmp.file("page.html");
  ASSERT_EQ(dancenet_export_player(d.get(), page.c_str(), nullptr), DANCENET_OK) << dancenet_last_error();
  EXPECT_TRUE(test::read_bytes(page) == test::read_bytes(tmp.file("api.html")));

  const audio::Audio song = audio::load_audio(capi_song());
  ASSERT_EQ(dancenet_generate_pcm(capi_default_model(), song.samples.data(), song.samples.size(), 1, song.sample_rate, &o, &raw),
            DANCENET_OK) << dancenet_last_error();
  const DancePtr pcm(raw);
  EXPECT_EQ(copy(dancenet_dance_downbeats, pcm.get()), downbeats);

  const std::string missing = tmp.file("none.json");
  const std::string broken = write_broken_bar_model(tmp);
  for (const std::string& bad : {missing, broken}) {
    o.bar_model = bad.c_str();
    raw = d.get();  // must come back NULL
    EXPECT_EQ(dancenet_generate_file(capi_default_model(), capi_song().c_str(), &o, &raw), DANCENET_ERROR_IO) << bad;
    EXPECT_NE(std::string(dancenet_last_error()).find(bad), std::string::npos) << dancenet_last_error();
    EXPECT_EQ(raw, nullptr);
    raw = d.get();
    EXPECT_EQ(dancenet_generate_pcm(capi_default_model(), song.samples.data(), song.samples.size(), 1, song.sample_rate, &o, &raw),
              DANCENET_ERROR_IO) << bad;
    EXPECT_EQ(raw, nullptr);
  }
}

// options.tempo_bpm and options.beats are `generate --tempo` and `--beats`: the same dances.
TEST(CApiGenerate, ATempoOrTheCallersBeatsGiveTheCommandLinesDance) {
  const test::TempDir tmp;
  std::vector<double> given;
  std::string file;
  for (double t = 0.5; t < 5.5; t += 0.55) {
    char line[32];
    std::snprintf(line, sizeof line, "%.17g\n", t);  // the file holds the very same doubles
    given.push_back(t), file += line;
  }
  const std::string beats_file = tmp.write("mine.txt", file);
  for (const bool use_beats : {false, true}) {
    dancenet_options o;
    dancenet_options_init(&o);
    o.seed = 3;
    if (use_beats) o.beats = given.data(), o.beat_count = given.size();
    else o.tempo_bpm = 240;  // the song is at 120 BPM
    dancenet_dance* raw = nullptr;
    ASSERT_EQ(dancenet_generate_file(capi_default_model(), capi_song().c_str(), &o, &raw), DANCENET_OK) << dancenet_last_error();
    const DancePtr d(raw);
    const std::string cli = tmp.file("cli.json"), api = tmp.file("api.json");
    const std::string option = use_beats ? " --beats '" + beats_file + "'" : std::string(" --tempo 240");
    const test::CommandResult r = test::run_dancenet("generate '" + capi_song() + "' --seed 3" + option + " --out '" + cli + "'");
    ASSERT_EQ(r.status, 0) << r;
    ASSERT_EQ(dancenet_export_file(d.get(), api.c_str(), DANCENET_SAMPLING_LINEAR), DANCENET_OK) << dancenet_last_error();
    EXPECT_TRUE(test::read_bytes(cli) == test::read_bytes(api)) << option;
    const std::vector<double> beats = copy(dancenet_dance_beat_times, d.get());
    if (use_beats) {
      EXPECT_EQ(beats, given);
    } else {
      ASSERT_GT(beats.size(), 10u);
      EXPECT_NEAR((beats.back() - beats.front()) / double(beats.size() - 1), 0.25, 0.01);
    }
    double confidence = 0;
    dancenet_dance_beat_confidence(d.get(), &confidence);
    EXPECT_EQ(confidence, 1.0) << "beats or a tempo the caller gave are certain";
  }
}

#ifdef DANCENET_FFMPEG
// A video carries the song: a file dance's own, or the one the caller names (a PCM dance has
// none); the bytes are the command line's for the same size and length. One .mp4 per test
// process: a later .mp4 export in the same process differs in its bytes from the first
// (state inside FFmpeg's encoders, not found; README, limits), while the command line's are
// the same from run to run and at any thread count, and .gif exports (no sound) repeat.
std::string cli_video(const test::TempDir& tmp, const std::string& ext) {
  const std::string cli = tmp.file("cli." + ext);
  const test::CommandResult r =
      test::run_dancenet("generate '" + capi_song() + "' --seed 4 --size 320x240 --seconds 1.5 --out '" + cli + "'");
  EXPECT_EQ(r.status, 0) << r;
  return cli;
}

TEST(CApiGenerate, AFileDancesVideoIsTheCommandLines) {
  const test::TempDir tmp;
  const DancePtr d = dance_of_file(4);
  ASSERT_TRUE(d);
  const std::string api = tmp.file("api.mp4");
  ASSERT_EQ(dancenet_export_video(d.get(), api.c_str(), nullptr, 320, 240, 1.5), DANCENET_OK) << dancenet_last_error();
  EXPECT_TRUE(test::read_bytes(cli_video(tmp, "mp4")) == test::read_bytes(api));
}

// Frames are drawn and converted on every thread; which thread converts which picture must
// not show in the bytes (it did while each thread kept one converter, whose dithering runs
// on from picture to picture).
TEST(CApiGenerate, RepeatedGifExportsAreTheCommandLines) {
  const test::TempDir tmp;
  const DancePtr d = dance_of_file(4);
  ASSERT_TRUE(d);
  const std::string cli = test::read_bytes(cli_video(tmp, "gif"));
  for (int i = 0; i < 3; ++i) {
    const std::string api = tmp.file("api" + std::to_string(i) + ".gif");
    ASSERT_EQ(dancenet_export_video(d.get(), api.c_str(), nullptr, 320, 240, 1.5), DANCENET_OK) << dancenet_last_error();
    EXPECT_TRUE(test::read_bytes(api) == cli) << "export " << i;
  }
}

// A PCM dance: the song named by the caller makes the same video; none is an argument error.
TEST(CApiGenerate, APcmDancesVideoTakesTheSongTheCallerNames) {
  const test::TempDir tmp;
  const audio::Audio song = audio::load_audio(capi_song());
  dancenet_options o;
  dancenet_options_init(&o);
  o.seed = 4;
  dancenet_dance* raw = nullptr;
  ASSERT_EQ(dancenet_generate_pcm(capi_default_model(), song.samples.data(), song.samples.size(), 1, song.sample_rate, &o, &raw),
            DANCENET_OK) << dancenet_last_error();
  const DancePtr pcm(raw);
  const std::string named = tmp.file("named.mp4"), none = tmp.file("none.mp4");
  ASSERT_EQ(dancenet_export_video(pcm.get(), named.c_str(), capi_song().c_str(), 320, 240, 1.5), DANCENET_OK) << dancenet_last_error();
  EXPECT_TRUE(test::read_bytes(cli_video(tmp, "mp4")) == test::read_bytes(named));
  EXPECT_EQ(dancenet_export_video(pcm.get(), none.c_str(), nullptr, 320, 240, 1.5), DANCENET_ERROR_ARGUMENT);
  EXPECT_NE(std::string(dancenet_last_error()).find("needs the song"), std::string::npos) << dancenet_last_error();
  EXPECT_EQ(dancenet_export_video(pcm.get(), none.c_str(), nullptr, 320, 241, 0), DANCENET_ERROR_ARGUMENT);
  EXPECT_FALSE(std::filesystem::exists(none));
}
#endif

TEST(CApiGenerate, MemoryExportIsTheFileExport) {
  const test::TempDir tmp;
  const DancePtr d = dance_of_file(2);
  ASSERT_TRUE(d);
  for (const char* format : {"glb", ".json", "bvh", "png"}) {
    const std::string path = tmp.file(std::string("dance.") + (format[0] == '.' ? format + 1 : format));
    ASSERT_EQ(dancenet_export_file(d.get(), path.c_str(), DANCENET_SAMPLING_LINEAR), DANCENET_OK) << dancenet_last_error();
    void* data = nullptr;
    size_t size = 0;
    ASSERT_EQ(dancenet_export_memory(d.get(), format, DANCENET_SAMPLING_LINEAR, &data, &size), DANCENET_OK)
        << dancenet_last_error();
    const std::string bytes = test::read_bytes(path);
    EXPECT_EQ(size, bytes.size()) << format;
    EXPECT_TRUE(size == bytes.size() && std::memcmp(data, bytes.data(), size) == 0) << format;
    dancenet_free(data);
  }
}

TEST(CApiGenerate, PcmMonoAndStereoGiveTheFileDance) {
  const audio::Audio a = audio::load_audio(capi_song(), 22050);  // the file's own rate: the samples as decoded
  const DancePtr file = dance_of_file(3);
  ASSERT_TRUE(file);
  std::vector<float> stereo(a.samples.size() * 2);
  for (size_t i = 0; i < a.samples.size(); ++i) stereo[2 * i] = stereo[2 * i + 1] = a.samples[i];
  dancenet_options o;
  dancenet_options_init(&o);
  o.seed = 3;
  for (int channels : {1, 2}) {
    dancenet_dance* raw = nullptr;
    ASSERT_EQ(dancenet_generate_pcm(capi_default_model(), channels == 1 ? a.samples.data() : stereo.data(),
                                    a.samples.size(), channels, 22050.0, &o, &raw),
              DANCENET_OK)
        << dancenet_last_error();
    const DancePtr pcm(raw);
    EXPECT_EQ(copy(dancenet_dance_root_positions, pcm.get()), copy(dancenet_dance_root_positions, file.get())) << channels;
    EXPECT_EQ(copy(dancenet_dance_rotations, pcm.get()), copy(dancenet_dance_rotations, file.get())) << channels;
    EXPECT_EQ(copy(dancenet_dance_beat_times, pcm.get()), copy(dancenet_dance_beat_times, file.get())) << channels;
  }
}

TEST(CApiGenerate, PcmAtAnotherRateIsResampledAsTheFileIs) {
  const test::TempDir tmp;
  const std::string song44 = tmp.file("song44.wav");
  audio::write_audio(song44, audio::load_audio(capi_song(), 44100).samples, 44100);
  const audio::Audio decoded = audio::load_audio(song44, 44100);  // its own rate: as decoded, not resampled
  dancenet_dance *file = nullptr, *pcm = nullptr;
  ASSERT_EQ(dancenet_generate_file(capi_default_model(), song44.c_str(), nullptr, &file), DANCENET_OK) << dancenet_last_error();
  ASSERT_EQ(dancenet_generate_pcm(capi_default_model(), decoded.samples.data(), decoded.samples.size(), 1, 44100.0, nullptr,
                                  &pcm),
            DANCENET_OK)
      << dancenet_last_error();
  const DancePtr f(file), p(pcm);
  EXPECT_EQ(copy(dancenet_dance_rotations, p.get()), copy(dancenet_dance_rotations, f.get()));
  EXPECT_EQ(copy(dancenet_dance_beat_times, p.get()), copy(dancenet_dance_beat_times, f.get()));
}

TEST(CApiGenerate, TheViewsDescribeTheDance) {
  const DancePtr d = dance_of_file(4);
  ASSERT_TRUE(d);
  dancenet_dance_info info{};
  ASSERT_EQ(dancenet_dance_get_info(d.get(), &info), DANCENET_OK);
  EXPECT_EQ(info.fps, 30);
  EXPECT_EQ(info.joints, 24);
  EXPECT_NEAR(info.frames, 6.3 * 30, 2);
  EXPECT_NEAR(info.tempo_bpm, 120, 2);
  // The confidence is the tracker's own for the song's beats (a clear groove: well above 0.5).
  double confidence = -1;
  ASSERT_EQ(dancenet_dance_beat_confidence(d.get(), &confidence), DANCENET_OK);
  EXPECT_DOUBLE_EQ(confidence, audio::track_beats(audio::analyze_file(capi_song())).confidence);
  EXPECT_GT(confidence, DANCENET_LOW_BEAT_CONFIDENCE);
  const auto roots = copy(dancenet_dance_root_positions, d.get());
  const auto rot = copy(dancenet_dance_rotations, d.get());
  const auto beats = copy(dancenet_dance_beat_times, d.get());
  const auto keys = copy(dancenet_dance_key_poses, d.get());
  ASSERT_EQ(roots.size(), size_t(info.frames) * 3);
  ASSERT_EQ(rot.size(), size_t(info.frames) * 24 * 4);
  ASSERT_EQ(beats.size(), size_t(info.beats));
  ASSERT_EQ(keys.size(), size_t(info.beats) * 24 * 7);
  EXPECT_GE(info.beats, 10);
  for (size_t q = 0; q < rot.size(); q += 4)
    ASSERT_NEAR(std::hypot(std::hypot(rot[q], rot[q + 1]), std::hypot(rot[q + 2], rot[q + 3])), 1.0, 1e-4);
  // Each key pose is the dance at its beat: the frame nearest the beat is within half a frame.
  for (int b = 0; b < info.beats; ++b) {
    const int f = std::min(info.frames - 1, int(std::lround(beats[b] * info.fps)));
    const float* key = &keys[size_t(b) * 168];
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(key[a], roots[size_t(f) * 3 + a], 0.05) << "beat " << b;
    for (int j = 0; j < 24; ++j) {
      const float* q = &rot[(size_t(f) * 24 + j) * 4];
      const float* k = key + j * 7 + 3;
      EXPECT_GT(std::abs(q[0] * k[0] + q[1] * k[1] + q[2] * k[2] + q[3] * k[3]), 0.98) << "beat " << b << " joint " << j;
    }
  }
  const motion::Skeleton& smpl = motion::smpl_skeleton();
  for (int j = 0; j < 24; ++j) {
    const char* name = nullptr;
    int parent = 7;
    float offset[3];
    ASSERT_EQ(dancenet_dance_joint(d.get(), j, &name, &parent, offset), DANCENET_OK);
    EXPECT_EQ(name, smpl.names[j]);
    EXPECT_EQ(parent, smpl.parents[j]);
    EXPECT_EQ(offset[1], smpl.offsets[j].y());
  }
}

TEST(CApiAnalysis, BeatsAndFeaturesOfABufferAreTheAudioModules) {
  const audio::Audio a = audio::load_audio(capi_song(), 22050);
  const audio::Analysis ref = audio::analyze_file(capi_song());
  const audio::BeatTrack track = audio::track_beats(ref);
  double* times = nullptr;
  size_t n = 0;
  ASSERT_EQ(dancenet_beats(a.samples.data(), a.samples.size(), 1, 22050, &times, &n), DANCENET_OK) << dancenet_last_error();
  EXPECT_EQ(std::vector<double>(times, times + n), track.beats);
  dancenet_free(times);
  float* f = nullptr;
  size_t rows = 0, cols = 0;
  ASSERT_EQ(dancenet_features(a.samples.data(), a.samples.size(), 1, 22050, &f, &rows, &cols), DANCENET_OK);
  ASSERT_EQ(rows, size_t(ref.frames.rows()));
  ASSERT_EQ(cols, 52u);
  EXPECT_EQ(std::memcmp(f, ref.frames.data(), rows * cols * sizeof(float)), 0);
  dancenet_free(f);
}

struct RhythmDeleter {
  void operator()(dancenet_rhythm* r) const { dancenet_rhythm_free(r); }
};
using RhythmPtr = std::unique_ptr<dancenet_rhythm, RhythmDeleter>;

RhythmPtr rhythm_of_file(const std::string& path, const dancenet_rhythm_options* o) {
  dancenet_rhythm* r = nullptr;
  EXPECT_EQ(dancenet_rhythm_file(path.c_str(), o, &r), DANCENET_OK) << dancenet_last_error();
  return RhythmPtr(r);
}

TEST(CApiAnalysis, ARhythmIsTheCommandLinesBeatsJson) {
  const test::CommandResult cli = test::run_dancenet("beats " + capi_song() + " --json");
  ASSERT_EQ(cli.status, 0) << cli;
  const nlohmann::json j = nlohmann::json::parse(cli.out);
  const RhythmPtr r = rhythm_of_file(capi_song(), nullptr);
  ASSERT_TRUE(r);
  dancenet_rhythm_info info;
  ASSERT_EQ(dancenet_rhythm_get_info(r.get(), &info), DANCENET_OK);
  EXPECT_EQ(info.tempo_bpm, j["tempo_bpm"].get<double>());
  EXPECT_EQ(info.confidence, j["confidence"].get<double>());
  EXPECT_EQ(info.beats_per_bar, j["beats_per_bar"].get<int>());
  EXPECT_EQ(info.bar_confidence, j["bar_confidence"].get<double>());
  const std::vector<double> beats = copy(dancenet_rhythm_beat_times, r.get());
  EXPECT_EQ(info.beats, beats.size());
  EXPECT_EQ(beats, j["beats"].get<std::vector<double>>());
  EXPECT_EQ(copy(dancenet_rhythm_beat_in_bar, r.get()), j["beat_in_bar"].get<std::vector<int>>());
  EXPECT_EQ(copy(dancenet_rhythm_downbeats, r.get()), j["downbeats"].get<std::vector<double>>());
  EXPECT_EQ(copy(dancenet_rhythm_phrase_starts, r.get()), j["phrase_starts"].get<std::vector<double>>());
  // Phrases are two bars: a beat starts one where its bar starts and its phrase does.
  const std::vector<int> in_bar = copy(dancenet_rhythm_beat_in_bar, r.get()), in_phrase = copy(dancenet_rhythm_beat_in_phrase, r.get());
  ASSERT_EQ(in_phrase.size(), beats.size());
  ASSERT_GE(info.beats_per_bar, 3);
  for (size_t i = 0; i < beats.size(); ++i) EXPECT_EQ(in_phrase[i] % info.beats_per_bar, in_bar[i]) << i;

  // PCM of the same song: the same rhythm.
  const audio::Audio a = audio::load_audio(capi_song(), 22050);
  dancenet_rhythm* p = nullptr;
  ASSERT_EQ(dancenet_rhythm_pcm(a.samples.data(), a.samples.size(), 1, 22050, nullptr, &p), DANCENET_OK) << dancenet_last_error();
  const RhythmPtr pcm(p);
  dancenet_rhythm_info pcm_info;
  ASSERT_EQ(dancenet_rhythm_get_info(pcm.get(), &pcm_info), DANCENET_OK);
  EXPECT_EQ(pcm_info.tempo_bpm, info.tempo_bpm);
  EXPECT_EQ(pcm_info.confidence, info.confidence);
  EXPECT_EQ(pcm_info.bar_confidence, info.bar_confidence);
  EXPECT_EQ(copy(dancenet_rhythm_beat_times, pcm.get()), beats);
  EXPECT_EQ(copy(dancenet_rhythm_beat_in_bar, pcm.get()), in_bar);
  EXPECT_EQ(copy(dancenet_rhythm_beat_in_phrase, pcm.get()), in_phrase);
  EXPECT_EQ(copy(dancenet_rhythm_downbeats, pcm.get()), copy(dancenet_rhythm_downbeats, r.get()));
  EXPECT_EQ(copy(dancenet_rhythm_phrase_starts, pcm.get()), copy(dancenet_rhythm_phrase_starts, r.get()));
}

TEST(CApiAnalysis, ARhythmTakesTheCallersTempoBeatsAndBarModel) {
  dancenet_rhythm_options o;
  ASSERT_EQ(dancenet_rhythm_options_init(&o), DANCENET_OK);
  EXPECT_EQ(o.tempo_bpm, 0);
  EXPECT_EQ(o.beats, nullptr);
  EXPECT_EQ(o.bar_model, nullptr);
  o.bar_model = "";  // as NULL: the shipped model
  const RhythmPtr shipped = rhythm_of_file(capi_song(), &o);
  const RhythmPtr plain = rhythm_of_file(capi_song(), nullptr);
  EXPECT_EQ(copy(dancenet_rhythm_downbeats, shipped.get()), copy(dancenet_rhythm_downbeats, plain.get()));
  o.tempo_bpm = 60;
  dancenet_rhythm_info info;
  const RhythmPtr slow = rhythm_of_file(capi_song(), &o);
  ASSERT_EQ(dancenet_rhythm_get_info(slow.get(), &info), DANCENET_OK);
  EXPECT_EQ(info.tempo_bpm, 60);

  const std::vector<double> given = {0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0};
  dancenet_rhythm_options_init(&o);
  o.beats = given.data();
  o.beat_count = given.size();
  const test::TempDir tmp;
  const std::string five = test::write_flat_bar_model(tmp.file("five.json"), 5);
  o.bar_model = five.c_str();
  const RhythmPtr r = rhythm_of_file(capi_song(), &o);
  ASSERT_EQ(dancenet_rhythm_get_info(r.get(), &info), DANCENET_OK);
  EXPECT_EQ(copy(dancenet_rhythm_beat_times, r.get()), given);
  EXPECT_EQ(info.confidence, 1.0);
  EXPECT_EQ(info.beats_per_bar, 5);
  EXPECT_EQ(copy(dancenet_rhythm_downbeats, r.get()), std::vector<double>({0.5, 3.0}));
}

TEST(CApiAnalysis, LoadAudioIsTheAudioModules) {
  for (int rate : {0, 44100}) {
    const audio::Audio a = audio::load_audio(capi_song(), rate ? rate : 22050);
    float* samples = nullptr;
    size_t n = 0;
    ASSERT_EQ(dancenet_load_audio(capi_song().c_str(), rate, &samples, &n), DANCENET_OK) << dancenet_last_error();
    EXPECT_EQ(std::vector<float>(samples, samples + n), a.samples) << rate;
    dancenet_free(samples);
  }
}

TEST(CApiGenerate, TwoThreadsGenerateWithOneModelAtOnce) {
  const std::vector<float> want1 = copy(dancenet_dance_rotations, dance_of_file(11).get());
  const std::vector<float> want2 = copy(dancenet_dance_rotations, dance_of_file(12).get());
  ASSERT_NE(want1, want2);
  std::vector<float> got1, got2;
  std::thread t1([&] { got1 = copy(dancenet_dance_rotations, dance_of_file(11).get()); });
  std::thread t2([&] { got2 = copy(dancenet_dance_rotations, dance_of_file(12).get()); });
  t1.join();
  t2.join();
  EXPECT_EQ(got1, want1);
  EXPECT_EQ(got2, want2);
}

}  // namespace
}  // namespace dancenet
