// Tests of the General MIDI renderer and the per-style instrument draw: the score played by
// fluidsynth from Debian's soundfont must be deterministic, loud, have its kicks where the
// score puts them, keep the written beats trackable, and sound different with different
// instruments; broken soundfonts must give a one-line error naming the file.
#include "dancenet/synth/gm_render.hpp"
#include "dancenet/synth/instruments.hpp"

#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/features.hpp"

#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <thread>

namespace dancenet::synth {
namespace {

constexpr int kRate = 22050;  // the audio analysis' rate

struct Song {
  SongPlan plan;
  std::vector<Note> notes;
  Instruments instruments;
};

Song make_song(Style style, double seconds, uint64_t seed) {
  SynthRng rng(seed, 1), pick(seed, 2);
  Song s;
  s.plan = make_song_plan(style, seconds, rng);
  s.notes = arrange_song(s.plan, rng);
  s.instruments = draw_instruments(style, pick, InstrumentMix::GeneralMidi);
  return s;
}

std::vector<float> render(const Song& s, const Instruments& ins) {
  return render_song_gm(s.plan, s.notes, kRate, ins, default_soundfont());
}
std::vector<float> render(const Song& s) { return render(s, s.instruments); }

TEST(GmInstruments, DrawsFromTheStylesPaletteAndMixesOneInFiveOscillators) {
  for (Style st : kAllStyles) {
    const InstrumentPalette& p = instrument_palette(st);
    SynthRng rng(4, 0);
    int oscillators = 0;
    const int n = 1000;
    for (int i = 0; i < n; ++i) {
      const Instruments ins = draw_instruments(st, rng, InstrumentMix::Mixed);
      if (ins.kind == InstrumentKind::Oscillators) {
        ++oscillators;
        EXPECT_EQ(ins, Instruments{});
        continue;
      }
      auto in = [](const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); };
      EXPECT_TRUE(in(p.bass, ins.bass_program)) << style_name(st) << " bass " << ins.bass_program;
      EXPECT_TRUE(in(p.chords, ins.chord_program)) << style_name(st) << " chords " << ins.chord_program;
      EXPECT_TRUE(in(p.lead, ins.lead_program)) << style_name(st) << " lead " << ins.lead_program;
      EXPECT_TRUE(in(p.kits, ins.drum_kit)) << style_name(st) << " kit " << ins.drum_kit;
    }
    EXPECT_NEAR(double(oscillators) / n, 0.2, 0.04) << style_name(st);
  }
  // "gm" never, "oscillators" always and without drawing (so old datasets stay the same).
  SynthRng a(9), b(9);
  EXPECT_EQ(draw_instruments(Style::House, a, InstrumentMix::Oscillators).kind, InstrumentKind::Oscillators);
  EXPECT_EQ(a.next(), b.next());
  for (int i = 0; i < 50; ++i)
    EXPECT_EQ(draw_instruments(Style::Ballad, a, InstrumentMix::GeneralMidi).kind, InstrumentKind::GeneralMidi);
  // Every house pad of the palette comes up.
  SynthRng c(1);
  std::vector<int> pads;
  for (int i = 0; i < 200; ++i) pads.push_back(draw_instruments(Style::House, c, InstrumentMix::GeneralMidi).chord_program);
  for (int pad = 88; pad <= 95; ++pad) EXPECT_NE(std::count(pads.begin(), pads.end(), pad), 0) << pad;
}

TEST(GmInstruments, NamesAndJson) {
  for (InstrumentMix m : {InstrumentMix::GeneralMidi, InstrumentMix::Oscillators, InstrumentMix::Mixed})
    EXPECT_EQ(parse_instrument_mix(instrument_mix_name(m)), m);
  EXPECT_THROW(parse_instrument_mix("kazoo"), std::runtime_error);
  EXPECT_EQ(instruments_json(Instruments{}).dump(), R"({"kind":"oscillators"})");
  const Instruments gm{InstrumentKind::GeneralMidi, 38, 89, 81, kTr808Kit};
  EXPECT_EQ(instruments_json(gm).dump(),
            R"({"bass_program":38,"chord_program":89,"drum_kit":25,"kind":"gm","lead_program":81})");
  EXPECT_TRUE(std::filesystem::is_regular_file(default_soundfont()));
}

TEST(GmRender, IsBitIdenticalAcrossCallsAndThreads) {
  const Song s = make_song(Style::Latin, 8, 3);
  const std::vector<float> first = render(s);
  ASSERT_EQ(first.size(), size_t(8 * kRate));
  EXPECT_EQ(render(s), first);
  std::vector<float> in_threads[2];
  std::thread t0([&] { in_threads[0] = render(s); }), t1([&] { in_threads[1] = render(s); });
  t0.join();
  t1.join();
  EXPECT_EQ(in_threads[0], first);
  EXPECT_EQ(in_threads[1], first);
}

TEST(GmRender, AKitTheSoundfontLacksFallsBackToTheStandardKit) {
  Song s = make_song(Style::PopRock, 4, 2);
  s.instruments.drum_kit = kStandardKit;
  const std::vector<float> standard = render(s);
  s.instruments.drum_kit = 1;  // not a kit of TimGM6mb (nor of General MIDI)
  EXPECT_EQ(render(s), standard);
  s.instruments.drum_kit = kPowerKit;
  EXPECT_NE(render(s), standard);
}

// One 20 s song per style, rendered once for the tests below.
class GmSongs : public ::testing::Test {
 protected:
  struct Rendered {
    Song song;
    std::vector<float> audio;
    audio::Analysis analysis;
  };
  static void SetUpTestSuite() {
    for (Style st : kAllStyles) {
      Rendered r{make_song(st, 20, 21), {}, {}};
      r.audio = render(r.song);
      r.analysis = audio::analyze(r.audio);
      songs_.push_back(std::move(r));
    }
  }
  static void TearDownTestSuite() { songs_.clear(); }
  static std::vector<Rendered> songs_;
};
std::vector<GmSongs::Rendered> GmSongs::songs_;

TEST_F(GmSongs, AreLoudAllTheWayAndPeakAtMinusOneDbfs) {
  for (const Rendered& r : songs_) {
    const char* name = style_name(r.song.plan.style);
    ASSERT_EQ(r.audio.size(), size_t(20 * kRate)) << name;
    float peak = 0;
    for (float v : r.audio) {
      ASSERT_TRUE(std::isfinite(v));
      peak = std::max(peak, std::abs(v));
    }
    EXPECT_NEAR(peak, 0.89f, 1e-4f) << name;
    for (size_t s = size_t(r.song.plan.first_beat_s * kRate); s + kRate <= r.audio.size() - kRate / 2; s += kRate / 2) {
      double e = 0;
      for (int k = 0; k < kRate; ++k) e += double(r.audio[s + k]) * r.audio[s + k];
      EXPECT_GT(std::sqrt(e / kRate), 0.01) << name << " silent at " << double(s) / kRate << " s";
    }
  }
}

TEST_F(GmSongs, EveryKickHasAnOnsetAtItsTime) {
  // Onset strength (audio::analyze's envelope) at each kick's frame against its mean over
  // the song: no kick may be lost in the mix, and on average they stand well out.
  for (const Rendered& r : songs_) {
    const std::vector<float>& o = r.analysis.onset;
    const double mean = std::accumulate(o.begin(), o.end(), 0.0) / o.size();
    double sum = 0, weakest = 1e9;
    int kicks = 0;
    for (const Note& n : r.song.notes) {
      if (n.voice != Voice::Kick || n.time_s > r.song.plan.duration_s - 0.6) continue;  // not in the fade-out
      const int f = int(std::lround(n.time_s * kRate / audio::kHop));
      float best = 0;
      for (int d = -1; d <= 1; ++d)
        if (f + d >= 0 && f + d < int(o.size())) best = std::max(best, o[f + d]);
      ++kicks;
      sum += best / mean;
      weakest = std::min(weakest, best / mean);
    }
    std::printf("  %-8s %3d kicks: onset %.1f x the mean on average, the weakest %.1f x\n",
                style_name(r.song.plan.style), kicks, sum / kicks, weakest);
    EXPECT_GT(kicks, 10);
    EXPECT_GT(sum / kicks, 3.0) << style_name(r.song.plan.style);
    EXPECT_GT(weakest, 2.0) << style_name(r.song.plan.style);
  }
}

TEST_F(GmSongs, TheBeatTrackerFindsTheWrittenBeats) {
  for (const Rendered& r : songs_) {
    const audio::BeatTrack bt = audio::track_beats(r.analysis);
    const double f = audio::beat_f_measure(r.song.plan.beats, bt.beats);
    std::printf("  %-8s %5.1f BPM %d/4 (bass %d, chords %d, lead %d, kit %d): tracked %5.1f BPM, beat F %.3f\n",
                style_name(r.song.plan.style), r.song.plan.tempo_bpm, r.song.plan.meter, r.song.instruments.bass_program,
                r.song.instruments.chord_program, r.song.instruments.lead_program, r.song.instruments.drum_kit,
                bt.tempo_bpm, f);
    EXPECT_GE(f, 0.8) << style_name(r.song.plan.style);
  }
}

// Mean of frame-feature columns [first, first + count) over the song.
std::vector<double> mean_columns(const audio::Analysis& a, int first, int count) {
  std::vector<double> m(count, 0.0);
  for (int t = 0; t < a.num_frames(); ++t)
    for (int c = 0; c < count; ++c) m[c] += a.frames(t, first + c) / a.num_frames();
  return m;
}
double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i) d += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(d);
}

TEST(GmRender, OtherInstrumentsGiveAnotherSpectrum) {
  // The same score and kit with the house palette's synth bass, pad and saw lead, then with
  // an acoustic bass, a piano and a flute: the timbre (mean MFCC 1..12) must move clearly.
  const Song s = make_song(Style::House, 10, 5);
  const Instruments synths{InstrumentKind::GeneralMidi, 38, 90, 81, kStandardKit};
  const Instruments acoustic{InstrumentKind::GeneralMidi, 32, 0, 73, kStandardKit};
  const audio::Analysis a = audio::analyze(render(s, synths)), b = audio::analyze(render(s, acoustic));
  const double mfcc = distance(mean_columns(a, 1, 12), mean_columns(b, 1, 12));
  std::printf("  mean MFCC 1..12 distance between the two instrument sets: %.2f\n", mfcc);
  EXPECT_GT(mfcc, 5.0);
}

TEST(GmRender, BrokenSoundfontsGiveAOneLineErrorNamingTheFile) {
  const Song s = make_song(Style::Waltz, 4, 1);
  const test::TempDir dir;
  const std::string missing = dir.file("missing.sf2"), junk = dir.file("junk.sf2"), cut = dir.file("cut.sf2"),
                    hollow = dir.file("hollow.sf2");
  std::ofstream(junk, std::ios::binary) << std::string(4096, 'x');
  // A well-formed RIFF header over zeros: only fluidsynth's own parser can reject it.
  std::ofstream(hollow, std::ios::binary) << std::string("RIFF\xfc\x0f\0\0sfbk", 12) << std::string(4088, '\0');
  {
    std::ifstream in(default_soundfont(), std::ios::binary);
    std::string head(200000, '\0');
    in.read(head.data(), head.size());
    std::ofstream(cut, std::ios::binary) << head;
  }
  for (const std::string& path : {missing, junk, cut, hollow})
    EXPECT_TRUE(test::throws_one_clear_line([&] { render_song_gm(s.plan, s.notes, kRate, s.instruments, path); }, path));
  Instruments bad = s.instruments;
  bad.lead_program = 128;
  EXPECT_THROW(render(s, bad), std::runtime_error);
  EXPECT_THROW(render(s, Instruments{}), std::runtime_error);  // oscillators are render_song's
  EXPECT_THROW(render_song_gm(s.plan, s.notes, 4000, s.instruments, default_soundfont()), std::runtime_error);
}

// The figures of docs/synth.md ("Real instruments"): beat F of 48 songs (8 per style, 20 s,
// seeds 301..308, none of them used to tune the mix) with both renderers: the tracker finds
// the written beats of General MIDI songs as well as of the oscillator songs (measured: 4 of
// 48 below F 0.8 with either).
TEST(GmRender, BeatSweepAgainstTheOscillators) {
  double overall[2] = {0, 0};
  int below_of[2] = {0, 0};
  for (const bool gm : {true, false}) {
    double mean[kStyleCount] = {};
    int below = 0;
    for (uint64_t seed = 301; seed <= 308; ++seed)
      for (int i = 0; i < kStyleCount; ++i) {
        const Song s = make_song(kAllStyles[i], 20, seed);
        const audio::Analysis a = audio::analyze(gm ? render(s) : render_song(s.plan, s.notes, kRate, seed));
        const double f = audio::beat_f_measure(s.plan.beats, audio::track_beats(a).beats);
        mean[i] += f / 8;
        below += f < 0.8;
      }
    std::printf("  %-11s", gm ? "GM" : "oscillators");
    for (int i = 0; i < kStyleCount; ++i) std::printf(" %s %.2f", style_name(kAllStyles[i]), mean[i]);
    std::printf("; F < 0.8 in %d of 48\n", below);
    for (int i = 0; i < kStyleCount; ++i) overall[gm] += mean[i] / kStyleCount;
    below_of[gm] = below;
  }
  EXPECT_LE(below_of[1], 6);
  EXPECT_GT(overall[1], 0.85);
  EXPECT_GT(overall[1], overall[0] - 0.05);  // no worse than the oscillators
}

}  // namespace
}  // namespace dancenet::synth
