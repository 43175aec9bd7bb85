// The beat tracker and the bars on real compositions with exactly known beats: the 31 MIDI
// pieces of Debian's openttd-openmsx and the 10 of planetblupi-music-midi, rendered with a
// General MIDI soundfont by tools/midi_songs.py, their beats from each file's own tempo map.
// Unlike make_song's, these are arrangements people wrote (shuffles, stride piano, marches,
// 3/4 and 5/4, a game's band tunes), so they test the tempo octave and phase choices on music
// the tests were not built around. Figures are in docs/audio.md.
#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/beats_file.hpp"

#include "common/known_bars.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "dancenet/audio/bars.hpp"
#include "dancenet/audio/features.hpp"

namespace dancenet::audio {
namespace {

// The other metrical levels a tapper might choose: twice the tempo, half of it (either
// phase), and the off-beats.
std::vector<std::vector<double>> other_levels(const std::vector<double>& beats) {
  std::vector<double> twice, half0, half1, off;
  for (size_t i = 0; i < beats.size(); ++i) {
    (i % 2 ? half1 : half0).push_back(beats[i]);
    twice.push_back(beats[i]);
    if (i + 1 < beats.size()) {
      const double mid = 0.5 * (beats[i] + beats[i + 1]);
      twice.push_back(mid);
      off.push_back(mid);
    }
  }
  return {twice, half0, half1, off};
}

// Mean beat F of the tracked beats at the notated level and at the best other level, and
// the shipped bar model's downbeat F on the tracked and on the notated beats, over the pieces
// a renderer (tools/midi_songs.py with its options) writes; each piece's figures printed.
struct Scores {
  size_t pieces = 0;
  double notated = 0, any = 0, down = 0, down_on_truth = 0;
  std::vector<test::KnownBarsSong> bars;  // each piece's cues, for the fits left out
};
Scores score_rendered(const std::string& renderer, const test::TempDir& dir) {
  Scores s;
  for (const KnownSong& song : test::render_known_songs(renderer, dir)) {
    const KnownBars known = read_known_bars(song.truth);
    const std::vector<double>& truth = known.beats;
    const Analysis a = analyze_file(song.music);
    const BeatTrack b = track_beats(a);
    const double notated = beat_f_measure(truth, b.beats);
    double any = notated;
    for (const auto& level : other_levels(truth)) any = std::max(any, beat_f_measure(level, b.beats));
    const double down = beat_f_measure(known.downbeats, track_bars(a, b.beats).downbeats);
    const double down_on_truth = beat_f_measure(known.downbeats, track_bars(a, truth).downbeats);
    s.notated += notated, s.any += any, s.down += down, s.down_on_truth += down_on_truth, ++s.pieces;
    s.bars.push_back(test::known_bars_song(a, truth, b.beats, known.downbeats));
    std::printf("%-26s %6.1f BPM  F %.3f  any level %.3f  downbeat F %.3f (notated beats %.3f)\n", song.name.c_str(),
                b.tempo_bpm, notated, any, down, down_on_truth);
  }
  if (s.pieces > 0) {
    const double n = double(s.pieces);
    s.notated /= n, s.any /= n, s.down /= n, s.down_on_truth /= n;
    std::printf("mean F %.3f, any level %.3f, downbeat F %.3f (notated beats %.3f) over %zu pieces\n", s.notated,
                s.any, s.down, s.down_on_truth, s.pieces);
  }
  return s;
}

TEST(MidiSongs, BeatsOfRenderedCompositions) {
  const test::TempDir dir;
  const Scores s = score_rendered("midi_songs.py", dir);
  ASSERT_GE(s.pieces, 30u);
  // Measured 0.889 and 0.920; before the one-phase check read 0.7 and asked the bass 0.867 and
  // 0.909, before the one-phase check 0.854 and 0.897, before the swing check judged sections
  // 0.837 and 0.882, before the bass phase check 0.776 and 0.882, before the beat envelope
  // weighed loudness 0.754 and 0.857, before the tempo ceiling and the swing check 0.654 and
  // 0.782.
  EXPECT_GE(s.notated, 0.87);
  EXPECT_GE(s.any, 0.91);
  // Downbeats with the shipped bar model, which was fitted on these pieces, MMA's grooves and
  // synthetic songs (bar_model.cpp): measured 0.666 (0.670 before the one-phase check read 0.7:
  // coconut_run2's beats went from 0.32 to 1.00 and its downbeats from 0.13 to 0, the model
  // being torn between its beats 1 and 2; 0.632 before the one-phase check). The hand-weighted
  // cues before it: 0.485.
  EXPECT_GE(s.down, 0.65);

  // How the bar model does on pieces it has not seen: fitted on the 8 corpus songs and the
  // other pieces (the 5/4 and 6/4 ones lie on no grid of 3 or 4 and are skipped), each piece
  // in turn. Measured 0.795 on the notated beats and 0.711 on the tracked ones (0.683 before
  // the one-phase check read 0.7, 0.671 before the check; the hand-weighted cues: 0.640 and
  // 0.485).
  const test::LeftOut left_out = test::left_out_downbeat_f(s.bars, test::corpus_bar_examples(), "piece");
  EXPECT_GE(left_out.on_truth, 0.76);
  EXPECT_GE(left_out.on_tracked, 0.69);
}

// Another game's pieces (planetblupi-music-midi), first measured after the shipped bar model
// and every tracker check but the one-phase check were made: what the tracker and the bars do
// on compositions they were not built around. Figures and what fails in docs/audio.md.
TEST(MidiSongs, BeatsAndBarsOfAnotherGamesPieces) {
  const test::TempDir dir;
  const Scores s = score_rendered("midi_songs.py --set blupi", dir);
  ASSERT_EQ(s.pieces, 10u);
  // Measured 0.677 and 0.901 (aubio: 0.232 at the notated level); 0.666 and 0.889 before the
  // one-phase check read 0.7. Before the one-phase check 0.603 and 0.771: the tracker slid onto
  // the off-beat for sections of six pieces, and the check puts three of them back and most of
  // a fourth. It still sits on the off-beat in two (one of them the check moved the wrong way),
  // doubles one piece and takes another at 4:3.
  EXPECT_GE(s.notated, 0.66);
  EXPECT_GE(s.any, 0.89);
  // On the notated beats the shipped bar model finds every piece's bars (measured 1.000); on the
  // tracked ones it follows the beats (0.583; 0.564 before the one-phase check read 0.7, 0.431
  // before the check).
  EXPECT_GE(s.down_on_truth, 0.95);
  EXPECT_GE(s.down, 0.57);
}

}  // namespace
}  // namespace dancenet::audio
