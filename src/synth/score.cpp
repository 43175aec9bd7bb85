// Song plans: a synthetic song's tempo, meter, swing, key and mode drawn from its style's
// ranges (style_music.hpp), the beat grid, the section structure and the chord progression.
#include "dancenet/synth/score.hpp"

#include "style_music.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dancenet::synth {
namespace {

// Sections in order of a typical song; the plan cycles verse/chorus/break after the intro.
struct SectionKind { const char* name; int bars; double energy; };

}  // namespace

const Section& SongPlan::section_of_bar(int bar) const {
  for (const Section& s : sections)
    if (bar >= s.first_bar && bar < s.first_bar + s.bars) return s;
  return sections.back();
}

std::vector<double> SongPlan::downbeats() const {
  std::vector<double> out;
  for (size_t k = 0; k < beats.size(); k += meter) out.push_back(beats[k]);
  return out;
}

int scale_pitch(const SongPlan& plan, int step) {
  static const int major[7] = {0, 2, 4, 5, 7, 9, 11};
  static const int minor[7] = {0, 2, 3, 5, 7, 8, 10};
  const int octave = step >= 0 ? step / 7 : -((-step + 6) / 7);
  const int degree = step - 7 * octave;
  return plan.key_root + 12 * octave + (plan.minor ? minor : major)[degree];
}

SongPlan make_song_plan(Style style, double seconds, SynthRng& rng) {
  if (!(seconds >= 4.0) || seconds > 3600.0)
    throw std::runtime_error("synth: song length " + std::to_string(seconds) +
                             " s is outside 4..3600 s");
  const StyleMusic& music = style_music(style);
  SongPlan p;
  p.style = style;
  p.tempo_bpm = std::round(rng.uniform(music.bpm_lo, music.bpm_hi) * 10.0) / 10.0;
  p.meter = rng.chance(music.p_three) ? 3 : 4;
  p.swing = rng.uniform(music.swing_lo, music.swing_hi);
  p.first_beat_s = rng.uniform(0.1, 0.6);
  p.duration_s = seconds;
  p.key_root = 36 + rng.below(10);  // C2..A2
  p.minor = rng.chance(music.minor_likely ? 0.75 : 0.25);

  const double period = p.beat_period();
  for (double t = p.first_beat_s; t < seconds - 1e-9;) {
    p.beats.push_back(t);
    t = p.first_beat_s + p.beats.size() * period;
  }
  const int bars = (static_cast<int>(p.beats.size()) + p.meter - 1) / p.meter;

  // Structure: intro, then verse/chorus pairs with an occasional break, an outro at the end.
  // Short songs get 4-bar verses and choruses so they still change section a few times.
  const int len = bars < 40 ? 4 : 8;
  const SectionKind intro{"intro", rng.chance(0.5) ? 2 : 4, 0.3};
  const SectionKind verse{"verse", len, 0.6};
  const SectionKind chorus{"chorus", len, 1.0};
  const SectionKind brk{"break", len / 2, 0.4};
  std::vector<SectionKind> order{intro};
  for (int cycle = 0; order.size() < 64; ++cycle) {
    order.push_back(verse);
    order.push_back(chorus);
    if (cycle % 2 == 1 || rng.chance(0.3)) order.push_back(brk);
  }
  const int outro_bars = bars >= 16 ? 2 : 0;
  int bar = 0;
  for (const SectionKind& k : order) {
    if (bar >= bars - outro_bars) break;
    const int n = std::min(k.bars, bars - outro_bars - bar);
    p.sections.push_back({k.name, bar, n, k.energy});
    bar += n;
  }
  if (outro_bars > 0) p.sections.push_back({"outro", bar, outro_bars, 0.35});

  // Chords: the verse and chorus each cycle their own progression.
  const auto& progs = music.progressions;
  const int verse_prog = rng.below(static_cast<int>(progs.size()));
  const int chorus_prog = (verse_prog + 1 + rng.below(static_cast<int>(progs.size()) - 1)) % progs.size();
  for (int b = 0; b < bars; ++b) {
    const Section& s = p.section_of_bar(b);
    const auto& prog = progs[s.name == "chorus" ? chorus_prog : verse_prog];
    p.bar_chords.push_back(prog[(b - s.first_bar) % prog.size()]);
  }
  return p;
}

}  // namespace dancenet::synth
