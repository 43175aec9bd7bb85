// Tempo estimation (windowed autocorrelation, log-normal prior, Ellis's duple/triple rule),
// the dynamic-programming beat tracker (Ellis's, made second order) with tempo octave and
// swing checks, and the beat F-measure.
#include "dancenet/audio/beats.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "dancenet/audio/attacks.hpp"
#include "dancenet/audio/constants.hpp"
#include "dancenet/audio/features.hpp"
#include "dancenet/audio/tempogram.hpp"

namespace dancenet::audio {
namespace {

// Mean over the used windows of the tempogram (tempogram.hpp). Removing each window's mean
// makes an aperiodic envelope's autocorrelation ≈ 0 at every lag (not the window's taper),
// so peaks measure periodicity.
std::vector<double> mean_local_autocorrelation(const Tempogram& tg) {
  std::vector<double> acc(tg.window, 0.0);
  int used = 0;
  for (size_t k = 0; k < tg.acf.size(); ++k)
    if (tg.used[k]) {
      for (int lag = 0; lag < tg.window; ++lag) acc[lag] += tg.acf[k][lag];
      ++used;
    }
  if (used > 0)
    for (double& v : acc) v /= used;
  return acc;
}

double value_at(const std::vector<double>& x, int i) {
  return (i >= 0 && i < int(x.size())) ? x[i] : 0.0;
}

int tempo_window(const TempoOptions& opt) { return std::max(16, int(opt.window_s * kFrameRate)); }

// estimate_tempo on a tempogram made with tempo_window(opt).
TempoEstimate estimate_tempo(const Tempogram& tg, const TempoOptions& opt) {
  TempoEstimate est;
  const int win = tg.window;
  std::vector<double> ac = mean_local_autocorrelation(tg);
  if (ac[0] <= 0) return est;
  const double fps = kFrameRate;
  const int lag_lo = std::max(1, int(std::ceil(60.0 * fps / opt.max_bpm)));
  const int lag_hi = std::min(win - 1, int(std::floor(60.0 * fps / opt.min_bpm)));
  if (lag_lo >= lag_hi) return est;

  // Prior-weighted autocorrelation (Ellis's TPS), zero outside the allowed lags.
  std::vector<double> tps(win, 0.0);
  for (int lag = lag_lo; lag <= lag_hi; ++lag) {
    double octaves = std::log2(60.0 * fps / lag / opt.prior_bpm) / opt.prior_octaves;
    tps[lag] = std::exp(-0.5 * octaves * octaves) * std::max(0.0, ac[lag]);
  }
  auto at = [&](int i) { return value_at(tps, i); };
  std::vector<double> score(win, 0.0);
  for (int lag = lag_lo; lag <= lag_hi; ++lag) {
    double duple = at(lag) + 0.5 * at(2 * lag) + 0.25 * (at(2 * lag - 1) + at(2 * lag + 1));
    double triple = at(lag) + (at(3 * lag) + at(3 * lag - 1) + at(3 * lag + 1)) / 3.0;
    score[lag] = std::max(duple, triple);
  }
  int best = int(std::max_element(score.begin() + lag_lo, score.begin() + lag_hi + 1) - score.begin());
  if (score[best] <= 0) return est;
  double period = best;
  if (best > lag_lo && best < lag_hi) {  // parabolic refinement of the peak
    double a = score[best - 1], b = score[best], c = score[best + 1];
    double den = a - 2 * b + c;
    if (den < 0) period += std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
  }
  est.bpm = 60.0 * fps / period;
  // Clarity: the normalised autocorrelation at the period, or at the bar-level multiples
  // the duple/triple rule looked at.
  double peak = ac[best];
  for (int m : {2, 3})
    if (m * best < win) peak = std::max(peak, ac[m * best]);
  est.clarity = std::clamp(peak, 0.0, 1.0);
  return est;
}

}  // namespace

TempoEstimate estimate_tempo(const std::vector<float>& onset, const TempoOptions& opt) {
  return estimate_tempo(tempogram(onset, tempo_window(opt)), opt);
}

namespace {

// The beat DP over the sd-normalised onset envelope, with the beat period
// (frames) given at every frame (tempogram.hpp's local_period; constant for a steady song):
// returns the beat frames, trimmed of weak beats at either end when `trim`.
std::vector<int> track_at_period(const std::vector<double>& onset, const std::vector<double>& periods,
                                 const BeatOptions& opt) {
  const int T = int(onset.size());
  // The local score's smoothing uses the song's median period.
  std::vector<double> sorted_periods = periods;
  std::nth_element(sorted_periods.begin(), sorted_periods.begin() + T / 2, sorted_periods.end());
  const double period = sorted_periods[T / 2];
  const int p = std::max(1, int(std::lround(period)));
  // Local score: onsets smoothed with a Gaussian of σ = period/32 (Ellis; librosa).
  std::vector<double> g(2 * p + 1), local(T, 0.0);
  for (int k = -p; k <= p; ++k) g[k + p] = std::exp(-0.5 * std::pow(k * 32.0 / period, 2));
  for (int t = 0; t < T; ++t)
    for (int k = -p; k <= p; ++k)
      if (t + k >= 0 && t + k < T) local[t] += g[k + p] * onset[t + k];
  const double local_max = *std::max_element(local.begin(), local.end());

  // A second-order programme over (beat frame t, interval d back to the previous beat): a beat
  // scores its local score, −tightness·log(d/P(t))² for its interval against the local period
  // (the anchor to the tracked metrical level) and −continuity·log(d/e)² against the previous
  // interval e (tempo changes gradually: a ritardando's intervals grow beat by beat, at little
  // cost). d and e range over 0.5–2 periods. Scores are kept for the last 2 periods' frames
  // only; every frame keeps, per interval, the best previous interval (0: the chain starts).
  const int far_max = int(std::lround(2 * *std::max_element(periods.begin(), periods.end())));
  const int width = far_max + 1, ring = far_max + 1;
  std::vector<double> log_of(width + 1, 0.0);
  for (int d = 1; d <= width; ++d) log_of[d] = std::log(double(d));
  auto near_of = [&](int t) { return std::max(1, int(std::lround(periods[t] / 2))); };
  auto far_of = [&](int t) { return std::min(far_max, int(std::lround(2 * periods[t]))); };
  std::vector<double> score(size_t(ring) * width, -INFINITY);  // score of (t, d) at row t % ring
  std::vector<size_t> first_link(T + 1, 0);
  for (int t = 0; t < T; ++t) first_link[t + 1] = first_link[t] + size_t(far_of(t) - near_of(t) + 1);
  std::vector<uint16_t> link(first_link[T], 0);  // best previous interval of (t, d)
  std::vector<double> cum(T);                      // best score of a beat at t
  std::vector<int> best_interval(T, 0);
  std::vector<char> chain_start(T, 0);  // before the music starts nothing links back
  bool music = false;
  for (int t = 0; t < T; ++t) {
    const int near = near_of(t), far = far_of(t);
    const double log_period = std::log(periods[t]);
    double* row = &score[size_t(t % ring) * width];
    std::fill(row, row + width, -INFINITY);
    double best = -INFINITY;
    for (int d = near; d <= far; ++d) {
      const int s = t - d;
      double previous = 0.0;  // a predecessor before the start contributes only its penalty
      int arg = 0;
      if (s >= 0 && chain_start[s]) {
        previous = cum[s];
      } else if (s >= 0) {
        previous = -INFINITY;
        const double* prow = &score[size_t(s % ring) * width];
        for (int e = near_of(s), e_end = far_of(s); e <= e_end; ++e) {
          const double x = log_of[d] - log_of[e];
          const double c = prow[e] - opt.continuity * x * x;
          if (c > previous) previous = c, arg = e;
        }
      }
      const double x = log_of[d] - log_period;
      const double v = local[t] + previous - opt.tightness * x * x;
      row[d] = v;
      link[first_link[t] + size_t(d - near)] = uint16_t(arg);
      if (v > best) best = v, best_interval[t] = d;
    }
    cum[t] = best;
    if (!music && local[t] >= 0.01 * local_max) music = true;
    chain_start[t] = !music;
  }

  // The last beat: the best cumulative score within the last two periods. (librosa takes the
  // latest local maximum above half the median of them all. That may be a frame in the song's
  // fading tail, after its last beat; the path then bends its last beats out to reach it, and
  // the trim below drops them with the beats they displaced: songs lost their last one to three
  // beats, a closing ritardando its last two.)
  const int from = std::max(0, T - 1 - int(std::lround(2 * periods[T - 1])));
  int last = from;
  for (int t = from + 1; t < T; ++t)
    if (cum[t] > cum[last]) last = t;
  if (best_interval[last] == 0) return {};  // no finite score (cannot happen: sd > 0 was checked)

  std::vector<int> beats;
  for (int b = last, d = best_interval[last];;) {
    beats.push_back(b);
    if (chain_start[b] || b - d < 0) break;
    const int e = link[first_link[b] + size_t(d - near_of(b))];
    b -= d;
    if (e == 0) {  // b starts the chain
      beats.push_back(b);
      break;
    }
    d = e;
  }
  std::reverse(beats.begin(), beats.end());
  if (!opt.trim || beats.empty()) return beats;
  // Onset strength at the beats, smoothed over neighbouring beats with a 5-point Hann
  // window; weak beats at either end (below half the RMS) are dropped. The first and last
  // beats have one neighbour, not two: their sums are scaled by the weight they lack (librosa
  // pads with zeros, which put a song's last beat, of average strength, below the bar).
  const double h[5] = {0.0, 0.5, 1.0, 0.5, 0.0};
  const int n = int(beats.size());
  std::vector<double> smooth(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double weight = 0;
    for (int k = -2; k <= 2; ++k)
      if (i + k >= 0 && i + k < n) smooth[i] += h[k + 2] * local[beats[i + k]], weight += h[k + 2];
    smooth[i] *= 2.0 / weight;
  }
  double ms = 0;
  for (double v : smooth) ms += v * v;
  const double threshold = 0.5 * std::sqrt(ms / n);
  int lo = 0, hi = n - 1;
  while (lo < n && smooth[lo] <= threshold) ++lo;
  while (hi >= lo && smooth[hi] <= threshold) --hi;
  return std::vector<int>(beats.begin() + lo, beats.begin() + hi + 1);
}


// The mean over the intervals between beats[first, last) of the envelope's peak `at` (0..1) of
// the way through each: where the swing and octave checks look for off-beat events.
double mean_peak_at(const std::vector<float>& env, const std::vector<int>& beats, int first, int last, double at) {
  double sum = 0;
  for (int i = first; i + 1 < last; ++i) sum += peak_near(env, beats[i] + int(std::lround(at * (beats[i + 1] - beats[i]))));
  return sum / std::max(1, last - first - 1);
}

// The swing check (BeatOptions::swing_ratio, swing_window, swing_floor): a shuffle's beat is
// long–short (accents at the beat and two thirds of the way to the next); a tracker on the
// swung note sees short–long (accents at its beat and a third of the way on), and the true beat
// is that third.
// Judged in sections of about `window` beats, each on its own: where the swung notes of a
// section are louder the DP slides onto them there and back on the beat elsewhere. A section
// of a song that passes as a whole needs only √ratio (halfway, on a log scale, between no
// evidence and the song's bar), so a section just under the bar is not left behind; one of a
// song that does not needs `ratio`. A section with nothing a third of the way never moves, nor
// one whose note a third on is under `min_share` of the accent on its beats: that is the tracked
// note's own onset smeared by a hall, or a compressor's release, not a note of its own.
void move_off_swung_offbeat(std::vector<int>& beats, const std::vector<float>& accent, double ratio, int window,
                            double min_share) {
  const int n = int(beats.size());
  if (n < 8) return;
  auto swung = [&](int first, int last, double bar) {
    const double on = mean_peak_at(accent, beats, first, last, 0.0), third = mean_peak_at(accent, beats, first, last, 1.0 / 3),
                 two_thirds = mean_peak_at(accent, beats, first, last, 2.0 / 3);
    return third > 0 && third >= bar * two_thirds && third >= min_share * on;
  };
  const bool song = swung(0, n, ratio);
  const int sections = std::max(1, int(std::lround(double(n) / std::max(8, window))));
  std::vector<int> moved = beats;
  for (int k = 0; k < sections; ++k) {
    const int first = k * n / sections, last = (k + 1) * n / sections;
    if (!swung(first, last, song ? std::sqrt(ratio) : ratio)) continue;
    for (int i = first; i < last; ++i) {
      const int gap = i + 1 < n ? beats[i + 1] - beats[i] : beats[i] - beats[i - 1];
      moved[i] = beats[i] + int(std::lround(gap / 3.0));
    }
  }
  const int T = int(accent.size());
  while (!moved.empty() && moved.back() >= T) moved.pop_back();
  beats = std::move(moved);
}

// How many times `over` typically exceeds `under`, pair by pair: the median over the pairs of
// log((over + f) / (under + f)), f a tenth of the mean of both. The median, so a few loud
// syncopated bass notes do not count for a whole song; the floor f, so pairs without bass
// count as even and the signal's level does not matter. NaN (no reading, which no threshold
// passes either way) when both are silent.
double typical_log_ratio(const std::vector<double>& over, const std::vector<double>& under) {
  const size_t n = std::min(over.size(), under.size());
  double mean = 0;
  for (size_t i = 0; i < n; ++i) mean += (over[i] + under[i]) / (2.0 * double(n));
  if (n == 0 || !(mean > 0)) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> r(n);
  for (size_t i = 0; i < n; ++i) r[i] = std::log((over[i] + 0.1 * mean) / (under[i] + 0.1 * mean));
  std::nth_element(r.begin(), r.begin() + n / 2, r.end());
  return r[n / 2];
}

// Which side of a grid of points half a period apart, from frame `first` (side 0) to `last`,
// the bass marks: the side whose points' bass is typically `ratio` times the other's
// (typical_log_ratio over each point of side 0 and the next); −1 when neither is, or without
// a bass envelope.
int bass_side(const std::vector<float>& bass, double first, double period, int last, double ratio) {
  if (bass.empty() || !(ratio > 0)) return -1;
  std::vector<double> even, odd;
  for (int q = 0;; ++q) {
    const double at = first + q * period;
    if (at + period / 2 > last + 1) break;
    const long a = std::lround(at), b = std::lround(at + period / 2);
    if (a < 0 || b >= long(bass.size())) continue;
    even.push_back(peak_near(bass, int(a)));
    odd.push_back(peak_near(bass, int(b)));
  }
  const double r = typical_log_ratio(odd, even);
  return r > std::log(ratio) ? 1 : r < -std::log(ratio) ? 0 : -1;
}

// The one-phase check (BeatOptions::phase_grid, phase_min_beats). The beats' phases against a
// steady period, doubled onto a circle (so a beat on the grid and one half a period off it
// count alike): their resultant length, maximised over periods within 3 % of the mean
// interval, says whether one grid holds the song; the nearer half of the circle says on which
// side of it each beat lies, and a beat more than an eighth of a period from both (in the
// middle of a slide) on neither. The song belongs on the side with more beats where the other
// holds under a quarter of them; between sides nearer even, on the side where the bass is
// (bass_side) if it tells, else again on the side with more. A run of at least min_beats beats
// on the other side, at steady intervals, slid there: it moves half a period, the beats on
// neither side in it and next to it are dropped, a moved beat within half a period of a kept
// one is dropped too, and a gap of more than 1.5 periods where the tracker had beats is filled
// evenly. Shorter runs are left: a ritardando or a fill passes through the other side a beat
// or two at a time. A song whose tempo changes has no one period, reads low, and is left as
// tracked.
// Returns how sure it is of the side: 1 where the beats keep to one side or the bass tells,
// else (the majority decided) 1 − the beats on the side with fewer over those on the other.
// 1 where the check does not run.
double keep_one_phase(std::vector<int>& beats, int frames, double min_grid, int min_beats, const std::vector<float>& bass,
                      double bass_ratio) {
  const int n = int(beats.size());
  min_beats = std::max(1, min_beats);
  if (!(min_grid > 0) || n < 2 * min_beats || n < 3) return 1.0;
  const double mean_interval = double(beats.back() - beats.front()) / (n - 1);
  double grid = -1, period = mean_interval;
  std::complex<double> best;
  for (int k = -300; k <= 300; ++k) {
    const double p = mean_interval * (1 + 1e-4 * k);
    std::complex<double> z = 0;
    for (int b : beats) z += std::polar(1.0, 4 * M_PI * (b - beats.front()) / p);
    z /= double(n);
    if (std::abs(z) > grid) grid = std::abs(z), period = p, best = z;
  }
  if (grid < min_grid) return 1.0;
  const double centre = std::arg(best) / (4 * M_PI);  // in periods, modulo a half
  std::vector<int> side(n);
  int count[2] = {0, 0};
  for (int i = 0; i < n; ++i) {
    const double halves = 2 * ((beats[i] - beats.front()) / period - centre);
    const long nearest = std::lround(halves);
    side[i] = std::abs(halves - double(nearest)) <= 0.25 ? int(nearest & 1) : -1;
    if (side[i] >= 0) ++count[side[i]];
  }
  const int fewer = count[0] < count[1] ? 0 : 1;
  const bool split = 4 * count[fewer] >= count[0] + count[1];
  const int bass_at = split ? bass_side(bass, beats.front() + centre * period, period, beats.back(), bass_ratio) : -1;
  const int wrong = bass_at >= 0 ? 1 - bass_at : fewer;
  const double certainty =
      bass_at >= 0 || count[1 - fewer] == 0 ? 1.0 : 1.0 - double(count[fewer]) / double(count[1 - fewer]);
  // What happens to each beat: 0 kept, 1 moved half a period, -1 dropped. A run starts on the
  // wrong side and goes on over it and over mid-slide beats while each interval stays within a
  // quarter of the period (a ritardando that settles at half the tempo would put every beat on
  // one side).
  std::vector<int> fate(n, 0);
  for (int i = 0; i < n;) {
    if (side[i] != wrong) {
      ++i;
      continue;
    }
    int end = i + 1, on_side = 1;
    while (end < n && side[end] != 1 - wrong && std::abs(beats[end] - beats[end - 1] - period) <= 0.25 * period)
      on_side += side[end++] == wrong;
    while (side[end - 1] == -1) --end;  // the run ends on its side; what follows is mid-slide
    if (on_side >= min_beats) {
      for (int k = i; k < end; ++k) fate[k] = side[k] == wrong ? 1 : -1;
      for (int k = i - 1; k >= 0 && side[k] == -1; --k) fate[k] = -1;
      for (int k = end; k < n && side[k] == -1; ++k) fate[k] = -1;
    }
    i = end;
  }
  if (std::find(fate.begin(), fate.end(), 1) == fate.end()) return certainty;
  std::vector<std::pair<int, bool>> placed;  // (frame, moved)
  for (int i = 0; i < n; ++i) {
    const int b = beats[i] + (fate[i] == 1 ? int(std::lround(period / 2)) : 0);
    if (fate[i] >= 0 && b < frames) placed.push_back({b, fate[i] == 1});
  }
  std::sort(placed.begin(), placed.end());
  std::vector<int> out;
  bool last_moved = false;
  for (const auto& [b, moved] : placed) {
    if (!out.empty() && b - out.back() < period / 2) {  // two beats in one: keep the unmoved one
      if (last_moved && !moved) out.back() = b, last_moved = false;
      continue;
    }
    if (!out.empty() && b - out.back() > 1.5 * period) {
      const int from = out.back();
      const auto inside = std::upper_bound(beats.begin(), beats.end(), from);
      if (inside != beats.end() && *inside < b) {
        const int gaps = int(std::lround((b - from) / period));
        for (int q = 1; q < gaps; ++q) out.push_back(from + int(std::lround(double(q) * (b - from) / gaps)));
      }
    }
    out.push_back(b);
    last_moved = moved;
  }
  beats = std::move(out);
  return certainty;
}

// The tempo octave checks' verdict on beats[first, last) (BeatOptions::halfway_ratio,
// subdivision_ratio, subdivision_between_ratio, between_ratio), read from the accent envelope
// (low bands: kick, snare, bass) at the tracked beats, halfway between them and at every other
// beat, and from the onset envelope (every band) at the beats and at the half and thirds of
// their intervals: 2 when fast music was tracked at half tempo, 0.5 when a subdivision was
// tracked (`strong`: which of the even and odd beats, counted from `first`, are the beats;
// `retrack`: the DP is to find them), 1 otherwise. `bpm` is the run's tempo.
struct Octave {
  double factor = 1.0;
  int strong = 0;
  bool retrack = false;
};
Octave octave_verdict(const std::vector<int>& beats, int first, int last, double bpm, const std::vector<float>& accent,
                      const std::vector<float>& onset, const BeatOptions& opt) {
  const int n = last - first;
  if (n < 8) return {};
  double alternate[2] = {0, 0}, third_of[3] = {0, 0, 0};  // sums over even/odd, every third beat
  std::vector<float> halfway;
  for (int i = first; i < last; ++i) {
    const float peak = peak_near(accent, beats[i]);
    alternate[(i - first) % 2] += peak, third_of[(i - first) % 3] += peak;
    if (i + 1 < last) halfway.push_back(peak_near(accent, (beats[i] + beats[i + 1]) / 2));
  }
  const double on_beat = (alternate[0] + alternate[1]) / n;
  const double even = alternate[0] / ((n + 1) / 2), odd = alternate[1] / (n / 2);
  // The lower quartile: strong events at only some halfway points (a syncopated snare,
  // dembow's off-beat hits) are rhythm at the tracked tempo, not skipped beats.
  std::nth_element(halfway.begin(), halfway.begin() + halfway.size() / 4, halfway.end());
  const double halfway_low = halfway[halfway.size() / 4];
  // Fast music tracked at half tempo: the skipped beats (snare backbeats, bass notes) are as
  // strong as the tracked ones.
  if (on_beat > 0 && 2 * bpm <= opt.tempo.max_bpm && halfway_low >= opt.halfway_ratio * on_beat) return {2.0, 0};
  // The onset envelope between the beats (at the half or either third of their intervals,
  // whichever is highest) against its mean on them; a run with no onset on its beats has
  // nothing to compare with, and neither check below reads it as a subdivision.
  double on = 0;
  for (int i = first; i < last; ++i) on += peak_near(onset, beats[i]);
  const double between = on > 0 ? std::max({mean_peak_at(onset, beats, first, last, 1.0 / 3), mean_peak_at(onset, beats, first, last, 0.5),
                                            mean_peak_at(onset, beats, first, last, 2.0 / 3)}) / (on / n)
                                : INFINITY;
  // Every other beat much weaker than its neighbours, and little between them: the tracker is
  // following a subdivision (eighth-note hi-hats at a slow tempo). Notes between weak and strong
  // beats alike mean the weak ones are beats too (a ballad's soft backbeat under its eighths).
  if (bpm / 2 >= opt.tempo.min_bpm && std::min(even, odd) < opt.subdivision_ratio * std::max(even, odd) &&
      between < opt.subdivision_between_ratio)
    return {0.5, even >= odd ? 0 : 1};
  // Nothing between the beats, neither at the half nor at either third of their intervals (a
  // swung off-beat): the tracked pulse is the music's fastest, a subdivision of the beat (the
  // eighth notes of a slow groove whose bass or hi-hats fill every off-beat equally).
  // A waltz played in plain quarter notes has nothing between its beats either; its beats
  // group in threes (the contrast among beats 1, 2, 3 of the bar exceeds that between even and
  // odd beats), and are not halved.
  for (int k = 0; k < 3; ++k) third_of[k] /= (n - k + 2) / 3;  // means, as even and odd are
  const double triple = 1.0 - *std::min_element(third_of, third_of + 3) / std::max(1e-12, *std::max_element(third_of, third_of + 3));
  const double duple = 1.0 - std::min(even, odd) / std::max(1e-12, std::max(even, odd));
  if (bpm / 2 >= opt.between_min_bpm && triple <= duple && between < opt.between_ratio) return {0.5, 0, true};
  return {};
}

// The runs of beats [start, next start) over which the local period stays within
// LocalTempoOptions::min_change of the period at the run's first beat; one run for a steady song.
std::vector<int> tempo_runs(const std::vector<int>& beats, const std::vector<double>& periods) {
  const double min_change = LocalTempoOptions{}.min_change;
  std::vector<int> starts;
  for (int i = 0; i < int(beats.size()); ++i)
    if (starts.empty() || std::abs(periods[beats[i]] / periods[beats[starts.back()]] - 1.0) >= min_change)
      starts.push_back(i);
  return starts;
}

// Tempo octave checks: may track again at twice or half the tempo or keep every other beat. With a
// tempo change each run of beats at one local tempo (tempo_runs; a run too short to judge, under
// 8 beats, follows the one before it, or the first judged one) gets its own verdict, and where
// they differ the DP tracks again with each run's period scaled by its own.
void check_tempo_octave(std::vector<int>& beats, double& bpm, std::vector<double>& periods,
                        const std::vector<double>& normalised, const std::vector<float>& onset,
                        const std::vector<float>& accent, const BeatOptions& opt) {
  const int n = int(beats.size());
  std::vector<int> starts = tempo_runs(beats, periods);
  starts.push_back(n);
  const int runs = int(starts.size()) - 1;
  std::vector<Octave> verdict(runs);
  std::vector<bool> judged(runs, false);
  for (int r = 0; r < runs; ++r) {
    judged[r] = starts[r + 1] - starts[r] >= 8 || runs == 1;
    const double run_bpm = runs == 1 ? bpm : 60.0 * kFrameRate / periods[beats[starts[r]]];
    if (judged[r]) verdict[r] = octave_verdict(beats, starts[r], starts[r + 1], run_bpm, accent, onset, opt);
  }
  const auto first_judged = std::find(judged.begin(), judged.end(), true);
  if (first_judged == judged.end()) return;
  for (int r = 0; r < runs; ++r)
    if (!judged[r]) verdict[r] = r > 0 ? verdict[r - 1] : verdict[first_judged - judged.begin()];
  const bool uniform = std::all_of(verdict.begin(), verdict.end(), [&](const Octave& v) { return v.factor == verdict[0].factor; });
  if (uniform && verdict[0].factor == 0.5 && runs == 1 && !verdict[0].retrack) {
    std::vector<int> strong;
    for (int i = verdict[0].strong; i < n; i += 2) strong.push_back(beats[i]);
    beats = std::move(strong);
    bpm /= 2;
    for (double& q : periods) q *= 2;
  } else if (!uniform || verdict[0].factor != 1.0) {
    // Fast music tracked at half tempo, runs that disagree, several runs that all halve, or
    // beats the DP is to find at half the tempo: each run's frames, from its first beat to the
    // next run's, take its period scaled by its verdict, and the DP tracks the song again.
    if (uniform) bpm *= verdict[0].factor;
    for (int r = 0; r < runs; ++r) {
      const int from = r == 0 ? 0 : beats[starts[r]];
      const int to = r + 1 == runs ? int(periods.size()) : beats[starts[r + 1]];
      for (int t = from; t < to; ++t) periods[t] /= verdict[r].factor;
    }
    beats = track_at_period(normalised, periods, opt);
  }
}

// BeatTrack::confidence: the tempo's clarity and the steadiness of the tracked intervals, each
// measured against the local period at its beat (so a followed tempo change is steady).
double confidence(double clarity, const std::vector<int>& beats, const std::vector<double>& periods,
                  double min_clarity) {
  if (beats.size() < 3) return 0.0;
  double mean = 0, var = 0;
  const size_t n = beats.size() - 1;
  std::vector<double> ratio(n);
  for (size_t i = 0; i < n; ++i) ratio[i] = (beats[i + 1] - beats[i]) / periods[beats[i]], mean += ratio[i];
  mean /= double(n);
  for (double r : ratio) var += (r - mean) * (r - mean);
  const double cv = std::sqrt(var / double(n)) / mean;
  const double clear = std::clamp((clarity - min_clarity) / (0.4 - min_clarity), 0.0, 1.0);
  const double steady = std::clamp(1.0 - (cv - 0.03) / 0.05, 0.0, 1.0);
  return clear * steady;
}

// `db` plus weight × `magnitude` scaled to db's RMS (BeatOptions::loudness_weight). The sum
// stays in dB-envelope units, so min_onset_p90 still reads it; it is never below `db`, so that
// beatless gate is a little looser (a held chord's 90th percentile 0.21 → 0.23 of the 0.4 bar;
// noise, already past it, is left to the clarity gate as before).
std::vector<float> with_loudness(const std::vector<float>& db, const std::vector<float>& magnitude, double weight) {
  if (magnitude.size() != db.size()) return db;
  double db_ms = 0, magnitude_ms = 0;
  for (size_t t = 0; t < db.size(); ++t) db_ms += double(db[t]) * db[t], magnitude_ms += double(magnitude[t]) * magnitude[t];
  if (!(magnitude_ms > 0)) return db;
  const double scale = weight * std::sqrt(db_ms / magnitude_ms);
  std::vector<float> mixed(db.size());
  for (size_t t = 0; t < db.size(); ++t) mixed[t] = float(db[t] + scale * magnitude[t]);
  return mixed;
}

// The bass phase check (BeatOptions::bass_phase_ratio): a tracker that sits between the beats
// of music whose bass notes or kicks mark the beat (an oom-pah's "pah" chord louder than its
// "oom", dembow's off-beat snares) finds the loudness rise in the lowest bands halfway between
// its beats, not on them. Then every beat moves to the point halfway to the next (the last by
// half its interval, within the song). Judged over the intervals by typical_log_ratio.
void move_onto_bass(std::vector<int>& beats, const std::vector<float>& bass, double ratio) {
  const int n = int(beats.size()), T = int(bass.size());
  if (n < 8 || !(ratio > 0)) return;
  std::vector<double> on(n - 1), halfway(n - 1);
  for (int i = 0; i + 1 < n; ++i)
    on[i] = peak_near(bass, beats[i]), halfway[i] = peak_near(bass, (beats[i] + beats[i + 1]) / 2);
  if (!(typical_log_ratio(halfway, on) > std::log(ratio))) return;
  const int last = beats[n - 1] + (beats[n - 1] - beats[n - 2]) / 2;
  for (int i = 0; i + 1 < n; ++i) beats[i] = (beats[i] + beats[i + 1]) / 2;
  beats.pop_back();
  if (last < T) beats.push_back(last);
}

std::vector<double> frame_times(const std::vector<int>& frames) {
  std::vector<double> times(frames.size());
  for (size_t i = 0; i < frames.size(); ++i) times[i] = frame_time(frames[i]);
  return times;
}

}  // namespace

// Beats and onsets are a frame or two apart after smoothing and jitter (beats.hpp).
float peak_near(const std::vector<float>& env, int t) {
  float peak = 0;
  for (int k = -2; k <= 2; ++k)
    if (t + k >= 0 && t + k < int(env.size())) peak = std::max(peak, env[t + k]);
  return peak;
}

BeatTrack track_beats(const std::vector<float>& onset, const BeatOptions& opt, const std::vector<float>& accent_in,
                      const std::vector<float>& bass_in) {
  if (opt.bpm != 0 && !(opt.bpm >= kMinGivenBpm && opt.bpm <= kMaxGivenBpm))
    throw std::invalid_argument("track_beats: a given tempo of " + std::to_string(opt.bpm) + " BPM is outside " +
                                std::to_string(int(kMinGivenBpm)) + ".." + std::to_string(int(kMaxGivenBpm)));
  const std::vector<float>& accent = accent_in.size() == onset.size() ? accent_in : onset;
  const std::vector<float> none;
  const std::vector<float>& bass = bass_in.size() == onset.size() ? bass_in : none;
  BeatTrack out;
  const int T = int(onset.size());
  if (T < 4) return out;
  // Normalise by the standard deviation (the DP's penalty is in these units).
  double mean = std::accumulate(onset.begin(), onset.end(), 0.0) / T, var = 0;
  for (float v : onset) var += (v - mean) * (v - mean);
  const double sd = std::sqrt(var / (T - 1));
  if (!(sd > 1e-9)) return out;
  // A flat envelope has no beat: a held chord's ripple (window phase against the partials)
  // stays near 0.2 dB at its 90th percentile, music with onsets reaches several dB.
  std::vector<float> sorted = onset;
  std::nth_element(sorted.begin(), sorted.begin() + size_t(0.9 * T), sorted.end());
  if (!(sorted[size_t(0.9 * T)] > opt.min_onset_p90)) return out;
  TempoEstimate tempo;
  const Tempogram tg = tempogram(onset, tempo_window(opt.tempo));
  if (opt.bpm > 0) {
    tempo = {opt.bpm, 1.0};
  } else {
    tempo = estimate_tempo(tg, opt.tempo);
    if (tempo.bpm <= 0 || tempo.clarity < opt.min_clarity) return out;
  }

  std::vector<double> normalised(T);
  for (int t = 0; t < T; ++t) normalised[t] = onset[t] / sd;
  double bpm = tempo.bpm;
  const double period = 60.0 * kFrameRate / bpm;
  std::vector<double> periods = opt.local_tempo ? local_period(tg, T, period, opt.tempo) : std::vector<double>(T, period);
  std::vector<int> beats = track_at_period(normalised, periods, opt);
  if (opt.bpm <= 0) {
    check_tempo_octave(beats, bpm, periods, normalised, onset, accent, opt);
    move_off_swung_offbeat(beats, accent, opt.swing_ratio, opt.swing_window, opt.swing_floor);
  }
  const double phase_certainty = keep_one_phase(beats, T, opt.phase_grid, opt.phase_min_beats, bass, opt.bass_phase_ratio);
  if (beats.size() < 2) return out;  // one beat has no interval: no pulse was found (a 0.5 s sound)
  out.frames = beats;
  out.beats = frame_times(beats);
  out.confidence = opt.bpm > 0 ? 1.0 : confidence(tempo.clarity, beats, periods, opt.min_clarity) * phase_certainty;
  // The song's main tempo: the estimate's (after the octave checks), or with a tempo change the
  // median of the local one.
  if (std::any_of(periods.begin(), periods.end(), [&](double q) { return q != periods[0]; })) {
    std::nth_element(periods.begin(), periods.begin() + T / 2, periods.end());
    bpm = 60.0 * kFrameRate / periods[T / 2];
  }
  out.tempo_bpm = beats.empty() ? 0.0 : bpm;
  return out;
}

BeatTrack track_beats(const Analysis& analysis, const BeatOptions& opt) {
  // The magnitude twins of the onset and accent envelopes, and the bass phase check's
  // envelope, in one pass over the log-mel.
  const std::vector<std::vector<float>> magnitude =
      onset_strengths(analysis.log_mel, {0, kAccentBands, kBassPhaseBands}, OnsetScale::kMagnitude);
  const auto beat_envelope = [&](const std::vector<float>& db, const std::vector<float>& twin) {
    return opt.loudness_weight > 0 ? with_loudness(db, twin, opt.loudness_weight) : db;
  };
  BeatTrack track = track_beats(beat_envelope(analysis.onset, magnitude[0]), opt,
                                beat_envelope(analysis.accent, magnitude[1]), magnitude[2]);
  if (track.beats.empty()) return track;
  if (opt.bass_phase_ratio > 0) {
    move_onto_bass(track.frames, magnitude[2], opt.bass_phase_ratio);
    track.beats = frame_times(track.frames);
  }
  if (!opt.align_attacks) return track;
  const double shift = attack_latency(analysis.block_energy, track.beats);
  std::vector<double> beats;
  std::vector<int> frames;
  for (double b : track.beats)
    if (b + shift >= 0 && b + shift <= analysis.duration()) {
      beats.push_back(b + shift);
      frames.push_back(std::clamp(int(std::lround(beats.back() * kFrameRate)), 0, analysis.num_frames() - 1));
    }
  track.beats = std::move(beats), track.frames = std::move(frames);
  return track;
}

double beat_f_measure(const std::vector<double>& reference, const std::vector<double>& estimated,
                      double window, double min_time) {
  std::vector<double> ref, est;
  for (double r : reference)
    if (r >= min_time) ref.push_back(r);
  for (double e : estimated)
    if (e >= min_time) est.push_back(e);
  if (ref.empty() || est.empty()) return 0.0;
  std::sort(ref.begin(), ref.end());
  std::sort(est.begin(), est.end());
  // Points matched within a fixed window: the greedy sweep (earliest reference with the
  // earliest unmatched estimate in range) is a maximum matching.
  size_t i = 0, j = 0, matched = 0;
  while (i < ref.size() && j < est.size()) {
    if (est[j] < ref[i] - window) ++j;
    else if (est[j] > ref[i] + window) ++i;
    else ++matched, ++i, ++j;
  }
  if (matched == 0) return 0.0;
  double p = double(matched) / est.size(), r = double(matched) / ref.size();
  return 2 * p * r / (p + r);
}

}  // namespace dancenet::audio
