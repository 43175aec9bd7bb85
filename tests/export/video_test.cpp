// Videos: an .mp4 read back by FFmpeg's own decoder has one H.264 and one AAC stream of the
// song's length at 30 fps and the asked size, its pictures are the renderer's (PSNR), its
// sound is the song; the follow camera is smooth; bad options fail in one line and write
// nothing. A build without FFmpeg says so instead.
#include "dancenet/export/export.hpp"
#include "dancenet/export/video.hpp"

#include "dancenet/audio/io.hpp"
#include "dancenet/synth/groove_song.hpp"
#include "export/export_test_util.hpp"
#include "export/video_probe.hpp"

#include "common/command.hpp"
#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

namespace dancenet::exporter {
namespace {

namespace fs = std::filesystem;
using dancenet::test::TempDir;

// A 3.3 s song (a sweep, so a shifted or wrong sound shows) written as WAV at 22.05 kHz.
std::string write_song(const TempDir& dir, double seconds = 3.3) {
  std::vector<float> s(size_t(seconds * 22050));
  for (size_t i = 0; i < s.size(); ++i) {
    const double t = i / 22050.0;
    s[i] = float(0.5 * std::sin(2 * M_PI * (220 * t + 100 * t * t)));
  }
  const std::string path = dir.file("song.wav");
  audio::write_audio(path, s, 22050);
  return path;
}

TEST(VideoSize, ParsesWxHAndRejectsTheRest) {
  VideoOptions o;
  parse_video_size("640x360", o);
  EXPECT_EQ(o.width, 640);
  EXPECT_EQ(o.height, 360);
  for (const char* bad : {"640", "640x", "x360", "640x360x2", "640*360", "abc", "641x360", "32x32", "100000x100000", "-640x360"})
    EXPECT_TRUE(test::throws_one_clear_line([&] { parse_video_size(bad, o); }, bad, "--size")) << bad;
}

// The size parser, fuzzed: mutants of a valid size either parse to an allowed size or fail
// with one line that names the option, never crash or throw anything else.
TEST(VideoSize, MutantsParseInRangeOrFailInOneLine) {
  std::mt19937 rng(18);
  const std::string alphabet = "0123456789xX -+.\n";
  int parsed = 0, rejected = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string s = "1280x720";
    for (int e = 0, edits = 1 + int(rng() % 3); e < edits; ++e) {
      const size_t at = rng() % (s.size() + 1);
      const char c = rng() % 2 ? alphabet[rng() % alphabet.size()] : char(rng() % 256);
      const int kind = int(rng() % 3);
      if (kind == 0 && at < s.size()) s[at] = c;
      if (kind == 1) s.insert(s.begin() + at, c);
      if (kind == 2 && at < s.size()) s.erase(at, 1);
    }
    VideoOptions o;
    try {
      parse_video_size(s, o);
      ++parsed;
      EXPECT_TRUE(o.width >= 64 && o.width <= 3840 && o.height >= 64 && o.height <= 2160 && o.width % 2 == 0 && o.height % 2 == 0)
          << s;
    } catch (const std::runtime_error& e) {
      ++rejected;
      EXPECT_TRUE(test::is_one_clear_line(e.what(), "--size")) << s;
    }
  }
  EXPECT_GT(parsed, 10);
  EXPECT_GT(rejected, 1000);
}

TEST(VideoCamera, FollowsTheDancerWithoutShaking) {
  // The pelvis travels 2 m in 4 s and jitters 3 cm at 10 Hz on the way.
  motion::Motion m = testing::smooth_motion(120, 30, 4, 0.3f);
  for (int t = 0; t < m.frames(); ++t)
    m.root_positions[t] = Eigen::Vector3f(0.5f * t / 30 + 0.03f * std::sin(2 * float(M_PI) * 10 * t / 30 + 0.5f), 0.9f, 0);
  const auto path = camera_path(m, 120, 30);
  ASSERT_EQ(path.size(), 120u);
  double camera_jerk = 0, pelvis_jerk = 0, off = 0;
  for (int t = 1; t + 1 < 120; ++t) {
    camera_jerk = std::max(camera_jerk, double((path[t + 1] - 2 * path[t] + path[t - 1]).norm()));
    pelvis_jerk = std::max(pelvis_jerk, double((m.root_positions[t + 1] - 2 * m.root_positions[t] + m.root_positions[t - 1]).norm()));
    if (t >= 30 && t <= 90) off = std::max(off, double(std::abs(path[t].x() - 0.5f * t / 30)));  // a second from the ends
    EXPECT_FLOAT_EQ(path[t].y(), 0.95f);
  }
  EXPECT_LT(camera_jerk, pelvis_jerk / 10) << "the camera shakes with the pelvis";
  EXPECT_LT(off, 0.03) << "the camera lags behind the travel";
}

#ifdef DANCENET_FFMPEG

// A 320×180 video of a 4 s dance with the 3.3 s song, and what FFmpeg reads back from it.
struct Written {
  TempDir dir;
  motion::Motion dance = testing::smooth_motion(120, 30, 7);
  std::string song = write_song(dir), path = dir.file("dance.mp4");
  testing::Probe probe;
  Written() {
    ExportOptions o;
    o.video.width = 320;
    o.video.height = 180;
    o.video.music = song;
    export_motion(path, dance, o);
    probe = testing::probe_video(path);
  }
};

const Written& written() {
  static const Written w;
  return w;
}

TEST(Video, Mp4HasOneH264AndOneAacStreamOfTheSongsLength) {
  const auto& p = written().probe;
  EXPECT_EQ(p.video_streams, 1);
  EXPECT_EQ(p.audio_streams, 1);
  EXPECT_EQ(p.video_codec, "h264");
  EXPECT_EQ(p.audio_codec, "aac");
  EXPECT_EQ(p.width, 320);
  EXPECT_EQ(p.height, 180);
  EXPECT_NEAR(p.fps, 30, 1e-6);
  const double song_s = 3.3, frame_s = 1.0 / 30;
  EXPECT_EQ(p.pictures.size(), 99u);  // round(3.3 × 30)
  EXPECT_NEAR(p.video_s, song_s, frame_s / 2);  // 99 frames of 1/30 s: the nearest whole number of frames
  EXPECT_NEAR(p.audio_s, song_s, frame_s);
  EXPECT_NEAR(p.file_s, song_s, frame_s);
}

TEST(Video, DecodedFramesAreTheRenderersPicturesAtTheirTimes) {
  const auto& w = written();
  ASSERT_EQ(w.probe.pictures.size(), 99u);
  const VideoFrames frames(w.dance, 99, 30, 320, 180);
  for (int k : {0, 31, 62, 97}) {
    const double own = testing::psnr(w.probe.pictures[k], frames.frame(k));
    EXPECT_GE(own, 30) << "frame " << k;
    // The frame is the renderer's picture for its own time, not a neighbour's.
    for (int other : {k - 1, k + 1})
      if (other >= 0 && other < 99) {
        const double theirs = testing::psnr(w.probe.pictures[k], frames.frame(other));
        EXPECT_GT(own, theirs + 1) << "frame " << k << " looks like frame " << other;
      }
  }
}

TEST(Video, TheSoundIsTheSongInSync) {
  const auto& w = written();
  const audio::Audio song = audio::load_audio(w.song, w.probe.audio_rate);
  const auto& got = w.probe.sound;
  ASSERT_GE(got.size(), song.samples.size() - 1024);
  // Normalised correlation at lags around 0: the best is at 0 (AAC's priming is trimmed)
  // and close to 1 (the sweep survives the encoder).
  auto correlation = [&](int lag) {
    double ab = 0, aa = 0, bb = 0;
    for (size_t i = 2000; i + 2000 < song.samples.size(); ++i) {
      const double a = song.samples[i], b = got[i + lag];
      ab += a * b;
      aa += a * a;
      bb += b * b;
    }
    return ab / std::sqrt(aa * bb + 1e-30);
  };
  int best = 0;
  for (int lag = -200; lag <= 200; ++lag)
    if (correlation(lag) > correlation(best)) best = lag;
  EXPECT_EQ(best, 0);
  EXPECT_GT(correlation(0), 0.95);
}

TEST(Video, GifIsAShortSilentLoop) {
  TempDir dir;
  const auto m = testing::smooth_motion(120, 30, 3);
  ExportOptions o;
  o.video.width = 160;
  o.video.height = 90;
  o.video.seconds = 1;
  const std::string path = dir.file("loop.gif");
  export_motion(path, m, o);
  const auto p = testing::probe_video(path);
  EXPECT_EQ(p.video_streams, 1);
  EXPECT_EQ(p.audio_streams, 0);
  EXPECT_EQ(p.video_codec, "gif");
  EXPECT_EQ(p.width, 160);
  EXPECT_EQ(p.height, 90);
  ASSERT_EQ(p.pictures.size(), size_t(kGifFps));
  // 256 colours, dithered: close to the renderer's picture, if not as close as H.264.
  const VideoFrames frames(m, kGifFps, kGifFps, 160, 90);
  EXPECT_GE(testing::psnr(p.pictures[12], frames.frame(12)), 20);
}

TEST(Video, BadOptionsFailInOneLineAndWriteNothing) {
  TempDir dir;
  const std::string song = write_song(dir, 1.0);
  const auto m = testing::smooth_motion(30, 30, 5);
  const std::string out = dir.file("v.mp4");
  auto attempt = [&](const VideoOptions& v) {
    ExportOptions o;
    o.video = v;
    return [&, o] { export_motion(out, m, o); };
  };
  VideoOptions ok;
  ok.width = 128;
  ok.height = 72;
  ok.music = song;
  VideoOptions v = ok;
  v.music.clear();
  EXPECT_TRUE(test::throws_one_clear_line(attempt(v), out, "needs the song"));
  v = ok;
  v.music = dir.file("missing.wav");
  EXPECT_TRUE(test::throws_one_clear_line(attempt(v), out, "missing.wav"));
  v = ok;
  v.width = 100000;
  EXPECT_TRUE(test::throws_one_clear_line(attempt(v), out, "size"));
  v = ok;
  v.height = 71;
  EXPECT_TRUE(test::throws_one_clear_line(attempt(v), out, "even"));
  v = ok;
  v.seconds = NAN;
  EXPECT_TRUE(test::throws_one_clear_line(attempt(v), out, "--seconds"));
  // A song that is not audio fails when it is read, after the temporary file was begun.
  v = ok;
  v.music = dir.write("noise.wav", "RIFF, but not really");
  EXPECT_TRUE(test::throws_one_clear_line(attempt(v), out, "noise.wav"));
  for (const auto& e : fs::directory_iterator(dir.path())) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "song.wav" || name == "noise.wav") << "left behind: " << name;
  }
}

TEST(VideoCli, GenerateWritesAnMp4OfTheSongAndRejectsBadSizes) {
  TempDir dir;
  synth::SongSpec spec;
  spec.seconds = 4;
  const synth::GrooveSong groove = synth::make_song(spec);
  const std::string song = dir.file("groove.wav");
  audio::write_audio(song, groove.samples, groove.sample_rate);
  const std::string out = dir.file("dance.mp4");
  const auto r = test::run_dancenet("generate " + song + " --out " + out + " --size 160x96");
  ASSERT_EQ(r.status, 0) << r;
  const auto p = testing::probe_video(out);
  EXPECT_EQ(p.video_codec, "h264");
  EXPECT_EQ(p.audio_codec, "aac");
  EXPECT_EQ(p.width, 160);
  EXPECT_EQ(p.height, 96);
  EXPECT_NEAR(p.video_s, audio::load_audio(song).duration(), 1.0 / 30);
  EXPECT_NE(r.err.find("video"), std::string::npos) << "no progress report: " << r;

  const std::string bad = dir.file("bad.mp4");
  for (const std::string size : {"1280", "0x0", "99999x720", "1281x720"})
    EXPECT_TRUE(test::fails_with_one_clear_line(test::run_dancenet("generate " + song + " --out " + bad + " --size " + size), size,
                                                "--size"));
  EXPECT_TRUE(test::fails_with_one_clear_line(test::run_dancenet("generate " + song + " --out " + dir.file("d.glb") + " --size 640x360"),
                                              "d.glb", "--size"));
  EXPECT_FALSE(fs::exists(bad));
  EXPECT_FALSE(fs::exists(dir.file("d.glb")));
}

#else

TEST(Video, ABuildWithoutFfmpegSaysSoAndWritesNothing) {
  TempDir dir;
  const std::string song = write_song(dir, 1.0);
  ExportOptions o;
  o.video.music = song;
  const std::string out = dir.file("v.mp4");
  EXPECT_FALSE(video_supported());
  EXPECT_TRUE(test::throws_one_clear_line([&] { export_motion(out, testing::smooth_motion(30, 30, 5), o); }, out, "lacks FFmpeg"));
  EXPECT_FALSE(fs::exists(out));
}

#endif

}  // namespace
}  // namespace dancenet::exporter
