// Songs whose bars are known, for the bar model's tests on rendered compositions
// (midi_songs_test, mma_songs_test): a song's cues on its true and its tracked beats, the
// tests' synthetic corpus as fit examples, and the downbeat F of each song left out of the fit.
#pragma once

#include "common/command.hpp"
#include "common/synth_corpus.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "dancenet/audio/bar_fit.hpp"
#include "dancenet/audio/bars.hpp"
#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/beats_file.hpp"
#include "dancenet/audio/features.hpp"

namespace dancenet::test {

// Runs `tools/SCRIPT DIR` (a renderer of songs with known beats, with its options: midi_songs.py,
// "midi_songs.py --set blupi", mma_songs.py) and returns the songs it wrote
// (audio::find_known_songs); none, with a test failure, if it fails.
inline std::vector<audio::KnownSong> render_known_songs(const std::string& script, const TempDir& dir) {
  const std::string cmd = "/usr/bin/python3 " DANCENET_SOURCE_DIR "/tools/" + script + " " + dir.path();
  const CommandResult rendered = run_command(cmd);
  if (rendered.status != 0) {
    ADD_FAILURE() << cmd << " failed (run tools/setup --tests): " << rendered;
    return {};
  }
  return audio::find_known_songs(dir.path());
}

struct KnownBarsSong {
  std::vector<double> beats, tracked, downbeats;
  audio::BarExample on_truth;  // its cues on the true beats, and the grid its downbeats lie on
  audio::BarCues on_tracked;
};

inline KnownBarsSong known_bars_song(const audio::Analysis& a, const std::vector<double>& beats,
                                     const std::vector<double>& tracked, const std::vector<double>& downbeats) {
  return {beats, tracked, downbeats, {audio::bar_cues(a, beats), audio::true_bar_grid(beats, downbeats, audio::BarFitOptions{}.meters)},
          audio::bar_cues(a, tracked)};
}

// The 8 songs of the tests' synthetic corpus (synth_corpus({8, 30, 11})) as fit examples.
inline std::vector<audio::BarExample> corpus_bar_examples() {
  std::vector<audio::BarExample> out;
  for (const audio::KnownSong& song : audio::find_known_songs(synth_corpus({8, 30, 11}).root)) {
    const audio::KnownBars known = audio::read_known_bars(song.truth);
    const audio::Analysis a = audio::analyze_file(song.music);
    out.push_back({audio::bar_cues(a, known.beats), audio::true_bar_grid(known.beats, known.downbeats, audio::BarFitOptions{}.meters)});
  }
  return out;
}

// Mean downbeat F of each song when the model is fitted on `also` and the other songs: on the
// true beats and on the tracked ones. Prints both, calling the songs `what`.
struct LeftOut {
  double on_truth = 0, on_tracked = 0;
};
inline LeftOut left_out_downbeat_f(const std::vector<KnownBarsSong>& songs, const std::vector<audio::BarExample>& also,
                                   const char* what) {
  LeftOut sum;
  for (size_t i = 0; i < songs.size(); ++i) {
    std::vector<audio::BarExample> others = also;
    for (size_t k = 0; k < songs.size(); ++k)
      if (k != i) others.push_back(songs[k].on_truth);
    const audio::BarModel model = audio::fit_bar_model(others).model;
    const KnownBarsSong& s = songs[i];
    sum.on_truth += audio::beat_f_measure(
        s.downbeats, audio::grid_downbeats(s.beats, audio::best_bar_grid(model, s.on_truth.cues).grid));
    sum.on_tracked += audio::beat_f_measure(
        s.downbeats, audio::grid_downbeats(s.tracked, audio::best_bar_grid(model, s.on_tracked).grid));
  }
  const LeftOut mean{sum.on_truth / double(songs.size()), sum.on_tracked / double(songs.size())};
  std::printf("each %s left out of the bar model's fit: downbeat F %.3f, on the tracked beats %.3f\n", what,
              mean.on_truth, mean.on_tracked);
  return mean;
}

}  // namespace dancenet::test
