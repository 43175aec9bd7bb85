// `dancenet bench features`: decode + features + beats of a generated 3-minute stereo
// 44.1 kHz song (a 16-bit WAV), and the beat work alone (`beats_ms`); beside them
// tools/audio_reference.py doing that work (at one tempo) in the same invocation; and the peak
// memory of `dancenet beats` on an hour, in a child process.
#include <sndfile.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "cli/bench.hpp"
#include "dancenet/audio/bars.hpp"
#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/features.hpp"
#include "dancenet/synth/groove_song.hpp"

namespace dancenet::cli {
namespace {

namespace fs = std::filesystem;

// Writes `copies` back-to-back copies of a stereo version of `song` (slightly different
// left/right mixes) as 16-bit WAV.
void write_stereo_wav(const std::string& path, const synth::GrooveSong& song, int copies) {
  SF_INFO info{};
  info.samplerate = song.sample_rate;
  info.channels = 2;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
  if (!f) throw std::runtime_error(path + ": cannot write the benchmark song");
  std::vector<float> stereo(2 * 65536);
  for (int c = 0; c < copies; ++c)
    for (size_t i = 0; i < song.samples.size(); i += 65536) {
      size_t n = std::min<size_t>(65536, song.samples.size() - i);
      for (size_t k = 0; k < n; ++k) {
        float s = song.samples[i + k];
        stereo[2 * k] = 0.9f * s;
        stereo[2 * k + 1] = 0.8f * s + (k % 2 ? 0.001f : -0.001f);
      }
      sf_writef_float(f, stereo.data(), sf_count_t(n));
    }
  sf_close(f);
}

audio::BeatTrack decode_analyse_track(const std::string& path, int* frames = nullptr) {
  audio::Analysis a = audio::analyze_file(path);
  if (frames) *frames = a.num_frames();
  return audio::track_beats(a);
}

const BenchKind kind{
    "features", "decode + features + beats of a 3-minute stereo 44.1 kHz song", [](const BenchOptions& opt) {
      const BenchDir scratch("features");
      const fs::path& dir = scratch.path;
      synth::SongSpec spec;
      spec.bpm = 124;
      spec.seconds = 180;
      spec.sample_rate = 44100;
      // The hour first, as a separate process: a 3-minute song at 22050 Hz written 20 times.
      const std::string hour = (dir / "hour.wav").string();
      {
        synth::SongSpec mono = spec;
        mono.sample_rate = audio::kSampleRate;
        write_stereo_wav(hour, synth::make_song(mono), 20);
      }
      const auto child = run_child({"beats", hour, "--out", (dir / "hour-beats.txt").string()});
      const double hour_mb = child ? child->peak_rss_mb : -1, hour_s = child ? child->seconds : -1;
      fs::remove(hour);

      synth::GrooveSong song = synth::make_song(spec);
      const std::string wav = (dir / "song.wav").string();
      write_stereo_wav(wav, song, 1);
      audio::BeatTrack bt;
      int frames = 0;
      BenchResult r;
      r.cpp_ms = time_median_ms(opt.repeats, [&] { bt = decode_analyse_track(wav, &frames); });
      // CPU time of one more run: on a shared machine wall time mostly measures the others.
      timespec c0{}, c1{};
      clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
      decode_analyse_track(wav);
      clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
      const double cpu_ms = (c1.tv_sec - c0.tv_sec) * 1e3 + (c1.tv_nsec - c0.tv_nsec) / 1e6;
      // The beat work alone (tempo, DP, octave and swing checks, attack alignment, bars), on
      // the analysed song.
      const audio::Analysis analysed = audio::analyze_file(wav);
      const double beats_ms = time_median_ms(opt.repeats, [&] {
        const audio::BeatTrack b = audio::track_beats(analysed);
        audio::track_bars(analysed, b.beats);
      });
      r.details = {{"audio_s", 180.0},
                   {"cpp_cpu_ms", cpu_ms},
                   {"beats_ms", beats_ms},
                   {"input", "3 min, 2 channels, 44100 Hz, 16-bit WAV"},
                   {"frames", frames},
                   {"beats", bt.beats.size()},
                   {"tempo_bpm", bt.tempo_bpm},
                   {"beat_f_vs_truth", audio::beat_f_measure(song.beats, bt.beats)},
                   {"hour_peak_rss_mb", hour_mb},  // `dancenet beats` on 1 h, 2 ch, 22050 Hz
                   {"hour_s", hour_s}};
      const std::string script = std::string(DANCENET_SOURCE_DIR) + "/tools/audio_reference.py";
      if (opt.reference && fs::exists("/usr/bin/python3") && fs::exists(script)) {
        std::string cmd = "/usr/bin/python3 '" + script + "' bench '" + wav + "' 2>/dev/null";
        if (FILE* p = popen(cmd.c_str(), "r")) {
          std::string out;
          char buf[4096];
          while (size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
          if (pclose(p) == 0) {
            auto j = nlohmann::json::parse(out, nullptr, false);
            if (j.is_object() && j.contains("ms")) {
              r.reference_ms = j["ms"].get<double>();
              auto ref_beats = j["beats"].get<std::vector<double>>();
              r.details["reference_tempo_bpm"] = j["tempo_bpm"];
              r.details["beat_f_cpp_vs_reference"] = audio::beat_f_measure(ref_beats, bt.beats, 0.07, 0.0);
            }
          }
        }
      }
      return r;
    }};

}  // namespace
}  // namespace dancenet::cli
