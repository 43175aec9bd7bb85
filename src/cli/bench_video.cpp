// `dancenet bench video`: a 3-minute dance (bench_dance) with a 3-minute song to a 1280×720
// .mp4, as `dancenet generate --out dance.mp4` writes it: every frame rendered, encoded
// (H.264 + AAC) and muxed. The target is real time: `realtime_factor` = song seconds / wall
// seconds ≥ 1; cpu_s is the CPU time it took (all threads). Each timed run is a whole video, so there is no warm-up run (nothing in it
// warms: the renderer allocates per thread, the encoders start afresh).
#include "cli/bench.hpp"

#include "dancenet/audio/io.hpp"
#include "dancenet/core/threads.hpp"
#include "dancenet/export/video.hpp"
#include "dancenet/synth/groove_song.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace dancenet::cli {
namespace {

namespace fs = std::filesystem;

double cpu_seconds() {  // user + system time of this process, all threads
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + 1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

const BenchKind kind{
    "video", "3-minute dance + song to a 1280x720 .mp4 (render, H.264, AAC); real time is realtime_factor >= 1",
    [](const BenchOptions& opt) {
      if (!exporter::video_supported()) throw std::runtime_error("bench video: this build lacks FFmpeg");
      const BenchDir scratch("video");
      const fs::path& dir = scratch.path;
      synth::SongSpec spec;
      spec.seconds = 180;
      const synth::GrooveSong song = synth::make_song(spec);
      exporter::VideoOptions v;
      v.music = (dir / "song.wav").string();
      audio::write_audio(v.music, song.samples, song.sample_rate);
      const motion::Motion dance = bench_dance(30, 0.6f, 0.05f, 0.05f);
      const std::string out = (dir / "dance.mp4").string();
      std::vector<double> ms;
      double cpu = 0;
      for (int i = 0; i < opt.repeats; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = cpu_seconds();
        exporter::write_video(out, dance, v);
        cpu += cpu_seconds() - c0;
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      }
      std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
      BenchResult r;
      r.cpp_ms = ms[ms.size() / 2];
      const double song_s = audio::load_audio(v.music).duration();
      r.details["song_s"] = song_s;
      r.details["size"] = std::to_string(v.width) + "x" + std::to_string(v.height);
      r.details["frames"] = int(std::lround(song_s * exporter::kVideoFps));
      r.details["realtime_factor"] = song_s / (r.cpp_ms / 1000);
      r.details["frames_per_s"] = std::lround(song_s * exporter::kVideoFps) / (r.cpp_ms / 1000);
      r.details["mp4_bytes"] = fs::file_size(out);
      r.details["threads"] = core::num_threads();
      // CPU seconds per run: on a machine shared with other work the wall time says more
      // about the neighbours; cpu_s / threads is the wall time the video needs on idle cores.
      r.details["cpu_s"] = cpu / opt.repeats;
      return r;
    }};

}  // namespace
}  // namespace dancenet::cli
