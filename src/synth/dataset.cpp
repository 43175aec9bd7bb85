// Making and writing the synthetic dataset: one song per index from its own random
// streams, songs in parallel (OpenMP), files written atomically, the index last.
#include "dancenet/synth/dataset.hpp"

#include "dancenet/synth/choreography.hpp"
#include "dancenet/synth/gm_render.hpp"
#include "dancenet/synth/style_stance.hpp"

#include "dancenet/audio/io.hpp"
#include "dancenet/core/threads.hpp"
#include "dancenet/motion/formats.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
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
  if (o.dances_per_song < 1 || o.dances_per_song > 16)
    throw std::runtime_error("synth: --dances-per-song " + std::to_string(o.dances_per_song) + " is outside 1..16");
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

// The id of dance k of a song: the song's id for the first, "<id>_d<k>" for the others.
std::string dance_id(const SynthSong& s, int k) { return k == 0 ? s.id : s.id + "_d" + std::to_string(k); }

json beats_json(const SynthSong& s, int k, const SynthOptions& o) {
  const SongPlan& p = s.plan;
  json sections = json::array();
  for (const Section& sec : p.sections) {
    const int first = sec.first_bar * p.meter, end = (sec.first_bar + sec.bars) * p.meter;
    const double start = p.first_beat_s + first * p.beat_period();
    const double stop = std::min(p.duration_s, p.first_beat_s + end * p.beat_period());
    sections.push_back({{"name", sec.name}, {"start_s", start}, {"end_s", stop}, {"energy", sec.energy}});
  }
  return {{"id", dance_id(s, k)}, {"song", s.id}, {"dance", k}, {"style", style_name(p.style)}, {"tempo_bpm", p.tempo_bpm}, {"meter", p.meter},
          {"swing", p.swing}, {"sample_rate", o.sample_rate}, {"duration_s", p.duration_s},
          {"beats", p.beats}, {"downbeats", p.downbeats()}, {"sections", sections}, {"instruments", instruments_json(s.instruments)},
          {"moves", s.dances[k].beat_moves}};
}

// Every style's key poses for the nearest-style check of eval/style.hpp: the first poses of
// 160 moves spread over the library, each in the style's carriage (style_stance.hpp). Styles
// share moves, so it is the carriage that tells them apart, as in the dances.
json vocabulary_json(MoveSource source) {
  const MoveLibrary& lib = move_library(source);
  json styles = json::object();
  for (Style st : kAllStyles) {
    json moves = json::array();
    const size_t n = std::min<size_t>(160, lib.moves.size());
    for (size_t k = 0; k < n; ++k) {
      const Move& m = lib.moves[k * lib.moves.size() / n];
      json rots = json::array();
      for (const Eigen::Quaternionf& q : with_style(m.rotations.front(), st)) rots.push_back({q.x(), q.y(), q.z(), q.w()});
      const bool mirrored = m.name.size() > 7 && m.name.compare(m.name.size() - 7, 7, "/mirror") == 0;
      moves.push_back({{"name", m.name}, {"mirrored", mirrored}, {"strong", m.accent},
                       {"root_offset_m", {0.0, 0.0}}, {"local_rotations", rots}});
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
  SynthRng plan_rng(o.seed, 3ull * index), dance_rng(o.seed, 3ull * index + 1), sound_rng(o.seed, 3ull * index + 2);
  const uint64_t noise_seed = sound_rng.next();
  SynthSong s;
  char id[32];
  std::snprintf(id, sizeof id, "synth_%05d", index);
  s.id = id;
  s.plan = make_song_plan(kAllStyles[index % kStyleCount], o.seconds, plan_rng);
  s.notes = arrange_song(s.plan, plan_rng);
  s.instruments = draw_instruments(s.plan.style, sound_rng, o.instruments);
  s.audio = s.instruments.kind == InstrumentKind::GeneralMidi
                ? render_song_gm(s.plan, s.notes, o.sample_rate, s.instruments,
                                 o.soundfont.empty() ? default_soundfont() : o.soundfont)
                : render_song(s.plan, s.notes, o.sample_rate, noise_seed);
  s.dances.push_back(synthesise_dance(s.plan, dance_rng, o.fps, o.moves));
  // Further dances of the same music draw from streams of their own.
  for (int k = 1; k < o.dances_per_song; ++k) {
    SynthRng more(o.seed ^ (0xD1B54A32D192ED03ull * uint64_t(k)), 3ull * index + 1);
    s.dances.push_back(synthesise_dance(s.plan, more, o.fps, o.moves));
  }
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

  std::vector<json> items(size_t(o.songs) * o.dances_per_song);
  int done = 0;
  std::mutex report;
  core::parallel_for_each(o.songs, [&](int i) {  // the first failure ends the run
    const SynthSong s = make_synth_song(o, i);
    audio::write_audio((root / "music" / (s.id + ".wav")).string(), s.audio, o.sample_rate);
    for (int k = 0; k < o.dances_per_song; ++k) {
      const std::string id = dance_id(s, k);
      motion::write_phantomdance((root / "motion" / (id + ".json")).string(), s.dances[k].motion);
      write_json(root / "beats" / (id + ".json"), beats_json(s, k, o));
      items[size_t(i) * o.dances_per_song + k] = {
          {"id", id}, {"song", s.id}, {"dance", k}, {"style", style_name(s.plan.style)},
          {"tempo_bpm", s.plan.tempo_bpm}, {"meter", s.plan.meter}, {"duration_s", s.plan.duration_s},
          {"beats_count", s.plan.beats.size()}, {"music", "music/" + s.id + ".wav"},
          {"motion", "motion/" + id + ".json"}, {"beats", "beats/" + id + ".json"}};
    }
    const std::lock_guard<std::mutex> lock(report);  // a lock an exception releases, unlike omp critical
    ++done;
    if (progress) progress(done, o.songs);
  });

  write_json(root / "vocabulary.json", vocabulary_json(o.moves));
  json styles = json::array();
  for (Style st : kAllStyles) styles.push_back(style_name(st));
  write_json(root / "index.json", {{"format", "dancenet-synth"}, {"version", 2}, {"seed", o.seed},
                                   {"songs", o.songs}, {"seconds", o.seconds}, {"sample_rate", o.sample_rate},
                                   {"fps", o.fps}, {"dances_per_song", o.dances_per_song},
                                   {"instruments", instrument_mix_name(o.instruments)}, {"moves", move_source_name(o.moves)}, {"styles", styles}, {"vocabulary", "vocabulary.json"},
                                   {"items", items}});
}

}  // namespace dancenet::synth
