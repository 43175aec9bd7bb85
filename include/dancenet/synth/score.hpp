// The plan of one synthetic song: tempo, meter, the exact beat grid, its sections (intro,
// verse, chorus, break, outro) and its harmony. Music and dance are both rendered from
// this plan, so the dance's key poses sit on the same beats the music plays.
//
// The beat grid is tempo-stable: beat k is at first_beat_s + k * 60 / tempo_bpm exactly.
// Humanisation (small timing and velocity deviations) is applied to the notes, not to the
// grid, so the written beat times are the ground truth a beat tracker should find.
#pragma once

#include "dancenet/synth/random.hpp"
#include "dancenet/synth/style.hpp"

#include <string>
#include <vector>

namespace dancenet::synth {

struct Section {
  std::string name;  // "intro", "verse", "chorus", "break" or "outro"
  int first_bar = 0;
  int bars = 0;
  double energy = 0;  // 0..1: how many instruments play and how big the dance moves are
};

struct SongPlan {
  Style style = Style::House;
  double tempo_bpm = 120;
  int meter = 4;               // beats per bar: 4 (4/4) or 3 (3/4)
  double swing = 0.5;          // position of the off-beat eighth within a beat: 0.5 straight
  double first_beat_s = 0;     // lead-in before the first beat
  double duration_s = 0;
  std::vector<double> beats;   // every beat time in [first_beat_s, duration_s), seconds
  std::vector<Section> sections;
  int key_root = 40;           // MIDI note of the tonic in the bass register
  bool minor = false;
  std::vector<int> bar_chords; // per bar: the chord's scale degree (0 = tonic)

  double beat_period() const { return 60.0 / tempo_bpm; }
  int bars() const { return static_cast<int>(bar_chords.size()); }
  // Beat index → its position in the bar (0 = downbeat) and the section it belongs to.
  int beat_in_bar(int beat) const { return beat % meter; }
  int bar_of_beat(int beat) const { return beat / meter; }
  const Section& section_of_bar(int bar) const;
  std::vector<double> downbeats() const;
};

// Draws a song plan of the given style lasting `seconds` (>= 4) from `rng`.
SongPlan make_song_plan(Style style, double seconds, SynthRng& rng);

// MIDI pitch of scale step `step` (0 = tonic, 7 = octave up) in the plan's key.
int scale_pitch(const SongPlan& plan, int step);

}  // namespace dancenet::synth
