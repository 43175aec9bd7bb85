// The beat tracker on real compositions with exactly known beats: the 31 MIDI pieces of
// Debian's openttd-openmsx, rendered with a General MIDI soundfont by tools/midi_songs.py,
// their beats from each file's own tempo map. Unlike make_song's, these are arrangements
// people wrote (shuffles, stride piano, marches, 3/4 and 5/4), so they test the tempo octave
// and phase choices on music the tests were not built around. Figures are in docs/audio.md.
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

TEST(MidiSongs, BeatsOfRenderedCompositions) {
  const test::TempDir dir;
  const std::vector<KnownSong> songs = test::render_known_songs("midi_songs.py", dir);
  ASSERT_GE(songs.size(), 30u);

  double sum_notated = 0, sum_any = 0, sum_down = 0;
  std::vector<test::KnownBarsSong> pieces;
  for (const KnownSong& song : songs) {
    const KnownBars known = read_known_bars(song.truth);
    const std::vector<double>& truth = known.beats;
    const Analysis a = analyze_file(song.music);
    const BeatTrack b = track_beats(a);
    const double notated = beat_f_measure(truth, b.beats);
    double any = notated;
    for (const auto& level : other_levels(truth)) any = std::max(any, beat_f_measure(level, b.beats));
    const double down = beat_f_measure(known.downbeats, track_bars(a, b.beats).downbeats);
    sum_notated += notated, sum_any += any, sum_down += down;
    pieces.push_back(test::known_bars_song(a, truth, b.beats, known.downbeats));
    std::printf("%-26s %6.1f BPM  F %.3f  any level %.3f  downbeat F %.3f\n", song.name.c_str(), b.tempo_bpm,
                notated, any, down);
  }
  const double n = double(songs.size());
  std::printf("mean F %.3f, any level %.3f, downbeat F %.3f over %zu pieces\n", sum_notated / n, sum_any / n,
              sum_down / n, songs.size());
  // Measured 0.854 and 0.897; before the swing check judged sections 0.837 and 0.882, before
  // the bass phase check 0.776 and 0.882, before the beat envelope weighed loudness 0.754 and
  // 0.857, before the tempo ceiling and the swing check 0.654 and 0.782.
  EXPECT_GE(sum_notated / n, 0.84);
  EXPECT_GE(sum_any / n, 0.88);
  // Downbeats with the shipped bar model, which was fitted on these pieces, MMA's grooves and
  // synthetic songs (bar_model.cpp): measured 0.632. The hand-weighted cues before it: 0.485.
  EXPECT_GE(sum_down / n, 0.61);

  // How the bar model does on pieces it has not seen: fitted on the 8 corpus songs and the
  // other pieces (the 5/4 and 6/4 ones lie on no grid of 3 or 4 and are skipped), each piece
  // in turn. Measured 0.795 on the notated beats and 0.671 on the tracked ones (the
  // hand-weighted cues: 0.640 and 0.485).
  const test::LeftOut left_out = test::left_out_downbeat_f(pieces, test::corpus_bar_examples(), "piece");
  EXPECT_GE(left_out.on_truth, 0.76);
  EXPECT_GE(left_out.on_tracked, 0.64);
}

}  // namespace
}  // namespace dancenet::audio
