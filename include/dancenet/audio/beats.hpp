// Tempo estimation and beat tracking on an onset envelope (after Ellis 2007, "Beat Tracking by
// Dynamic Programming", with a second-order programme that lets the tempo change gradually),
// and the beat F-measure used to score trackers.
//
// Frames are the analysis frames of features.hpp (≈ 43.07 per second); times are seconds.
#pragma once

#include <string>
#include <vector>

#include "dancenet/audio/features.hpp"

namespace dancenet::audio {

struct TempoOptions {
  double prior_bpm = 120.0;    // centre of the log-normal tempo prior
  double prior_octaves = 1.0;  // its standard deviation, in octaves
  // The fastest beat reported: above ~205 BPM dancers (and annotators) step at half time, and
  // what the envelope shows that fast is a subdivision (swung or straight eighths).
  double min_bpm = 30.0, max_bpm = 205.0;
  double window_s = 8.0;       // local autocorrelation window (librosa's ac_size)
};

struct TempoEstimate {
  double bpm = 0;      // 0 when the envelope shows no periodicity
  double clarity = 0;  // how far the autocorrelation at the period (or 2 or 3 periods) stands
                       // above its median over the allowed lags, 0..1
};

// Tempo of an onset envelope: the mean over 8 s windows (1 s apart, Hann weighted, mean
// removed) of the normalised local autocorrelation, weighted by the log-normal prior; the
// period is chosen by Ellis's duple/triple rule (a lag also scores half (duple) or a third
// (triple) of the weighted autocorrelation at twice / three times itself), refined to a
// fraction of a frame.
TempoEstimate estimate_tempo(const std::vector<float>& onset, const TempoOptions& opt = {});

inline constexpr double kMinGivenBpm = 30, kMaxGivenBpm = 400;  // BeatOptions::bpm's range

struct BeatOptions {
  TempoOptions tempo;
  // A known tempo (BPM, kMinGivenBpm..kMaxGivenBpm, e.g. a user's `--tempo`; 0: estimate it):
  // the DP runs at it, and neither the tempo estimate nor the octave and swing checks
  // second-guess it (the bass phase check still may move the beats: a tempo fixes no phase);
  // only silence gives no beats. Outside the range track_beats throws
  // std::invalid_argument (the DP's work grows with the square of the period).
  double bpm = 0;
  // Follow tempo changes inside the song (tempogram.hpp's local_period): the DP's period
  // changes where the tempogram shows a lasting change; a steady song is tracked as without.
  bool local_tempo = true;
  // Move every beat by the song's attack latency (attacks.hpp), so beats land where the notes
  // start rather than where the onset envelope peaks. Needs Analysis::block_energy (the
  // track_beats(Analysis) form).
  bool align_attacks = true;
  // The DP's two penalties on a beat interval d (beats.cpp): −tightness·log(d/P)² against the
  // local period P (Ellis's α, 100 in librosa, where it is the only one), and
  // −continuity·log(d/e)² against the previous interval e, so the tempo may change gradually
  // (a ritardando) but a beat does not jump.
  double tightness = 10.0;
  double continuity = 200.0;
  // The track_beats(Analysis) form tracks, and judges the octave on, each dB envelope
  // (Analysis::onset, Analysis::accent) plus this weight times its magnitude twin
  // (features.hpp's onset_strength with OnsetScale::kMagnitude) scaled to the same RMS. A dB
  // rise counts a hi-hat or a snare's noise out of silence as much as a kick; the magnitude
  // rise follows what is loud, so the DP stays on the kick and bass where hats and snares
  // alone pull it onto the off-beats (slow four on the floor, dembow at 100 BPM, MIDI pieces'
  // phase slides).
  // 0: dB only. Measured against 0 in docs/audio.md ("Loudness in the beat envelope").
  double loudness_weight = 0.75;
  bool trim = true;          // drop weak beats at the start and end
  double min_clarity = 0.08; // below this periodicity the signal is reported as beatless
  double min_onset_p90 = 0.4; // dB: an onset envelope whose 90th percentile is lower is beatless
  // Every other tracked beat weaker than this fraction of the others (mean peak of the
  // accent envelope) means a subdivision was tracked: the strong beats are kept at half
  // the tempo.
  double subdivision_ratio = 0.35;
  // ... unless the onset envelope between the tracked beats (as for between_ratio below)
  // reaches this fraction of its mean on them: notes between the weak and the strong beats
  // alike make the weak ones beats (a ballad's soft backbeat under its eighth notes, which
  // the subdivision check had halved to 44–48 BPM; 0.46–0.47 there, ≤ 0.27 wherever the
  // check halved rightly).
  double subdivision_between_ratio = 0.35;
  // The onset envelope between the tracked beats (its mean peak at the half or at either third
  // of their intervals, whichever is highest) below this fraction of its mean peak on them means
  // nothing subdivides the tracked pulse: it is the music's fastest level, the eighth notes of
  // a slow groove (off-beat bass, driving eighths). The DP tracks again at half the tempo, when
  // that is at least between_min_bpm and the beats do not group in threes (a waltz in plain
  // quarter notes). Measured on the dB envelope, before loudness_weight (docs/audio.md): ≤ 0.08
  // on such grooves tracked at double tempo, ≥ 0.15 on the MIDI pieces and the synthetic songs
  // tracked at their beat, waltzes aside; on the sum one rendering tracked at double tempo
  // reads 0.17.
  double between_ratio = 0.12;
  double between_min_bpm = 60.0;
  // Accent halfway between the tracked beats (its lower quartile over the song) at least
  // this fraction of the mean accent on them means fast music was tracked at half tempo (the
  // snare backbeats and bass notes fall between the tracked beats): the beats are tracked
  // again at twice the tempo, when that stays at or below tempo.max_bpm.
  double halfway_ratio = 0.35;
  // Swing phase: in swung music the long note of each long–short pair starts on the beat, so
  // accents a third of the way after the tracked beats at least this many times those two
  // thirds of the way (and at least swing_floor of the accent on them) mean the tracker sits on
  // the swung off-beat: every beat moves a third of its interval later. Judged per section:
  double swing_ratio = 2.5;
  // The swing check judges sections of about this many beats (at least 8; a song of fewer
  // than 1.5 sections, or any song when this is huge, is one) each on its own: a piece whose
  // DP slid onto the swung note for a minute and back is moved there only. In a song that
  // passes as a whole a section needs only √swing_ratio.
  int swing_window = 64;
  // ... and only where the accent a third of the way on is at least this fraction of the accent
  // on the tracked beats. The true beat, a note of its own, is not much weaker than the swung
  // note the tracker sits on (0.37–0.78 in the sections of MIDI pieces moved rightly); what a
  // hall's reverberation or a compressor's release leaves a third of the way after a beat is
  // much weaker (0.11–0.24 where songs were moved a third late; docs/audio.md, "swing
  // phase"). 0: no floor; it was 0.1 until 25 Dec 2026.
  double swing_floor = 0.3;
  // Bass phase (the track_beats(Analysis) form): the loudness rise (magnitude flux) of the
  // lowest mel bands (kBassPhaseBands, centred at ≈ 80 and 160 Hz: bass notes, kicks)
  // halfway between the tracked beats above this many times that on them (the median over
  // the intervals) means the tracker sits on the off-beat (an oom-pah's chord, dembow's
  // snares): every beat moves halfway to the next. Applied with a given tempo too (bpm fixes
  // the tempo, not the phase). The same ratio picks the side in the one-phase check below.
  // Measured in docs/audio.md (step 3, "bass phase"). 0: off, here and in the one-phase check.
  double bass_phase_ratio = 1.3;
  // One phase through the song: where the off-beats are louder for a section the DP slides half
  // a beat onto them and back after it, and a song's beat never changes phase. When the beats
  // lie on one steady grid or on its half-period twin (the resultant length of their phases
  // on the half-period circle at least phase_grid; 0.7 is a jitter of about 7 % of a period),
  // the song belongs on the side with more beats where the other holds under a quarter of
  // them; between sides nearer even, on the side whose grid points have bass_phase_ratio times
  // the bass of the other's (the track_beats(Analysis) form; the bass envelope of the other
  // form), if either has, else on the side with more. Each run of at least phase_min_beats
  // consecutive beats on the other side moves half a period onto it (docs/audio.md, step 3,
  // "one phase"); a ritardando crosses the other side a beat or two at a time and stays.
  // Before the bass phase check, which then judges one phase. 0.8 until 25 Dec 2026, when a
  // song with five slides read 0.78. 0: off.
  double phase_grid = 0.7;
  int phase_min_beats = 8;
};
// Mel bands 0–1, centred at ≈ 80 and 160 Hz. (bars.cpp's bass cue reads bands 0–2 in dB,
// chosen for the bars; the phase check was measured on these two.)
inline constexpr int kBassPhaseBands = 2;

struct BeatTrack {
  double tempo_bpm = 0;
  std::vector<double> beats;  // seconds, increasing
  std::vector<int> frames;    // the analysis frame nearest to each beat
  // 0..1, how sure the tracker is: the tempo's clarity (0 at min_clarity, 1 from 0.4) times the
  // steadiness of the beat intervals (1 up to a 3 % coefficient of variation, 0 from 8 %) times
  // the one-phase check's certainty of the phase (BeatOptions::phase_grid: where beats lie on
  // both sides of the grid and the bass did not tell which is the beat, 1 − those on the side
  // with fewer over those on the other; 1 where all lie on one side, the bass told, or the
  // check did not run). Low for music without a clear pulse or with a wandering one, and for
  // a song that spent much of its length half a beat off with no bass to say which half is
  // the beat; it does not detect a steady track at the wrong tempo octave, nor one on the
  // off-beat from start to end (those are confident). 1 for a tempo the caller gave (bpm > 0).
  double confidence = 0;
};
inline constexpr double kLowBeatConfidence = 0.5;  // below this, commands warn on stderr

// The beat DP: local score = the normalised onset envelope smoothed with a Gaussian of the
// period's width; a beat's cumulative score adds the best predecessor between 1/2 and 2
// periods back, penalised by −tightness·log(Δ/period)² and −continuity·log(Δ/Δ′)² (Δ′ the
// predecessor's own interval; BeatOptions); the path is backtracked from the best
// cumulative score in the last two periods, and (trim) beats whose smoothed onset is at or
// below half the RMS of the beats' onsets are removed from both ends; then the tempo octave
// checks may track again at twice the tempo (BeatOptions::halfway_ratio), keep every other
// beat at half the tempo (BeatOptions::subdivision_ratio, subdivision_between_ratio) or
// track again at half the tempo (BeatOptions::between_ratio) — with a tempo change each
// section at one local tempo gets its own verdict, and where they differ the DP tracks
// again — and the swing check may move the beats off the swung off-beat, section by section
// (BeatOptions::swing_ratio, swing_window, swing_floor); then sections that slid half a beat
// rejoin the song's phase (BeatOptions::phase_grid, phase_min_beats). A silent or beatless
// envelope gives no beats and tempo 0.
// `accent` (optional, same length as `onset`): the envelope the tempo octave checks read,
// normally Analysis::accent (low bands only, where kick, snare and bass sit and hi-hat
// subdivisions do not); empty: the onset envelope itself.
// `bass` (optional, same length): the envelope that says which phase is the song's where its
// beats slid for much of it, normally the loudness rise of the kBassPhaseBands lowest mel
// bands; empty, or where it tells neither phase: the majority's phase.
BeatTrack track_beats(const std::vector<float>& onset, const BeatOptions& opt = {},
                      const std::vector<float>& accent = {}, const std::vector<float>& bass = {});
// The beats of an analysed song: its onset envelope, with its accent envelope for the
// tempo octave checks, each with its loudness twin mixed in (BeatOptions::loudness_weight);
// then the bass phase check (BeatOptions::bass_phase_ratio) and the move onto the attacks
// (BeatOptions::align_attacks). Every caller that has an Analysis should use this form.
BeatTrack track_beats(const Analysis& analysis, const BeatOptions& opt = {});

// The envelope's peak within ±2 frames (≈ ±23 ms) of frame t (0 outside it): where the
// tempo octave, swing and bar checks read an envelope at a beat.
float peak_near(const std::vector<float>& envelope, int t);

// mir_eval's beat.f_measure: beats within ±window s of each other are matched one to one
// (each reference beat to at most one estimate); F = 2PR/(P+R). As in mir_eval, beats
// before min_time (default 5 s) are ignored in both lists; F is 0 if either list is empty.
double beat_f_measure(const std::vector<double>& reference, const std::vector<double>& estimated,
                      double window = 0.07, double min_time = 5.0);

}  // namespace dancenet::audio
