// The beat tracker on synthetic songs with known beats (drums, bass, chords) across
// tempi, metres, leading silence, noise, swing and a hall's reverberation, scored with the
// beat F-measure; the F-measure itself; and beatless inputs.
#include "dancenet/audio/beats.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <random>
#include <utility>

#include "common/synth_corpus.hpp"
#include "dancenet/audio/features.hpp"
#include "dancenet/synth/dataset.hpp"
#include "dancenet/synth/groove_song.hpp"

namespace dancenet::audio {
namespace {

using synth::Groove;
using synth::SongSpec;

TEST(BeatFMeasure, MatchesTheDefinition) {
  std::vector<double> ref;
  for (int i = 0; i < 40; ++i) ref.push_back(i * 0.5);
  EXPECT_DOUBLE_EQ(beat_f_measure(ref, ref), 1.0);
  // Shifted by 60 ms: still inside ±70 ms; by 80 ms: outside.
  std::vector<double> near = ref, far = ref;
  for (double& t : near) t += 0.06;
  for (double& t : far) t += 0.08;
  EXPECT_DOUBLE_EQ(beat_f_measure(ref, near), 1.0);
  EXPECT_DOUBLE_EQ(beat_f_measure(ref, far), 0.0);
  // Double tempo: every reference found (R = 1), half the estimates right (P = 1/2).
  std::vector<double> dbl;
  for (int i = 0; i < 80; ++i) dbl.push_back(i * 0.25);
  EXPECT_NEAR(beat_f_measure(ref, dbl), 2 * 0.5 * 1.0 / 1.5, 0.02);
  // Beats before 5 s are ignored, one estimate can match only one reference.
  EXPECT_DOUBLE_EQ(beat_f_measure({1.0, 2.0, 6.0}, {6.01}), 1.0);
  EXPECT_NEAR(beat_f_measure({6.0, 6.1}, {6.05}), 2 * 1.0 * 0.5 / 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(beat_f_measure(ref, {}), 0.0);
}

struct Case {
  double bpm;
  int bar;
  double silence;
  double noise_db;
  double swing;
  const char* label;
};

// Renders the song, tracks its beats and scores them against the true ones.
double score(const SongSpec& s, double* tempo = nullptr) {
  synth::GrooveSong song = synth::make_song(s);
  BeatTrack b = track_beats(analyze(song.samples));
  if (tempo) *tempo = b.tempo_bpm;
  return beat_f_measure(song.beats, b.beats);
}

double track(const Case& c, double* tempo = nullptr) {
  return score({.bpm = c.bpm, .beats_per_bar = c.bar, .seconds = 20, .leading_silence = c.silence,
                .swing = c.swing, .noise_db = c.noise_db,
                .seed = uint64_t(c.bpm * 10 + c.bar + c.silence * 100 + c.swing * 1000)},
               tempo);
}

// The table of docs/audio.md: every case must reach F ≥ 0.95.
TEST(BeatTracker, SyntheticSongsAcrossTempiMetresAndConditions) {
  const double none = -INFINITY;
  std::vector<Case> cases;
  for (double bpm : {60, 70, 80, 90, 100, 110, 120, 130, 140, 150, 160, 170, 180, 190, 200})
    cases.push_back({bpm, 4, 0, none, 0.5, "4/4"});
  for (double bpm : {60, 80, 100, 120, 140, 160, 180, 200}) cases.push_back({bpm, 3, 0, none, 0.5, "3/4"});
  for (double bpm : {65, 95, 125, 175}) cases.push_back({bpm, 4, 5.0, none, 0.5, "4/4, 5 s silence first"});
  for (double bpm : {75, 115, 155, 200}) cases.push_back({bpm, 4, 0, -20, 0.5, "4/4, noise -20 dBFS"});
  for (double bpm : {70, 105, 135, 165, 195}) cases.push_back({bpm, 4, 0, none, 0.667, "4/4, swing 2:1"});
  for (double bpm : {90, 150}) cases.push_back({bpm, 3, 0, none, 0.6, "3/4, swing 0.6"});
  for (double bpm : {60, 120, 180}) cases.push_back({bpm, 4, 2.0, -20, 0.6, "4/4, silence+noise+swing"});
  for (const Case& c : cases) {
    double tempo = 0;
    double f = track(c, &tempo);
    std::printf("  %-28s %5.0f BPM  F %.3f  tempo %.1f\n", c.label, c.bpm, f, tempo);
    EXPECT_GE(f, 0.95) << c.label << " at " << c.bpm << " BPM (tracked at " << tempo << ")";
  }
}

// Straight songs in a hall (RT60 0.8 s, the tail as loud as the sound): every beat's onset is
// smeared for a tenth of a second, which reaches the frames the swing check reads a third of
// the way on. With its floor at a tenth of the beats' accent (BeatOptions::swing_floor, now
// 0.3) it took that for a swung note on 5 of these 28 songs and moved every beat a third late
// (F 0–0.6; docs/audio.md).
TEST(BeatTracker, AHallsReverberationIsNotTakenForSwing) {
  for (int bar : {4, 3})
    for (double bpm = 140; bpm <= 200; bpm += 10)
      for (uint64_t take : {2, 3}) {
        const synth::SongSpec spec{.bpm = bpm, .beats_per_bar = bar, .seconds = 20, .reverb_seconds = 0.8,
                                   .seed = take * 1000 + uint64_t(bpm)};
        double tempo = 0;
        EXPECT_GE(score(spec, &tempo), 0.95) << bar << "/4 at " << bpm << " BPM, take " << take << " (tracked at " << tempo << ")";
      }
}

TEST(BeatTracker, NoHalfOrDoubleTempoAt70And170) {
  for (double bpm : {70.0, 170.0})
    for (int bar : {4, 3}) {
      double tempo = 0;
      double f = track({bpm, bar, 0, -INFINITY, 0.5, ""}, &tempo);
      EXPECT_NEAR(tempo, bpm, 0.03 * bpm) << bar;
      EXPECT_GE(f, 0.95) << bpm << " " << bar;
    }
}

// The tempo octave check in both directions, over several renderings (seeds) of each song:
// fast backbeat music first tracked at half tempo is tracked again at full tempo, and
// music near 100 BPM, whose halfway points carry only hi-hats, is not doubled.
TEST(BeatTracker, FastMusicIsNotTrackedAtHalfTempoAndSlowMusicIsNotDoubled) {
  for (double bpm : {95.0, 100.0, 180.0, 190.0, 200.0})
    for (uint64_t seed = 1; seed <= 4; ++seed) {
      double tempo = 0;
      const double f = score({.bpm = bpm, .seconds = 20, .seed = 5000 + seed}, &tempo);
      EXPECT_NEAR(tempo, bpm, 0.03 * bpm) << "seed " << seed;
      EXPECT_GE(f, 0.95) << bpm << " BPM, seed " << seed;
    }
}

// A live band drifts: tempo ramps of up to ±10 % over 30 s (the DP's tightness lets each
// beat interval follow the music; only the starting period is global).
TEST(BeatTracker, FollowsATempoThatDrifts) {
  for (double from : {90.0, 120.0, 150.0})
    for (double ratio : {0.9, 0.94, 1.06, 1.1}) {
      const double f = score({.bpm = from, .end_bpm = from * ratio, .seconds = 30, .seed = uint64_t(from * ratio)});
      EXPECT_GE(f, 0.95) << from << " -> " << from * ratio << " BPM";
    }
}

// Grooves other than the backbeat (docs/audio.md has the full table, with the misses).
TEST(BeatTracker, FourOnTheFloorAndDrivingEighthsAtDanceTempi) {
  for (Groove g : {Groove::kFourOnFloor, Groove::kDrivingEighths})
    for (double bpm : {120.0, 128.0, 140.0, 160.0, 175.0}) {
      const double f = score({.bpm = bpm, .groove = g, .seconds = 20, .seed = uint64_t(bpm)});
      EXPECT_GE(f, 0.95) << int(g) << " at " << bpm << " BPM";
    }
}

TEST(BeatTracker, SlowDrivingEighthsAreNotDoubled) {
  // At 60-100 BPM the bass on every eighth makes the eighth notes the envelope's clearest
  // pulse, with nothing between them: tracked there (F 0.65-0.67, double tempo) until the
  // empty-between check (BeatOptions::between_ratio) halved it.
  // One rendering of eight, 100 BPM seed 100, is tracked at double tempo (F 0.67) since the
  // beat envelope weighs loudness (BeatOptions::loudness_weight): its loud eighth-note bass
  // makes the eighths the estimated tempo and a smeared onset reads as something between
  // them. The trade is stated in docs/audio.md; the test holds the other seven.
  int at_the_beat = 0;
  for (double bpm : {70.0, 80.0, 90.0, 100.0})
    for (uint64_t seed : {100, 101}) {
      const synth::GrooveSong song = synth::make_song({.bpm = bpm, .groove = Groove::kDrivingEighths, .seconds = 20, .seed = seed});
      const BeatTrack b = track_beats(analyze(song.samples));
      const double f = beat_f_measure(song.beats, b.beats);
      std::printf("  %3.0f BPM seed %d: tempo %.1f F %.3f\n", bpm, int(seed), b.tempo_bpm, f);
      at_the_beat += std::abs(b.tempo_bpm - bpm) <= 0.03 * bpm && f >= 0.95;
    }
  EXPECT_GE(at_the_beat, 7);
}

// Four on the floor below dance tempi: the kick on every beat, the bass on every off-beat
// and a snare on 2 and 4. In dB the off-beat bass and hi-hats rise as much as the kick, and
// the DP took the off-beats or the eighths in 4 of these 16 renderings (F 0-0.68); weighing
// loudness (BeatOptions::loudness_weight) keeps it on the kick.
TEST(BeatTracker, SlowFourOnTheFloorKeepsItsKick) {
  for (double bpm : {70.0, 80.0, 90.0, 100.0})
    for (uint64_t seed : {100, 101, 102, 103}) {
      const synth::GrooveSong song = synth::make_song({.bpm = bpm, .groove = Groove::kFourOnFloor, .seconds = 20, .seed = seed});
      const BeatTrack b = track_beats(analyze(song.samples));
      EXPECT_NEAR(b.tempo_bpm, bpm, 0.03 * bpm) << bpm << " BPM, seed " << seed;
      EXPECT_GE(beat_f_measure(song.beats, b.beats), 0.95) << bpm << " BPM, seed " << seed;
    }
}

// An oom-pah: a low bass note (a root and its fifth, 55 and 82 Hz) on every beat and a louder
// chord (three tones of 262–392 Hz with four harmonics each) halfway between. The chord's
// onset is the stronger one in every band but the lowest, so the DP follows the chords.
synth::GrooveSong oom_pah(double bpm, double seconds) {
  synth::GrooveSong song;
  song.samples.assign(size_t(seconds * kSampleRate), 0.0f);
  const double beat = 60.0 / bpm, two_pi = 2 * std::acos(-1.0);
  auto note = [&](double start, double length, const std::vector<double>& hz, double level, double decay) {
    const size_t from = size_t(start * kSampleRate), to = std::min(song.samples.size(), size_t((start + length) * kSampleRate));
    for (size_t k = from; k < to; ++k) {
      const double t = double(k - from) / kSampleRate;
      double v = 0;
      for (double f : hz)
        for (int h = 1; h <= 4; ++h) v += std::sin(two_pi * f * h * t) / h;
      song.samples[k] += float(level * std::exp(-t / decay) * std::min(1.0, t / 0.005) * v);
    }
  };
  for (int i = 0; (i + 1) * beat < seconds; ++i) {
    song.beats.push_back(i * beat);
    note(i * beat, 0.45 * beat, {i % 2 ? 82.4 : 55.0}, 0.12, 0.3);
    note((i + 0.5) * beat, 0.45 * beat, {261.6, 329.6, 392.0}, 0.08, 0.15);
  }
  return song;
}

// Bass marks the beat (BeatOptions::bass_phase_ratio): where the DP sits on off-beat chords
// (an oom-pah) or snares (dembow), the loudness rise of the lowest bands halfway between its
// beats moves them there. Four on the floor's off-beat bass sits under its on-beat kicks and
// stays (SlowFourOnTheFloorKeepsItsKick and the dance-tempo grooves above).
TEST(BeatTracker, TheBassMarksTheBeat) {
  BeatOptions off;
  off.bass_phase_ratio = 0;
  for (double bpm : {90.0, 120.0, 150.0}) {
    const synth::GrooveSong song = oom_pah(bpm, 20);
    const Analysis a = analyze(song.samples);
    EXPECT_LE(beat_f_measure(song.beats, track_beats(a, off).beats), 0.2) << bpm << " BPM: the case is no longer hard";
    const BeatTrack b = track_beats(a);
    EXPECT_NEAR(b.tempo_bpm, bpm, 0.03 * bpm) << bpm << " BPM";
    EXPECT_GE(beat_f_measure(song.beats, b.beats), 0.95) << bpm << " BPM";
  }
  // make_song's dembow renderings that the DP had tracked on the off-beat snares (F 0).
  for (auto [bpm, seed] : {std::pair{110.0, 101}, {120.0, 101}, {130.0, 101}, {120.0, 150}}) {
    const synth::GrooveSong song = synth::make_song({.bpm = bpm, .groove = Groove::kDembow, .seconds = 20, .seed = uint64_t(seed)});
    const Analysis a = analyze(song.samples);
    EXPECT_LE(beat_f_measure(song.beats, track_beats(a, off).beats), 0.2) << "dembow " << bpm << " BPM, seed " << seed
                                                                           << ": the case is no longer hard";
    EXPECT_GE(beat_f_measure(song.beats, track_beats(a).beats), 0.95) << "dembow " << bpm << " BPM, seed " << seed;
  }
}

// A ballad's soft backbeat under its eighth notes: every other beat is weak, which alone reads
// as a tracked subdivision, but the notes between the beats say the weak ones are beats too.
// These two corpus songs (`dancenet synth --seed 23 --instruments mixed`, 4/4 at 95 and 88
// BPM, General MIDI with a brush kit) were halved to 48 and 44 BPM before the subdivision
// check looked between the beats.
TEST(BeatTracker, ABalladsSoftBackbeatIsNotHalved) {
  BeatOptions blind;  // the subdivision check as it was, not looking between the beats
  blind.subdivision_between_ratio = INFINITY;
  for (int index : {11, 41}) {
    const synth::SynthSong song = synth::make_synth_song({.songs = 48, .seconds = 30, .seed = 23}, index);
    ASSERT_EQ(song.plan.style, synth::Style::Ballad) << index;
    const Analysis a = analyze(song.audio);
    EXPECT_NEAR(track_beats(a, blind).tempo_bpm, song.plan.tempo_bpm / 2, 0.03 * song.plan.tempo_bpm)
        << song.id << ": the case is no longer hard";
    const BeatTrack b = track_beats(a);
    EXPECT_NEAR(b.tempo_bpm, song.plan.tempo_bpm, 0.03 * song.plan.tempo_bpm) << song.id;
    EXPECT_GE(beat_f_measure(song.plan.beats, b.beats), 0.95) << song.id;
  }
}

TEST(BeatTracker, BeatsFollowTheMusicAfterLeadingSilence) {
  synth::GrooveSong song = synth::make_song({.bpm = 128, .seconds = 20, .leading_silence = 7.3});
  BeatTrack b = track_beats(analyze(song.samples));
  ASSERT_FALSE(b.beats.empty());
  EXPECT_NEAR(b.beats.front(), 7.3, 0.07);  // nothing is placed in the silence
  EXPECT_NEAR(b.beats.back(), song.beats.back(), 0.6);
  EXPECT_NEAR(b.tempo_bpm, 128, 2);
  for (size_t i = 0; i < b.beats.size(); ++i) EXPECT_LE(std::abs(b.beats[i] - frame_time(b.frames[i])), 0.5 / kFrameRate);
}

// The last beats of a song are kept: the DP backtracks from its best score near the end and
// the trim weighs the end beats as fully as the others (librosa's rules lost the last one to
// three beats of 12 of 24 corpus songs; docs/audio.md, "The last beat"). The corpus songs
// end mid-bar, on written beats up to the last instant; beats in the last 0.1 s, where the
// onset envelope is cut short, are not asked for.
TEST(BeatTracker, TheSongsLastBeatIsKept) {
  const test::SynthCorpus& corpus = test::synth_corpus({8, 30, 11});
  const nlohmann::json index = nlohmann::json::parse(std::ifstream(corpus.root + "/index.json"));
  int kept = 0;
  for (const auto& item : index["items"]) {
    const auto truth = nlohmann::json::parse(std::ifstream(corpus.root + "/" + item["beats"].get<std::string>()))["beats"]
                           .get<std::vector<double>>();
    const Analysis a = analyze_file(corpus.root + "/" + item["music"].get<std::string>());
    double last = 0;
    for (double t : truth)
      if (t <= a.duration() - 0.1) last = t;
    const BeatTrack b = track_beats(a);
    ASSERT_FALSE(b.beats.empty()) << item["id"];
    std::printf("  %s: last written beat %.2f s, tracked %.2f s\n", item["id"].get<std::string>().c_str(), last, b.beats.back());
    kept += std::abs(b.beats.back() - last) <= 0.07;
  }
  EXPECT_GE(kept, 7);
}

TEST(BeatTracker, SilenceNoiseAndSustainedTonesHaveNoBeats) {
  EXPECT_TRUE(track_beats(analyze(std::vector<float>(10 * kSampleRate, 0.0f))).beats.empty());
  EXPECT_TRUE(track_beats(std::vector<float>{}).beats.empty());
  std::mt19937 rng(11);
  std::normal_distribution<float> n(0.0f, 0.2f);
  std::vector<float> noise(20 * kSampleRate);
  for (float& v : noise) v = n(rng);
  BeatTrack b = track_beats(analyze(noise));
  EXPECT_TRUE(b.beats.empty()) << b.beats.size() << " beats at " << b.tempo_bpm;
  EXPECT_EQ(b.tempo_bpm, 0.0);
  std::vector<float> chord(20 * kSampleRate);
  for (size_t i = 0; i < chord.size(); ++i)
    for (double f : {261.6, 329.6, 392.0}) chord[i] += float(0.2 * std::sin(2 * M_PI * f * i / kSampleRate));
  Analysis held = analyze(chord);
  EXPECT_TRUE(track_beats(held).beats.empty());
  // A sound effect of half a second (funnyboat's blub.ogg, two bubbles): the beat envelopes
  // its analysis gives, loudness mixed in, to one decimal. Its DP path is one beat, which has
  // no interval and so no tempo: no beats (it was one beat at 129.5 BPM).
  const std::vector<float> blub_onset = {0.0f, 0.0f, 8.8f, 2.5f, 0.4f, 0.5f, 0.4f, 10.1f, 11.0f, 7.9f, 2.3f, 0.9f,
                                         0.3f, 0.3f, 1.7f, 5.8f, 6.4f, 7.9f, 1.7f, 0.8f, 0.4f, 0.0f, 4.4f, 0.7f};
  const std::vector<float> blub_accent = {0.0f, 0.0f, 11.8f, 3.4f, 0.5f, 0.8f, 0.6f, 13.3f, 13.6f, 10.6f, 3.2f, 1.3f,
                                          0.5f, 0.5f, 2.7f, 8.7f, 9.2f, 10.9f, 2.5f, 1.1f, 0.6f, 0.1f, 7.0f, 1.1f};
  const BeatTrack one = track_beats(blub_onset, {}, blub_accent);
  EXPECT_TRUE(one.beats.empty()) << one.beats.size() << " beats at " << one.tempo_bpm;
  EXPECT_EQ(one.tempo_bpm, 0.0);
}

TEST(BeatTracker, TempoEstimateOfAPlainPulse) {
  // An onset envelope with one impulse every 21 frames (≈ 123 BPM).
  std::vector<float> onset(1500, 0.0f);
  for (size_t t = 10; t < onset.size(); t += 21) onset[t] = 1.0f;
  TempoEstimate e = estimate_tempo(onset);
  EXPECT_NEAR(e.bpm, 60.0 * kFrameRate / 21, 1.0);
  EXPECT_GT(e.clarity, 0.5);
}

// An onset envelope of `seconds` with a note at each of `times`: a peak of the given
// height (in the envelope's dB units, ×5) decaying over four frames, as a struck note's.
std::vector<float> pulses(const std::vector<std::pair<double, float>>& times, double seconds) {
  std::vector<float> env(size_t(seconds * kFrameRate), 0.0f);
  for (auto [t, height] : times)
    for (int k = 0; k < 4; ++k) {
      const long f = std::lround(t * kFrameRate) + k;
      if (f >= 0 && f < long(env.size())) env[f] = std::max(env[f], 5.0f * height * (1.0f - 0.25f * k));
    }
  return env;
}

TEST(BeatTracker, ShuffleWithALouderSwungNoteKeepsTheBeat) {
  // Triplet swing at 150 and 180 BPM: the beat, and the swung note two thirds later. Where the
  // swung note is the louder one (2.75 times the beat's) the DP locks onto it, and the swing
  // check must move the beats back; where the beat is louder, the beats must stay. (At 120
  // BPM the DP locks onto the swung note only when the beat is under 0.3 of it, which the
  // check now takes for the tracked note's smear and leaves: BeatOptions::swing_floor.)
  BeatOptions unchecked;
  unchecked.swing_ratio = 1e9;
  for (double bpm : {150.0, 180.0})
    for (float beat_height : {0.4f, 1.0f}) {
      const double beat = 60 / bpm;
      std::vector<std::pair<double, float>> notes;
      std::vector<double> truth;
      for (int k = 0; k < int(30 / beat); ++k) {
        truth.push_back(k * beat);
        notes.push_back({k * beat, beat_height});
        notes.push_back({(k + 2.0 / 3.0) * beat, 1.5f - beat_height});
      }
      const std::vector<float> env = pulses(notes, 30.0);
      if (beat_height < 0.5f) EXPECT_LE(beat_f_measure(truth, track_beats(env, unchecked, env).beats), 0.1) << "the DP is on the swung note";
      BeatTrack b = track_beats(env, {}, env);
      EXPECT_NEAR(b.tempo_bpm, bpm, 3.0) << beat_height;
      EXPECT_GE(beat_f_measure(truth, b.beats), 0.95) << bpm << " BPM, beat height " << beat_height;
    }
}

// The same shuffle at 150 BPM for 120 s, its swung note the louder one only in the middle 80 s: the DP
// slides onto the swung notes there and back. The swing check judges sections of about 64
// beats each (BeatOptions::swing_window) and moves the middle ones alone; judged as one
// song they do not reach the ratio and nothing moves. The sections do not know where the
// music changes: the beats of a section that straddles the change stay as tracked.
TEST(BeatTracker, ASwungMiddleSectionIsMovedBackOnTheBeat) {
  std::vector<std::pair<double, float>> notes;
  std::vector<double> truth;
  const double beat = 0.4;  // 150 BPM
  for (int k = 0; k < 300; ++k) {
    const bool middle = k >= 50 && k < 250;
    truth.push_back(k * beat);
    notes.push_back({k * beat, middle ? 0.4f : 1.0f});
    notes.push_back({(k + 2.0 / 3.0) * beat, middle ? 1.1f : 0.5f});
  }
  const std::vector<float> env = pulses(notes, 300 * beat);
  BeatOptions whole;
  whole.swing_window = 1000;
  EXPECT_LE(beat_f_measure(truth, track_beats(env, whole, env).beats), 0.6) << "the case is no longer hard";
  const BeatTrack b = track_beats(env, {}, env);
  EXPECT_NEAR(b.tempo_bpm, 150.0, 3.0);
  EXPECT_GE(beat_f_measure(truth, b.beats), 0.9);
}

// A shuffle swung throughout whose swung note is the louder (the DP sits on it), with a ghost
// note a third of the way into each beat; for one 30 s stretch the ghost note is louder, and
// that stretch's own swing ratio (beat / ghost, 1.7) falls short of the song's bar (2.5). The
// song as a whole passes, so the stretch needs only √2.5 and moves back with the rest.
TEST(BeatTracker, ASectionJustUnderTheSwingBarMovesWithItsSong) {
  std::vector<std::pair<double, float>> notes;
  std::vector<double> truth;
  for (int k = 0; k < 300; ++k) {
    truth.push_back(k * 0.5);
    notes.push_back({k * 0.5, 0.5f});
    notes.push_back({k * 0.5 + 1.0 / 6.0, k >= 120 && k < 180 ? 0.3f : 0.1f});
    notes.push_back({k * 0.5 + 1.0 / 3.0, 1.3f});
  }
  const std::vector<float> env = pulses(notes, 150.0);
  const BeatTrack b = track_beats(env, {}, env);
  EXPECT_NEAR(b.tempo_bpm, 120.0, 3.0);
  EXPECT_GE(beat_f_measure(truth, b.beats), 0.95);
}

// A straight song at 120 BPM, 240 beats, whose off-beat notes are the louder ones for beats
// [from, to) (a section whose chords or snares fall between the beats): its onset envelope
// and true beats. The DP slides half a beat onto the off-beats there and back after.
struct SlidSong {
  std::vector<float> onset;
  std::vector<double> truth;
};
SlidSong slid_song(int from, int to) {
  std::vector<std::pair<double, float>> notes;
  SlidSong s;
  for (int k = 0; k < 240; ++k) {
    const bool louder_off = k >= from && k < to;
    s.truth.push_back(k * 0.5);
    notes.push_back({k * 0.5, louder_off ? 0.6f : 1.0f});
    notes.push_back({k * 0.5 + 0.25, louder_off ? 1.4f : 0.5f});
  }
  s.onset = pulses(notes, 120.0);
  return s;
}

// A bass envelope for slid_song: a note on every beat, or (off_beats) between the beats, or both.
std::vector<float> bass_line(bool on_beats, bool off_beats) {
  std::vector<std::pair<double, float>> notes;
  for (int k = 0; k < 240; ++k) {
    if (on_beats) notes.push_back({k * 0.5, 1.0f});
    if (off_beats) notes.push_back({k * 0.5 + 0.25, 1.0f});
  }
  return pulses(notes, 120.0);
}

// Beats found on the true ones: the tempo, F ≥ 0.97 and every interval within 50 ms.
void expect_on_the_beats(const SlidSong& s, const BeatTrack& b) {
  EXPECT_NEAR(b.tempo_bpm, 120.0, 3.0);
  EXPECT_GE(beat_f_measure(s.truth, b.beats), 0.97);
  for (size_t i = 1; i < b.beats.size(); ++i) EXPECT_NEAR(b.beats[i] - b.beats[i - 1], 0.5, 0.05) << "beat " << i;
}

// The off-beats louder for 40 s in the middle: the one-phase check (BeatOptions::phase_grid)
// moves the section, the third of the song on the other side, back onto the beats.
TEST(BeatTracker, ASectionTrackedOnTheOffBeatsRejoinsTheSongsPhase) {
  const SlidSong s = slid_song(100, 180);
  BeatOptions off;
  off.phase_grid = 0;
  EXPECT_LE(beat_f_measure(s.truth, track_beats(s.onset, off, s.onset).beats), 0.8) << "the DP no longer slides";
  expect_on_the_beats(s, track_beats(s.onset, {}, s.onset));
}

// The off-beats louder for 140 of the 240 beats, so the DP spends most of the song on the
// wrong side: the beats' majority alone moves the rest there too. A bass note on every beat
// (the bass envelope) says which side is the song's; a bass as loud on the off-beats tells
// nothing. Where under a quarter of the beats slid (50 of 240) the majority decides whatever
// the bass plays.
TEST(BeatTracker, TheBassSaysWhichPhaseASongThatSlidBelongsTo) {
  const SlidSong most = slid_song(60, 200);
  const BeatTrack majority = track_beats(most.onset, {}, most.onset);
  EXPECT_LE(beat_f_measure(most.truth, majority.beats), 0.2) << "the majority is no longer off the beat";
  const BeatTrack told = track_beats(most.onset, {}, most.onset, bass_line(true, false));
  expect_on_the_beats(most, told);
  EXPECT_EQ(track_beats(most.onset, {}, most.onset, bass_line(true, true)).beats, majority.beats);
  // The majority's guess at a split of some 95 beats to 140 is unsure (BeatTrack::confidence);
  // what the bass told is not.
  std::printf("  confidence: majority %.3f, told by the bass %.3f\n", majority.confidence, told.confidence);
  EXPECT_LT(majority.confidence, kLowBeatConfidence);
  EXPECT_GE(told.confidence, 0.9);

  const SlidSong some = slid_song(100, 150);
  expect_on_the_beats(some, track_beats(some.onset, {}, some.onset, bass_line(false, true)));
}

// 300 s of a steady 120 BPM pulse, then a closing ritardando: 24 beats, each interval 3 %
// longer than the one before (to half the tempo). Its beats drift off the song's grid a beat or
// two at a time; the one-phase check, which moves only runs of phase_min_beats at the song's
// period, leaves every one of them where the DP put them.
TEST(BeatTracker, AClosingRitardandoIsNotPutBackOnTheGrid) {
  std::vector<std::pair<double, float>> notes;
  std::vector<double> truth;
  double t = 0, interval = 0.5;
  for (int k = 0; k < 624; ++k) {
    truth.push_back(t);
    notes.push_back({t, 1.0f});
    notes.push_back({t + interval / 2, 0.4f});
    if (k >= 600) interval *= 1.03;
    t += interval;
  }
  const std::vector<float> env = pulses(notes, t + 1.0);
  BeatOptions off;
  off.phase_grid = 0;
  const BeatTrack b = track_beats(env, {}, env);
  EXPECT_EQ(b.beats, track_beats(env, off, env).beats);
  EXPECT_GE(beat_f_measure(truth, b.beats, 0.07, truth[600]), 0.9);
  EXPECT_GE(beat_f_measure(truth, b.beats), 0.98);
}

TEST(BeatTracker, NoBeatFasterThanTheTempoCeiling) {
  // Even pulses at 240 BPM (straight eighths of 120 BPM): reported at 120, every other pulse.
  std::vector<std::pair<double, float>> notes;
  for (int k = 0; k < 120; ++k) notes.push_back({k * 0.25, 1.0f});
  const std::vector<float> env = pulses(notes, 30.0);
  BeatTrack b = track_beats(env, {}, env);
  EXPECT_NEAR(b.tempo_bpm, 120.0, 3.0);
  EXPECT_LE(b.tempo_bpm, BeatOptions{}.tempo.max_bpm);
  for (size_t i = 1; i < b.beats.size(); ++i) EXPECT_NEAR(b.beats[i] - b.beats[i - 1], 0.5, 0.03);
}

// A user's tempo (BeatOptions::bpm): the DP runs at it even where the tracker would choose
// another octave, and the result is reported as certain.
TEST(BeatTracker, AGivenTempoIsFollowed) {
  const synth::GrooveSong song = synth::make_song({.bpm = 100, .seconds = 20, .seed = 3});
  const Analysis a = analyze(song.samples);
  BeatOptions opt;
  opt.bpm = 100;
  const BeatTrack at = track_beats(a, opt);
  EXPECT_GE(beat_f_measure(song.beats, at.beats), 0.95);
  EXPECT_EQ(at.tempo_bpm, 100);
  EXPECT_EQ(at.confidence, 1.0);
  opt.bpm = 200;  // the eighth notes, as a user may ask for
  const BeatTrack twice = track_beats(a, opt);
  EXPECT_EQ(twice.tempo_bpm, 200);
  EXPECT_NEAR(double(twice.beats.size()), 2.0 * double(at.beats.size()), 4.0);
  EXPECT_TRUE(track_beats(analyze(std::vector<float>(10 * kSampleRate, 0.0f)), opt).beats.empty());
  // Outside 30..400 BPM the DP's work would grow without bound (or its range be empty).
  for (double bad : {5.0, 29.9, 400.1, 1e5, -1.0, std::nan("")}) {
    opt.bpm = bad;
    EXPECT_THROW(track_beats(a, opt), std::invalid_argument) << bad;
  }
}

// Confidence: high on a clean groove, low when noise as loud as the music blurs the pulse
// (measured: F 0.92 at 0 dB, 0 at +6 dB), 0 with no beats.
TEST(BeatTracker, ConfidenceSaysHowClearThePulseIs) {
  const BeatTrack clean = track_beats(analyze(synth::make_song({.bpm = 120, .seconds = 20, .seed = 4}).samples));
  EXPECT_GE(clean.confidence, 0.9);
  EXPECT_LE(clean.confidence, 1.0);
  for (double noise_db : {0.0, 6.0}) {
    const BeatTrack noisy =
        track_beats(analyze(synth::make_song({.bpm = 120, .seconds = 20, .noise_db = noise_db, .seed = 4}).samples));
    EXPECT_LT(noisy.confidence, kLowBeatConfidence) << noise_db << " dB";
  }
  EXPECT_EQ(track_beats(analyze(std::vector<float>(10 * kSampleRate, 0.0f))).confidence, 0.0);
}

}  // namespace
}  // namespace dancenet::audio
