// Downbeats, meter and phrases from per-beat harmony change, bass and onset (bars.hpp).
#include "dancenet/audio/bars.hpp"

#include <algorithm>
#include <cmath>

#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/constants.hpp"

namespace dancenet::audio {
namespace {

constexpr int kBassBands = 3;  // mel bands 0..2: up to ≈ 200 Hz (bass notes, kick)

std::vector<double> zscore(std::vector<double> x) {
  double mean = 0, var = 0;
  for (double v : x) mean += v;
  mean /= double(x.size());
  for (double v : x) var += (v - mean) * (v - mean);
  const double sd = std::sqrt(var / double(x.size()));
  for (double& v : x) v = sd > 1e-12 ? (v - mean) / sd : 0.0;
  return x;
}

// Per beat: 1 − cosine similarity of the mean chroma of the beat's interval with the previous
// one's (0 for the first beat).
std::vector<double> harmony_change(const Analysis& a, const std::vector<int>& frames) {
  const int n = int(frames.size()), T = a.num_frames();
  std::vector<Eigen::VectorXf> chroma(n);
  for (int i = 0; i < n; ++i) {
    const int lo = std::clamp(frames[i], 0, T - 1);
    const int hi = std::clamp(i + 1 < n ? frames[i + 1] : T, lo + 1, T);
    chroma[i] = a.frames.block(lo, kChromaOffset, hi - lo, kChroma).colwise().mean().transpose();
    const float norm = chroma[i].norm();
    if (norm > 0) chroma[i] /= norm;
  }
  std::vector<double> change(n, 0.0);
  for (int i = 1; i < n; ++i) change[i] = 1.0 - double(chroma[i].dot(chroma[i - 1]));
  return change;
}

// Mean of `score` over the indices ≡ phase (mod period) minus the mean over the others.
double grid_contrast(const std::vector<double>& score, int period, int phase) {
  double on = 0, off = 0;
  int n_on = 0, n_off = 0;
  for (int i = 0; i < int(score.size()); ++i)
    if (i % period == phase) on += score[i], ++n_on;
    else off += score[i], ++n_off;
  return n_on && n_off ? on / n_on - off / n_off : -INFINITY;
}

}  // namespace

BarTrack track_bars(const Analysis& a, const std::vector<double>& beats, const BarOptions& opt) {
  BarTrack out;
  const int n = int(beats.size());
  const int smallest = opt.meters.empty() ? 0 : *std::min_element(opt.meters.begin(), opt.meters.end());
  if (smallest < 2 || n < 2 * smallest || a.num_frames() < 2) return out;
  std::vector<int> frames(n);
  for (int i = 0; i < n; ++i) frames[i] = std::clamp(int(std::lround(beats[i] * kFrameRate)), 0, a.num_frames() - 1);

  const std::vector<float> bass = onset_strength(a.log_mel, kBassBands);
  std::vector<double> bass_at(n), onset_at(n);
  for (int i = 0; i < n; ++i) bass_at[i] = peak_near(bass, frames[i]), onset_at[i] = peak_near(a.onset, frames[i]);
  const std::vector<double> harmony = zscore(harmony_change(a, frames));
  bass_at = zscore(bass_at), onset_at = zscore(onset_at);
  std::vector<double> score(n);
  for (int i = 0; i < n; ++i)
    score[i] = opt.harmony_weight * harmony[i] + opt.bass_weight * bass_at[i] + opt.onset_weight * onset_at[i];

  int meter = 0, phase = 0;
  double best = -INFINITY;
  for (int m : opt.meters) {
    if (m < 2 || n < 2 * m) continue;
    for (int p = 0; p < m; ++p) {
      const double c = grid_contrast(score, m, p) + (m == 4 ? opt.prefer_four : 0.0);
      if (c > best) best = c, meter = m, phase = p;
    }
  }
  if (meter == 0) return out;
  out.beats_per_bar = meter;
  out.contrast = best - (meter == 4 ? opt.prefer_four : 0.0);
  out.beat_in_bar.resize(n);
  for (int i = 0; i < n; ++i) {
    out.beat_in_bar[i] = ((i - phase) % meter + meter) % meter;
    if (out.beat_in_bar[i] == 0) out.downbeats.push_back(beats[i]);
  }

  // Phrases: of the bars_per_phrase downbeat grids, the one whose starts change most.
  const int span = meter * std::max(1, opt.bars_per_phrase);
  int phrase_phase = phase;
  double phrase_best = -INFINITY;
  for (int k = 0; k < std::max(1, opt.bars_per_phrase); ++k) {
    const int p = (phase + k * meter) % span;
    const double c = grid_contrast(score, span, p);
    if (c > phrase_best) phrase_best = c, phrase_phase = p;
  }
  out.beat_in_phrase.resize(n);
  for (int i = 0; i < n; ++i) {
    out.beat_in_phrase[i] = ((i - phrase_phase) % span + span) % span;
    if (out.beat_in_phrase[i] == 0) out.phrase_starts.push_back(beats[i]);
  }
  return out;
}

}  // namespace dancenet::audio
