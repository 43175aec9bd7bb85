// The score of a synthetic song: its style's drum patterns (style_music.hpp) on a
// sixteenth-note grid, fills at section ends, a bass line, chord rhythms and a repeating lead
// motif, all humanised.
#include "dancenet/synth/music.hpp"

#include "style_music.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace dancenet::synth {
namespace {

float hit_velocity(char c) { return c == 'X' ? 1.0f : c == 'x' ? 0.75f : c == 'o' ? 0.4f : 0.0f; }

class Arranger {
 public:
  Arranger(const SongPlan& plan, SynthRng& rng)
      : plan_(plan), rng_(rng), music_(style_music(plan.style)), g_(music_.groove(plan.meter)),
        steps_(4 * plan.meter) {}

  std::vector<Note> run() {
    make_motif();
    for (int bar = 0; bar < plan_.bars(); ++bar) arrange_bar(bar);
    std::vector<Note> kept;
    for (const Note& n : notes_)
      if (n.time_s >= 0 && n.time_s < plan_.duration_s) kept.push_back(n);
    std::stable_sort(kept.begin(), kept.end(),
                     [](const Note& a, const Note& b) { return a.time_s < b.time_s; });
    return kept;
  }

 private:
  // Onset of a sixteenth step counted from the first beat, with swing on the off-beat eighth.
  double step_time(int step) const {
    const int beat = step / 4, sub = step % 4;
    const double T = plan_.beat_period(), s = plan_.swing;
    const double frac = sub == 0 ? 0 : sub == 1 ? s / 2 : sub == 2 ? s : s + (1 - s) / 2;
    return plan_.first_beat_s + (beat + frac) * T;
  }

  // Adds a humanised note; `jitter` < 0 takes the style's timing spread.
  void add(Voice v, int step, float velocity, float pitch = 0, double length = 0, double jitter = -1) {
    if (velocity <= 0) return;
    const double sigma = jitter >= 0 ? jitter : g_.time_jitter_s;
    const double dt = std::clamp(rng_.normal() * sigma, -2.5 * sigma, 2.5 * sigma);
    const float vel = std::clamp(velocity * float(1.0 + 0.08 * rng_.normal()), 0.05f, 1.0f);
    notes_.push_back({v, step_time(step) + dt, length, pitch, vel, step});
  }

  void pattern(Voice v, const std::string& p, int bar, float gain, double jitter = -1) {
    if (p.empty()) return;
    for (int s = 0; s < steps_; ++s) add(v, bar * steps_ + s, gain * hit_velocity(p[s % p.size()]), 0, 0, jitter);
  }

  void make_motif() {
    // A two-bar lead motif as scale steps above the chord root: a random walk over chord
    // tones and passing notes, repeated through every chorus so the melody has structure.
    int step = 4;
    for (int i = 0; i < 2 * steps_; ++i) {
      step = std::clamp(step + (rng_.below(5) - 2), 0, 9);
      motif_.push_back(step);
    }
  }

  void arrange_bar(int bar) {
    const Section& sec = plan_.section_of_bar(bar);
    const bool last_bar = bar == sec.first_bar + sec.bars - 1 && bar + 1 < plan_.bars();
    const bool first_bar = bar == sec.first_bar;
    const float drive = float(0.7 + 0.3 * sec.energy);
    const int bar0 = bar * steps_;
    const bool brk = sec.name == "break", intro = sec.name == "intro" || sec.name == "outro";

    // Drums. The kick stays tight on the grid (it carries the beat); a break keeps only
    // the downbeat kick, an intro or outro drops snare and claps.
    if (brk) {
      add(Voice::Kick, bar0, drive, 0, 0, 0.002);
    } else {
      pattern(Voice::Kick, g_.kick, bar, drive, 0.002);
    }
    const int fill_from = last_bar ? steps_ - (music_.fill_tom_sixteenths + 4) : steps_;
    if (!intro) {
      for (int s = 0; s < fill_from; ++s) {
        const int step = bar0 + s;
        if (!g_.snare.empty() && g_.snare[s] != '.') {
          add(Voice::Snare, step, drive * hit_velocity(g_.snare[s]));
          notes_.back().time_s += g_.snare_late_s;
        }
        if (!g_.clap.empty()) add(Voice::Clap, step, drive * hit_velocity(g_.clap[s]));
      }
    }
    const float hat_gain = drive * (sec.name == "chorus" ? 1.0f : 0.8f);
    pattern(Voice::HatClosed, g_.hat, bar, hat_gain);
    if (!intro) pattern(Voice::HatOpen, g_.open_hat, bar, hat_gain);
    pattern(Voice::Rim, g_.rim, bar, drive);
    if (!intro) {
      for (int s = 0; s < steps_; ++s)
        if (!g_.conga.empty() && g_.conga[s] != '.')
          add(Voice::Conga, bar0 + s, drive * hit_velocity(g_.conga[s]), float(60 + 4 * ((s * 7) % 3)));
    }
    pattern(Voice::Shaker, g_.shaker, bar, drive);
    if (first_bar && sec.name == "chorus") add(Voice::Crash, bar0, 0.9f);
    if (last_bar && !intro) {
      // Fill: the style's toms, then a beat of sixteenth snares, rising into the next section.
      for (int s = fill_from; s < steps_; ++s) {
        const float rise = 0.5f + 0.5f * float(s - fill_from) / float(steps_ - fill_from);
        if (s < steps_ - 4)
          add(Voice::Conga, bar0 + s, rise, float(50 - (s - fill_from)));
        else
          add(Voice::Snare, bar0 + s, rise * drive);
      }
    }

    // Pitched parts follow the bar's chord.
    const int degree = plan_.bar_chords[bar];
    const double T = plan_.beat_period();
    {  // the bass plays from the start (softer in the intro), so no stretch of the song is thin
      const float bass_gain = sec.name == "intro" ? 0.6f * drive : drive;
      for (int s = 0; s < steps_; ++s) {
        if (g_.bass[s] == '.') continue;
        int next = s + 1;
        while (next < steps_ && g_.bass[next] == '.') ++next;
        const bool fifth = (music_.bass_fifths == BassFifths::OddBars && bar % 2 == 1) ||
                           (music_.bass_fifths == BassFifths::OddBeats && (s / 4) % 2 == 1);
        const int pitch = scale_pitch(plan_, degree + (fifth ? 4 : 0));
        add(Voice::Bass, bar0 + s, bass_gain * hit_velocity(g_.bass[s]), float(pitch), 0.9 * (next - s) * T / 4);
      }
    }
    const int chord_steps[4] = {0, 2, 4, 6};
    const int voices = music_.chord_voices;
    auto chord = [&](int step, float vel, double length, int only_tone) {
      for (int v = 0; v < voices; ++v)
        if (only_tone < 0 || v == only_tone)
          add(Voice::Chord, step, vel, float(scale_pitch(plan_, degree + chord_steps[v]) + 12), length, 0.004);
    };
    if (g_.pad_chords) chord(bar0, 0.6f * drive, plan_.meter * T, -1);
    if (!intro) {
      int hit = 0;
      for (int s = 0; s < steps_; ++s) {
        if (g_.chords[s] == '.') continue;
        int next = s + 1;
        while (next < steps_ && g_.chords[next] == '.') ++next;
        chord(bar0 + s, drive * hit_velocity(g_.chords[s]), 0.85 * (next - s) * T / 4,
              g_.arpeggio ? hit++ % voices : -1);
      }
    }
    if (sec.name == "chorus" || (sec.name == "verse" && (bar - sec.first_bar) >= sec.bars / 2)) {
      const int half = (bar - sec.first_bar) % 2;
      for (int s = 0; s < steps_; ++s) {
        if (g_.lead[s] == '.') continue;
        int next = s + 1;
        while (next < steps_ && g_.lead[next] == '.') ++next;
        const int pitch = scale_pitch(plan_, degree + motif_[half * steps_ + s] + 14);
        add(Voice::Lead, bar0 + s, drive * hit_velocity(g_.lead[s]), float(pitch), 0.8 * (next - s) * T / 4);
      }
    }
  }

  const SongPlan& plan_;
  SynthRng& rng_;
  const StyleMusic& music_;
  const Groove& g_;
  const int steps_;
  std::vector<int> motif_;
  std::vector<Note> notes_;
};

}  // namespace

std::vector<Note> arrange_song(const SongPlan& plan, SynthRng& rng) { return Arranger(plan, rng).run(); }

}  // namespace dancenet::synth
