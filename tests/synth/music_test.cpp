// Tests of the synthetic music: song plans (tempo, meter, beat grid, sections), the score
// (drums on the beat grid) and the rendered audio (its onsets fall on the written beats).
#include "dancenet/synth/dataset.hpp"
#include "dancenet/synth/music.hpp"

#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/features.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace dancenet::synth {
namespace {

SongPlan plan_for(Style style, uint64_t seed, double seconds = 30) {
  SynthRng rng(seed, 7);
  return make_song_plan(style, seconds, rng);
}

TEST(SynthPlan, TempoMeterAndBeatGridFollowTheStyle) {
  for (Style st : kAllStyles) {
    for (uint64_t seed = 1; seed <= 8; ++seed) {
      const SongPlan p = plan_for(st, seed);
      EXPECT_GE(p.tempo_bpm, 80.0) << style_name(st);
      EXPECT_LE(p.tempo_bpm, 160.0) << style_name(st);
      EXPECT_TRUE(p.meter == 3 || p.meter == 4);
      if (st == Style::Waltz) {
        EXPECT_EQ(p.meter, 3);
      } else if (st != Style::Ballad) {
        EXPECT_EQ(p.meter, 4);
      }
      ASSERT_GT(p.beats.size(), 10u);
      EXPECT_GT(p.beats.front(), 0.0);
      EXPECT_LT(p.beats.back(), p.duration_s);
      EXPECT_GT(p.beats.back() + p.beat_period(), p.duration_s - 1e-9);  // no beat missing at the end
      for (size_t k = 1; k < p.beats.size(); ++k) EXPECT_NEAR(p.beats[k] - p.beats[k - 1], p.beat_period(), 1e-9);
      // Sections tile the bars without gaps.
      int bar = 0;
      for (const Section& s : p.sections) {
        EXPECT_EQ(s.first_bar, bar);
        EXPECT_GT(s.bars, 0);
        bar += s.bars;
      }
      EXPECT_EQ(bar, p.bars());
      EXPECT_EQ(p.downbeats().size(), (p.beats.size() + p.meter - 1) / p.meter);
    }
  }
  EXPECT_LT(plan_for(Style::HipHop, 3).tempo_bpm, plan_for(Style::House, 3).tempo_bpm);
}

TEST(SynthPlan, ThirtySecondSongsHaveSeveralSections) {
  for (Style st : kAllStyles) {
    const SongPlan p = plan_for(st, 11);
    EXPECT_GE(p.sections.size(), 3u) << style_name(st);
    EXPECT_EQ(p.sections.front().name, "intro");
    EXPECT_TRUE(std::any_of(p.sections.begin(), p.sections.end(), [](const Section& s) { return s.name == "chorus"; }));
  }
}

TEST(SynthPlan, RejectsAbsurdLengths) {
  SynthRng rng(1);
  EXPECT_THROW(make_song_plan(Style::House, 1.0, rng), std::runtime_error);
  EXPECT_THROW(make_song_plan(Style::House, std::nan(""), rng), std::runtime_error);
  EXPECT_THROW(make_song_plan(Style::House, 1e9, rng), std::runtime_error);
  EXPECT_THROW(parse_style("polka"), std::runtime_error);
  for (Style st : kAllStyles) EXPECT_EQ(parse_style(style_name(st)), st);
}

TEST(SynthScore, KicksAndSnaresSitOnTheBeatGrid) {
  for (Style st : kAllStyles) {
    SynthRng rng(5, 1);
    const SongPlan p = make_song_plan(st, 30, rng);
    const std::vector<Note> notes = arrange_song(p, rng);
    const double T = p.beat_period();
    std::vector<bool> downbeat_kick(p.bars(), false);
    int drums = 0;
    for (const Note& n : notes) {
      ASSERT_GE(n.time_s, 0.0);
      ASSERT_LT(n.time_s, p.duration_s);
      if (n.voice != Voice::Kick && n.voice != Voice::Snare) continue;
      ++drums;
      // The nearest straight or swung sixteenth of the grid.
      const double rel = (n.time_s - p.first_beat_s) / T;
      const int beat = int(std::floor(rel + 0.25));
      const double frac[4] = {0.0, p.swing / 2, p.swing, p.swing + (1 - p.swing) / 2};
      double off = 1e9;
      for (int b : {beat - 1, beat, beat + 1})
        for (double f : frac) off = std::min(off, std::abs(n.time_s - (p.first_beat_s + (b + f) * T)));
      // Kicks are held tight (2 ms spread); snares may be laid back by up to ~30 ms.
      EXPECT_LT(off, n.voice == Voice::Kick ? 0.006 : 0.031) << style_name(st) << " at " << n.time_s;
      if (n.voice == Voice::Kick && n.grid_step % (4 * p.meter) == 0) downbeat_kick[n.grid_step / (4 * p.meter)] = true;
    }
    EXPECT_GT(drums, 2 * p.bars()) << style_name(st);
    // Every bar starts with a kick: the downbeats the beats file names are played.
    EXPECT_EQ(std::count(downbeat_kick.begin(), downbeat_kick.end(), false), 0) << style_name(st);
  }
}

// Onset strength of the rendered audio: positive change of log energy in 512-sample frames.
std::vector<double> onset_envelope(const std::vector<float>& x, int hop) {
  std::vector<double> e;
  for (size_t i = 0; i + hop <= x.size(); i += hop) {
    double s = 0;
    for (int k = 0; k < hop; ++k) s += double(x[i + k]) * x[i + k];
    e.push_back(std::log(1e-8 + s));
  }
  std::vector<double> o(e.size(), 0.0);
  for (size_t i = 1; i < e.size(); ++i) o[i] = std::max(0.0, e[i] - e[i - 1]);
  return o;
}

TEST(SynthRender, AudioOnsetsFallOnTheWrittenBeats) {
  const int sr = 22050, hop = 256;
  for (Style st : kAllStyles) {
    SynthRng rng(9, 2);
    const SongPlan p = make_song_plan(st, 20, rng);
    const std::vector<float> audio = render_song(p, arrange_song(p, rng), sr, 99);
    ASSERT_EQ(audio.size(), size_t(20 * sr));
    float peak = 0;
    for (float v : audio) {
      ASSERT_TRUE(std::isfinite(v));
      peak = std::max(peak, std::abs(v));
    }
    EXPECT_NEAR(peak, 0.89f, 0.01f);
    const std::vector<double> o = onset_envelope(audio, hop);
    // Mean onset strength in the frames at the beats against the mean over all frames.
    double at_beats = 0, all = std::accumulate(o.begin(), o.end(), 0.0) / o.size();
    for (double b : p.beats) {
      const int f = int(b * sr / hop);
      double best = 0;
      for (int d = -1; d <= 2; ++d)
        if (f + d >= 0 && f + d < int(o.size())) best = std::max(best, o[f + d]);
      at_beats += best;
    }
    at_beats /= p.beats.size();
    EXPECT_GT(at_beats, 4.0 * all) << style_name(st) << ": onsets at beats " << at_beats << " vs mean " << all;
    // Music all the way through: no silent second after the first beat.
    for (size_t s = size_t(p.first_beat_s * sr); s + sr <= audio.size() - sr / 2; s += sr / 2) {
      double e = 0;
      for (int k = 0; k < sr; ++k) e += double(audio[s + k]) * audio[s + k];
      EXPECT_GT(std::sqrt(e / sr), 0.01) << style_name(st) << " silent at " << double(s) / sr << " s";
    }
  }
}

TEST(SynthRender, IsAPureFunctionOfItsArguments) {
  SynthRng a(3, 4), b(3, 4);
  const SongPlan pa = make_song_plan(Style::Latin, 8, a), pb = make_song_plan(Style::Latin, 8, b);
  const auto na = arrange_song(pa, a), nb = arrange_song(pb, b);
  EXPECT_EQ(render_song(pa, na, 22050, 5), render_song(pb, nb, 22050, 5));
  EXPECT_NE(render_song(pa, na, 22050, 5), render_song(pa, na, 22050, 6));  // drum noise differs
  EXPECT_EQ(render_song(pa, na, 44100, 5).size(), size_t(8 * 44100));
  EXPECT_THROW(render_song(pa, na, 100, 5), std::runtime_error);
}

TEST(SynthRender, TheProjectsBeatTrackerFindsTheWrittenBeats) {
  // The songs must look like music to the audio pipeline: its tracker (Ellis DP on the
  // onset envelope) should find the tempo and the beats written beside each song.
  SynthOptions o;
  o.seconds = 30;
  o.seed = 2;
  double f_sum = 0;
  int exact_tempo = 0;
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    const SynthSong s = make_synth_song(o, i);
    const audio::Analysis a = audio::analyze(s.audio);
    const audio::BeatTrack bt = audio::track_beats(a);
    const double f = audio::beat_f_measure(s.plan.beats, bt.beats);
    const double ratio = bt.tempo_bpm / s.plan.tempo_bpm;
    std::printf("  %-8s %5.1f BPM %d/4: tracked %5.1f BPM, beat F %.2f\n", style_name(s.plan.style),
                s.plan.tempo_bpm, s.plan.meter, bt.tempo_bpm, f);
    exact_tempo += std::abs(ratio - 1) < 0.03;
    // Octave errors (half or double tempo) are the tracker's usual ones; anything else is not music-like.
    EXPECT_TRUE(std::abs(ratio - 1) < 0.03 || std::abs(ratio - 2) < 0.06 || std::abs(ratio - 0.5) < 0.015)
        << style_name(s.plan.style) << " tracked at " << bt.tempo_bpm << " BPM, true " << s.plan.tempo_bpm;
    f_sum += f;
  }
  std::printf("  mean beat F-measure %.3f, tempo exact in %d/%d songs\n", f_sum / n, exact_tempo, n);
  EXPECT_GT(f_sum / n, 0.75);
  EXPECT_GE(exact_tempo, 9);
}

}  // namespace
}  // namespace dancenet::synth
