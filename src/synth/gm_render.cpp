// Playing a synthetic song's score through General MIDI instruments with libfluidsynth:
// the notes become note-on/off events on four MIDI channels, rendered offline block by
// block with one synthesiser per call (no threads, no audio driver), then mastered to a
// mono signal like the oscillator renderer's.
#include "dancenet/synth/gm_render.hpp"

#include <fluidsynth.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <utility>

namespace dancenet::synth {
namespace {

// fluidsynth reports failures through a process-wide log callback. Keeping the first error
// of the calling thread since the last clear lets the exception carry fluidsynth's reason,
// and keeps its messages off stderr.
thread_local std::string t_fluid_error;

void capture_error(int, const char* message, void*) {
  if (t_fluid_error.empty() && message) t_fluid_error = message;
}

void init_fluidsynth() {
  static std::once_flag once;
  std::call_once(once, [] {
    fluid_set_log_function(FLUID_PANIC, capture_error, nullptr);
    fluid_set_log_function(FLUID_ERR, capture_error, nullptr);
    for (int level : {FLUID_WARN, FLUID_INFO, FLUID_DBG}) fluid_set_log_function(level, nullptr, nullptr);
    // The first synthesiser fills fluidsynth's shared lookup tables, unguarded: make it
    // here, once, before threads race to.
    fluid_settings_t* settings = new_fluid_settings();
    delete_fluid_synth(new_fluid_synth(settings));
    delete_fluid_settings(settings);
  });
}

std::string fluid_reason() {
  std::string r = t_fluid_error.empty() ? "fluidsynth failed" : t_fluid_error;
  std::replace(r.begin(), r.end(), '\n', ' ');
  return r;
}

// A readable message for files fluidsynth would hand on to its DLS loader (which prints
// to stderr by itself): missing, not RIFF/sfbk, or shorter than its RIFF header says.
void check_soundfont_file(const std::string& path) {
  namespace fs = std::filesystem;
  const std::string name = "synth: soundfont " + path;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw std::runtime_error(name + " does not exist");
  const uintmax_t size = fs::file_size(path, ec);
  std::array<unsigned char, 12> head{};
  std::ifstream in(path, std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(head.data()), head.size()) ||
      std::string(head.begin(), head.begin() + 4) != "RIFF" || std::string(head.begin() + 8, head.end()) != "sfbk")
    throw std::runtime_error(name + " is not a SoundFont 2 file");
  const uintmax_t riff = 8 + (uintmax_t(head[4]) | uintmax_t(head[5]) << 8 | uintmax_t(head[6]) << 16 |
                              uintmax_t(head[7]) << 24);
  if (ec || riff > size)
    throw std::runtime_error(name + " is truncated (" + std::to_string(size) + " of " + std::to_string(riff) +
                             " bytes)");
}

constexpr int kBassChannel = 0, kChordChannel = 1, kLeadChannel = 2, kDrumChannel = 9;
constexpr int kBlock = 64;  // fluidsynth's FLUID_BUFSIZE: voices start and stop on this grid
constexpr double kDrumLength_s = 0.5;

// Mix per channel: volume (CC 7), reverb send (CC 91), chorus send (CC 93). A drum-forward
// dance mix, drums nearly dry so their onsets stay sharp; chords wetter, under the lead.
// This mix and drum_gain below were tuned on 48 songs of 20 s (docs/synth.md): with every
// part near full volume the beat tracker's F fell below 0.8 in 11 of them, with this balance in 3.
struct ChannelMix {
  int channel, volume, reverb, chorus;
};
constexpr ChannelMix kMix[] = {
    {kBassChannel, 80, 10, 0}, {kChordChannel, 60, 50, 30}, {kLeadChannel, 70, 40, 10}, {kDrumChannel, 127, 20, 0}};

// Velocity scale per drum voice: hats, shaker and hand percussion sit under kick and snare,
// as a mix engineer would put them. The kits' hats and congas are bright and loud: at full
// velocity house's off-beat open hats pulled the tracker onto the off-beat.
double drum_gain(Voice v) {
  switch (v) {
    case Voice::HatClosed: case Voice::HatOpen: case Voice::Shaker: case Voice::Rim: return 0.6;
    case Voice::Crash: return 0.7;
    case Voice::Conga: return 0.35;
    default: return 1.0;
  }
}

int drum_key(const Note& n) {
  switch (n.voice) {
    case Voice::Kick: return 36;
    case Voice::Snare: return 38;
    case Voice::Clap: return 39;
    case Voice::HatClosed: return 42;
    case Voice::HatOpen: return 46;
    case Voice::Crash: return 49;
    case Voice::Rim: return 37;
    case Voice::Shaker: return 70;
    case Voice::Conga: {
      if (n.pitch >= 58) return 64 - std::clamp(int(std::lround((n.pitch - 60) / 4.0)), 0, 2);
      int best = 41;  // the score's pop/rock fill toms: the nearest General MIDI tom
      for (int tom : {41, 43, 45, 47, 48, 50})
        if (std::abs(tom - n.pitch) < std::abs(best - n.pitch)) best = tom;
      return best;
    }
    default: return -1;
  }
}

int channel_of(Voice v) {
  switch (v) {
    case Voice::Bass: return kBassChannel;
    case Voice::Chord: return kChordChannel;
    case Voice::Lead: return kLeadChannel;
    default: return kDrumChannel;
  }
}

struct Event {
  long sample;  // on fluidsynth's block grid
  bool on;
  int channel, key, velocity;
};

long to_block(double t_s, int sr) { return std::lround(t_s * sr / kBlock) * kBlock; }

std::vector<Event> note_events(const std::vector<Note>& notes, int sr) {
  std::vector<Event> ev;
  ev.reserve(2 * notes.size());
  for (const Note& n : notes) {
    const int ch = channel_of(n.voice);
    const int key = ch == kDrumChannel ? drum_key(n) : std::clamp(int(std::lround(n.pitch)), 0, 127);
    const double gain = ch == kDrumChannel ? drum_gain(n.voice) : 1.0;
    const int vel = std::clamp(int(std::lround(1 + 126.0 * n.velocity * gain)), 1, 127);
    const double length = ch == kDrumChannel ? kDrumLength_s : std::max(n.length_s, 0.02);
    ev.push_back({to_block(n.time_s, sr), true, ch, key, vel});
    ev.push_back({std::max(to_block(n.time_s + length, sr), ev.back().sample + kBlock), false, ch, key, 0});
  }
  // At the same sample, note-offs go first, so a repeated key ends before it restarts.
  std::stable_sort(ev.begin(), ev.end(), [](const Event& a, const Event& b) {
    return a.sample != b.sample ? a.sample < b.sample : (!a.on && b.on);
  });
  return ev;
}

// fluidsynth's soundfont loader shares sample data between synthesisers through one
// process-wide cache, and prepares it with OpenMP tasks of its own. On two threads, one
// `synth` run of 240 songs crashed inside it (fluid_voice_optimize_sample, reading sample
// data that was not there) while other threads' synthesisers came and went; 1200 loads of
// shorter songs did not. So synthesisers are made, loaded and deleted one at a time across
// threads; rendering, the long part, stays parallel.
std::mutex& fluid_lifetime_mutex() {
  static std::mutex m;
  return m;
}

struct SynthDeleter {
  void operator()(fluid_synth_t* s) const {
    const std::lock_guard<std::mutex> lock(fluid_lifetime_mutex());
    delete_fluid_synth(s);
  }
  void operator()(fluid_settings_t* s) const { delete_fluid_settings(s); }
};

void set(fluid_settings_t* s, const char* name, double value) {
  if (fluid_settings_setnum(s, name, value) != FLUID_OK)
    throw std::runtime_error(std::string("synth: fluidsynth rejected setting ") + name);
}
void set(fluid_settings_t* s, const char* name, int value) {
  if (fluid_settings_setint(s, name, value) != FLUID_OK)
    throw std::runtime_error(std::string("synth: fluidsynth rejected setting ") + name);
}

void check_program(int program, const char* part) {
  if (program < 0 || program > 127)
    throw std::runtime_error(std::string("synth: ") + part + " program " + std::to_string(program) +
                             " is outside 0..127");
}

}  // namespace

std::vector<float> render_song_gm(const SongPlan& plan, const std::vector<Note>& notes, int sr,
                                  const Instruments& ins, const std::string& soundfont) {
  if (ins.kind != InstrumentKind::GeneralMidi)
    throw std::runtime_error("synth: render_song_gm needs General MIDI instruments, got oscillators");
  if (sr < 8000 || sr > 96000)
    throw std::runtime_error("synth: sample rate " + std::to_string(sr) + " Hz is outside 8000..96000");
  check_program(ins.bass_program, "bass");
  check_program(ins.chord_program, "chord");
  check_program(ins.lead_program, "lead");
  check_soundfont_file(soundfont);
  init_fluidsynth();
  t_fluid_error.clear();

  std::unique_ptr<fluid_settings_t, SynthDeleter> settings(new_fluid_settings());
  if (!settings) throw std::runtime_error("synth: fluidsynth cannot create its settings");
  fluid_settings_t* s = settings.get();
  set(s, "synth.sample-rate", double(sr));
  set(s, "synth.cpu-cores", 1);          // no worker threads: deterministic
  set(s, "synth.threadsafe-api", 0);     // one thread uses this synthesiser
  set(s, "synth.lock-memory", 0);        // no mlock of the samples (fails in containers)
  set(s, "synth.reverb.active", 1);
  set(s, "synth.reverb.room-size", 0.4);
  set(s, "synth.reverb.damp", 0.4);
  set(s, "synth.reverb.width", 0.8);
  set(s, "synth.reverb.level", 0.6);
  set(s, "synth.chorus.active", 1);
  set(s, "synth.chorus.level", 1.0);
  std::unique_ptr<fluid_synth_t, SynthDeleter> synth;
  int font = FLUID_FAILED;
  {
    const std::lock_guard<std::mutex> lock(fluid_lifetime_mutex());  // released before a throw deletes the synth
    synth.reset(new_fluid_synth(s));
    if (synth) font = fluid_synth_sfload(synth.get(), soundfont.c_str(), 0);
  }
  if (!synth) throw std::runtime_error("synth: fluidsynth cannot create a synthesiser (" + fluid_reason() + ")");
  fluid_synth_t* fs = synth.get();
  if (font == FLUID_FAILED)
    throw std::runtime_error("synth: soundfont " + soundfont + " cannot be loaded (" + fluid_reason() + ")");
  const std::pair<int, int> programs[] = {
      {kBassChannel, ins.bass_program}, {kChordChannel, ins.chord_program}, {kLeadChannel, ins.lead_program}};
  for (auto [ch, program] : programs)
    if (fluid_synth_program_select(fs, ch, font, 0, program) != FLUID_OK)
      throw std::runtime_error("synth: soundfont " + soundfont + " has no General MIDI program " +
                               std::to_string(program));
  if (fluid_synth_program_select(fs, kDrumChannel, font, 128, ins.drum_kit) != FLUID_OK &&
      fluid_synth_program_select(fs, kDrumChannel, font, 128, kStandardKit) != FLUID_OK)
    throw std::runtime_error("synth: soundfont " + soundfont + " has no drum kit (bank 128)");
  for (const ChannelMix& m : kMix) {
    fluid_synth_cc(fs, m.channel, 7, m.volume);
    fluid_synth_cc(fs, m.channel, 91, m.reverb);
    fluid_synth_cc(fs, m.channel, 93, m.chorus);
  }

  const long n = std::llround(plan.duration_s * sr);
  std::vector<float> left(n), right(n);
  long pos = 0;
  auto render_to = [&](long end) {
    end = std::min(end, n);
    if (end > pos) fluid_synth_write_float(fs, int(end - pos), left.data(), int(pos), 1, right.data(), int(pos), 1);
    pos = std::max(pos, end);
  };
  // A key struck again before its note-off restarts (fluidsynth releases the old voice);
  // it is released when the last of its overlapping notes ends.
  std::map<std::pair<int, int>, int> sounding;
  for (const Event& e : note_events(notes, sr)) {
    if (e.sample >= n) break;
    render_to(e.sample);
    int& count = sounding[{e.channel, e.key}];
    if (e.on) {
      ++count;
      fluid_synth_noteon(fs, e.channel, e.key, e.velocity);
    } else if (count > 0 && --count == 0) {
      fluid_synth_noteoff(fs, e.channel, e.key);
    }
  }
  render_to(n);

  // Master: mono, short fades at both ends, peak at -1 dBFS (no saturation: the soundfont's
  // instruments are already shaped).
  std::vector<double> mono(n);
  for (long i = 0; i < n; ++i) mono[i] = 0.5 * (double(left[i]) + right[i]);
  return master(mono, sr, 0.0);
}

}  // namespace dancenet::synth
