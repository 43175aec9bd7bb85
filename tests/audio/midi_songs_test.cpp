// The beat tracker on real compositions with exactly known beats: the 31 MIDI pieces of
// Debian's openttd-openmsx, rendered with a General MIDI soundfont by tools/midi_songs.py,
// their beats from each file's own tempo map. Unlike make_song's, these are arrangements
// people wrote (shuffles, stride piano, marches, 3/4 and 5/4), so they test the tempo octave
// and phase choices on music the tests were not built around. Figures are in docs/audio.md.
#include "dancenet/audio/beats.hpp"

#include "common/command.hpp"
#include "common/synth_corpus.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "dancenet/audio/bar_fit.hpp"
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

// The downbeats `model` finds among `beats`.
std::vector<double> downbeats_of(const BarModel& model, const BarCues& cues, const std::vector<double>& beats) {
  return grid_downbeats(beats, best_bar_grid(model, cues).grid);
}

// One piece's bars as the fit sees them.
struct Piece {
  std::vector<double> notated, tracked, downbeats;
  BarExample on_truth;
  BarCues on_tracked;
};

TEST(MidiSongs, BeatsOfRenderedCompositions) {
  const test::TempDir dir;
  const std::string cmd = "/usr/bin/python3 " DANCENET_SOURCE_DIR "/tools/midi_songs.py " + dir.path();
  const test::CommandResult rendered = test::run_command(cmd);
  ASSERT_EQ(rendered.status, 0) << cmd << " failed (run tools/setup): " << rendered;
  std::vector<std::filesystem::path> songs;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    if (e.path().extension() == ".json") songs.push_back(e.path());
  std::sort(songs.begin(), songs.end());
  ASSERT_GE(songs.size(), 30u);

  double sum_notated = 0, sum_any = 0, sum_down = 0;
  std::vector<Piece> pieces;
  for (const auto& meta : songs) {
    std::ifstream in(meta);
    const nlohmann::json j = nlohmann::json::parse(in);
    const auto truth = j["beats"].get<std::vector<double>>();
    std::filesystem::path wav = meta;
    const Analysis a = analyze_file(wav.replace_extension(".wav").string());
    const BeatTrack b = track_beats(a);
    const double notated = beat_f_measure(truth, b.beats);
    double any = notated;
    for (const auto& level : other_levels(truth)) any = std::max(any, beat_f_measure(level, b.beats));
    const double down = beat_f_measure(j["downbeats"].get<std::vector<double>>(), track_bars(a, b.beats).downbeats);
    sum_notated += notated, sum_any += any, sum_down += down;
    const auto downbeats = j["downbeats"].get<std::vector<double>>();
    pieces.push_back({truth, b.beats, downbeats, {bar_cues(a, truth), true_bar_grid(truth, downbeats, {3, 4})},
                      bar_cues(a, b.beats)});
    std::printf("%-26s %6.1f BPM  F %.3f  any level %.3f  downbeat F %.3f\n", meta.stem().c_str(), b.tempo_bpm,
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
  std::vector<BarExample> corpus;
  const test::SynthCorpus& synth = test::synth_corpus({8, 30, 11});
  const nlohmann::json index = nlohmann::json::parse(std::ifstream(synth.root + "/index.json"));
  for (const auto& item : index["items"]) {
    const nlohmann::json t = nlohmann::json::parse(std::ifstream(synth.root + "/" + item["beats"].get<std::string>()));
    const auto beats = t["beats"].get<std::vector<double>>();
    const Analysis a = analyze_file(synth.root + "/" + item["music"].get<std::string>());
    corpus.push_back({bar_cues(a, beats), true_bar_grid(beats, t["downbeats"].get<std::vector<double>>(), {3, 4})});
  }
  double left_out_truth = 0, left_out_tracked = 0;
  for (size_t i = 0; i < pieces.size(); ++i) {
    std::vector<BarExample> others = corpus;
    for (size_t k = 0; k < pieces.size(); ++k)
      if (k != i) others.push_back(pieces[k].on_truth);
    const BarModel model = fit_bar_model(others).model;
    const Piece& p = pieces[i];
    left_out_truth += beat_f_measure(p.downbeats, downbeats_of(model, p.on_truth.cues, p.notated));
    left_out_tracked += beat_f_measure(p.downbeats, downbeats_of(model, p.on_tracked, p.tracked));
  }
  std::printf("each piece left out of the bar model's fit: downbeat F %.3f, on the tracked beats %.3f\n",
              left_out_truth / n, left_out_tracked / n);
  EXPECT_GE(left_out_truth / n, 0.76);
  EXPECT_GE(left_out_tracked / n, 0.64);
}

}  // namespace
}  // namespace dancenet::audio
