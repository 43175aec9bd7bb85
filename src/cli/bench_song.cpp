// `dancenet bench song`: the job users come for, timed whole. A 3-minute song (synthesised,
// 120 BPM, written as a 22.05 kHz WAV) to a .glb with the default model, features and beats
// included, as `dancenet generate` does it (one generate::generate_song_file per run). Also,
// in a fresh child process, a 10-minute song: its wall time and peak memory, the check that
// long songs stay within bounded memory. The PyTorch reference's figure for the model part
// is `bench generate`'s (360 beats = 3 minutes at 120 BPM).
#include "cli/bench.hpp"

#include "dancenet/audio/io.hpp"
#include "dancenet/generate/song_file.hpp"
#include "dancenet/synth/groove_song.hpp"


#include <filesystem>
#include <string>

namespace dancenet::cli {
namespace {

namespace fs = std::filesystem;

std::string write_song(const fs::path& dir, double seconds) {
  synth::SongSpec spec;
  spec.bpm = 120;
  spec.seconds = seconds;
  const synth::GrooveSong song = synth::make_song(spec);
  const std::string path = (dir / ("song-" + std::to_string(int(seconds)) + "s.wav")).string();
  audio::write_audio(path, song.samples, song.sample_rate);
  return path;
}

const BenchKind kind{
    "song", "3-minute song to .glb with the default model (features included); 10-minute song's memory",
    [](const BenchOptions& opt) {
      const BenchDir scratch("song");
      const fs::path& dir = scratch.path;
      generate::SongFileOptions a;
      a.model = opt.config.empty() ? generate::default_model_path() : opt.config;  // --config names the model here
      a.music = write_song(dir, 180);
      a.out = (dir / "dance.glb").string();
      generate::SongFileSummary s;
      BenchResult r;
      r.cpp_ms = time_median_ms(opt.repeats, [&] { s = generate::generate_song_file(a); });
      r.details["song_s"] = 180;
      r.details["beats"] = s.beats;
      r.details["frames"] = s.frames;
      r.details["glb_bytes"] = fs::file_size(a.out);
      const std::string ten = write_song(dir, 600);
      if (const auto child = run_child({"generate", ten, "--model", a.model, "--out", (dir / "ten.glb").string()})) {
        r.details["ten_minute_s"] = child->seconds;
        r.details["ten_minute_peak_rss_mb"] = child->peak_rss_mb;
      } else {
        r.details["ten_minute_s"] = nullptr;  // the child failed: the figure is missing, not zero
      }
      return r;
    }};

}  // namespace
}  // namespace dancenet::cli
