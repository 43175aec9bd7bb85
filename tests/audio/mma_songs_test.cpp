// The bar model on songs in many styles it was not built around: the main groove of each of
// the 3/4 and 4/4 styles of MMA's library (Debian's mma: rock, ballads, swing, latin, waltzes,
// marches, country, jazz), 16 bars each, rendered by tools/mma_songs.py with their bars from
// the MIDI files' own time signatures. A model fitted on one kind of music alone reads bars
// of another kind worse than hand weights did (docs/audio.md, "Bars and phrases"); this keeps
// the fit honest across styles.
#include "common/known_bars.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "dancenet/audio/bars.hpp"
#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/beats_file.hpp"
#include "dancenet/audio/features.hpp"

namespace dancenet::audio {
namespace {

TEST(MmaSongs, BarsOfGroovesInManyStyles) {
  const test::TempDir dir;
  const std::vector<KnownSong> known = test::render_known_songs("mma_songs.py", dir);
  ASSERT_GE(known.size(), 100u);

  std::vector<test::KnownBarsSong> songs;
  double shipped = 0, threes = 0;
  for (const KnownSong& song : known) {
    const nlohmann::json j = nlohmann::json::parse(std::ifstream(song.truth));  // its meter, besides the bars
    const KnownBars bars = read_known_bars(song.truth);
    const Analysis a = analyze_file(song.music);
    const std::vector<double> beats = track_beats(a).beats;
    shipped += beat_f_measure(bars.downbeats, track_bars(a, beats).downbeats);
    threes += j["meter"] == "3/4";
    songs.push_back(test::known_bars_song(a, bars.beats, beats, bars.downbeats));
  }
  const double n = double(songs.size());
  EXPECT_GE(threes, 10);  // both meters are tested
  // The shipped model was fitted on these songs among others: measured 0.814 on the tracked
  // beats (the hand weights before it: 0.713).
  std::printf("shipped bar model: downbeat F %.3f on the tracked beats of %zu songs\n", shipped / n, songs.size());
  EXPECT_GE(shipped / n, 0.77);
  // Each song left out of a fit on the others and the tests' 8 corpus songs: measured 0.869 on
  // the true beats and 0.777 on the tracked ones (hand weights: 0.791, 0.713).
  const test::LeftOut left_out = test::left_out_downbeat_f(songs, test::corpus_bar_examples(), "song");
  EXPECT_GE(left_out.on_truth, 0.84);
  EXPECT_GE(left_out.on_tracked, 0.73);
}

}  // namespace
}  // namespace dancenet::audio
