// Making and writing the synthetic dataset: one song per index from its own random
// streams, songs in parallel (OpenMP), files written atomically, the index last.
#include "dancenet/synth/dataset.hpp"

#include "dancenet/audio/io.hpp"
#include "dancenet/motion/formats.hpp"

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace dancenet::synth {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

void check_options(const SynthOptions& o) {
  if (o.songs < 1 || o.songs > 100000)
    throw std::runtime_error("synth: --songs " + std::to_string(o.songs) + " is outside 1..100000");
  if (!(o.seconds >= 4.0 && o.seconds <= 600.0))
    throw std::runtime_error("synth: --seconds " + num(o.seconds) + " is outside 4..600");
  if (o.sample_rate < 8000 || o.sample_rate > 96000)
    throw std::runtime_error("synth: --sample-rate " + std::to_string(o.sample_rate) + " is outside 8000..96000");
  if (!(o.fps >= 10 && o.fps <= 120)) throw std::runtime_error("synth: fps " + num(o.fps) + " is outside 10..120");
}

void write_json(const fs::path& path, const json& j) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path.string() + ": cannot write");
    out << j.dump(1) << '\n';
    if (!out.flush()) throw std::runtime_error(path.string() + ": write failed");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path.string() + ": cannot rename into place (" + ec.message() + ")");
}

std::string move_label(Style style, int move) {
  const auto& moves = style_moves(style);
  return move < 0 ? moves[-move - 1].name + "/mirror" : moves[move].name;
}

json beats_json(const SynthSong& s, const SynthOptions& o) {
  const SongPlan& p = s.plan;
  json sections = json::array();
  for (const Section& sec : p.sections) {
    const int first = sec.first_bar * p.meter, end = (sec.first_bar + sec.bars) * p.meter;
    const double start = p.first_beat_s + first * p.beat_period();
    const double stop = std::min(p.duration_s, p.first_beat_s + end * p.beat_period());
    sections.push_back({{"name", sec.name}, {"start_s", start}, {"end_s", stop}, {"energy", sec.energy}});
  }
  json moves = json::array();
  for (int m : s.dance.beat_moves) moves.push_back(move_label(p.style, m));
  return {{"id", s.id}, {"style", style_name(p.style)}, {"tempo_bpm", p.tempo_bpm}, {"meter", p.meter},
          {"swing", p.swing}, {"sample_rate", o.sample_rate}, {"duration_s", p.duration_s},
          {"beats", p.beats}, {"downbeats", p.downbeats()}, {"sections", sections}, {"moves", moves}};
}

json vocabulary_json() {
  json styles = json::object();
  for (Style st : kAllStyles) {
    json moves = json::array();
    // Each move as listed and as the grammar also dances it, mirrored left/right.
    for (const DanceMove& m : style_moves(st))
      for (bool mirrored : {false, true}) {
        const PoseChannels pose = mirrored ? mirror_pose(m.pose) : m.pose;
        json rots = json::array();
        for (int j = 0; j < kSmplJoints; ++j) {
          const Eigen::Quaternionf q = joint_rotation(pose, j);
          rots.push_back({q.x(), q.y(), q.z(), q.w()});
        }
        moves.push_back({{"name", m.name}, {"mirrored", mirrored}, {"strong", m.strong},
                         {"root_offset_m", {pose[kRootX], pose[kRootZ]}}, {"local_rotations", rots}});
      }
    styles[style_name(st)] = {{"moves", moves}};
  }
  return {{"frame", "ours: right-handed, +y up, metres; local rotations xyzw, SMPL joint order"},
          {"styles", styles}};
}

}  // namespace

SynthSong make_synth_song(const SynthOptions& o, int index) {
  check_options(o);
  // Three independent streams per song, so changing the dance never changes the music.
  SynthRng plan_rng(o.seed, 3ull * index), dance_rng(o.seed, 3ull * index + 1);
  const uint64_t noise_seed = SynthRng(o.seed, 3ull * index + 2).next();
  SynthSong s;
  char id[32];
  std::snprintf(id, sizeof id, "synth_%05d", index);
  s.id = id;
  s.plan = make_song_plan(kAllStyles[index % kStyleCount], o.seconds, plan_rng);
  s.notes = arrange_song(s.plan, plan_rng);
  s.audio = render_song(s.plan, s.notes, o.sample_rate, noise_seed);
  s.dance = synthesise_dance(s.plan, dance_rng, o.fps);
  return s;
}

void write_synth_dataset(const std::string& dir, const SynthOptions& o, const std::function<void(int, int)>& progress) {
  check_options(o);
  const fs::path root(dir);
  std::error_code ec;
  for (const char* sub : {"music", "motion", "beats"}) {
    fs::create_directories(root / sub, ec);
    if (ec || !fs::is_directory(root / sub))
      throw std::runtime_error(dir + ": cannot create folder '" + sub + "' (" + (ec ? ec.message() : "not a folder") + ")");
  }

  std::vector<json> items(o.songs);
  std::string error;
  std::atomic<bool> failed{false};
  int done = 0;
#pragma omp parallel for schedule(dynamic, 1)
  for (int i = 0; i < o.songs; ++i) {
    if (failed) continue;  // after an error the remaining songs are skipped
    try {
      const SynthSong s = make_synth_song(o, i);
      audio::write_audio((root / "music" / (s.id + ".wav")).string(), s.audio, o.sample_rate);
      motion::write_phantomdance((root / "motion" / (s.id + ".json")).string(), s.dance.motion);
      write_json(root / "beats" / (s.id + ".json"), beats_json(s, o));
      items[i] = {{"id", s.id}, {"style", style_name(s.plan.style)}, {"tempo_bpm", s.plan.tempo_bpm},
                  {"meter", s.plan.meter}, {"duration_s", s.plan.duration_s}, {"beats_count", s.plan.beats.size()},
                  {"music", "music/" + s.id + ".wav"}, {"motion", "motion/" + s.id + ".json"},
                  {"beats", "beats/" + s.id + ".json"}};
#pragma omp critical(synth_progress)
      {
        ++done;
        if (progress && !failed) progress(done, o.songs);
      }
    } catch (const std::exception& e) {
#pragma omp critical(synth_progress)
      {
        if (error.empty()) error = e.what();
        failed = true;
      }
    }
  }
  if (!error.empty()) throw std::runtime_error(error);

  write_json(root / "vocabulary.json", vocabulary_json());
  json styles = json::array();
  for (Style st : kAllStyles) styles.push_back(style_name(st));
  write_json(root / "index.json", {{"format", "dancenet-synth"}, {"version", 1}, {"seed", o.seed},
                                   {"songs", o.songs}, {"seconds", o.seconds}, {"sample_rate", o.sample_rate},
                                   {"fps", o.fps}, {"styles", styles}, {"vocabulary", "vocabulary.json"},
                                   {"items", items}});
}

}  // namespace dancenet::synth
