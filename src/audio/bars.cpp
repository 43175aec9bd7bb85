// Downbeats, meter and phrases: per-beat cues scored by a learned bar template (bars.hpp).
#include "dancenet/audio/bars.hpp"

#include <algorithm>
#include <cmath>

#include "bar_grid.hpp"
#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/constants.hpp"

namespace dancenet::audio {
namespace {

constexpr int kBassBands = 3;    // mel bands 0..2, centred at 80–240 Hz (bass notes, kick)
constexpr int kHighFrom = 20;    // mel bands 20..39: above ≈ 1.9 kHz (snare, hats, cymbals)
constexpr int kLevelFrames = 4;  // ≈ 93 ms: a note's attack and the start of its body

void zscore(Eigen::Ref<Eigen::VectorXd, 0, Eigen::InnerStride<>> x) {
  const double mean = x.mean();
  x.array() -= mean;
  const double sd = std::sqrt(x.squaredNorm() / double(x.size()));
  if (sd > 1e-12) x /= sd;
  else x.setZero();
}

// Unit-norm mean chroma of each beat's interval (the last beat's runs to the song's end).
std::vector<Eigen::VectorXf> beat_chroma(const Analysis& a, const std::vector<int>& frames) {
  const int n = int(frames.size()), T = a.num_frames();
  std::vector<Eigen::VectorXf> chroma(n);
  for (int i = 0; i < n; ++i) {
    const int lo = std::clamp(frames[i], 0, T - 1);
    const int hi = std::clamp(i + 1 < n ? frames[i + 1] : T, lo + 1, T);
    chroma[i] = a.frames.block(lo, kChromaOffset, hi - lo, kChroma).colwise().mean().transpose();
    const float norm = chroma[i].norm();
    if (norm > 0) chroma[i] /= norm;
  }
  return chroma;
}

double cosine_distance(const Eigen::VectorXf& x, const Eigen::VectorXf& y) {
  const double norms = double(x.norm()) * double(y.norm());
  return norms > 0 ? 1.0 - double(x.dot(y)) / norms : 0.0;
}

// Pearson correlation of x[0..n−lag) with x[lag..n); 0 when either part is constant.
double lagged_correlation(const Eigen::VectorXd& x, int lag) {
  const int n = int(x.size()) - lag;
  if (n < 2) return 0;
  const Eigen::ArrayXd a = x.head(n).array() - x.head(n).mean(), b = x.tail(n).array() - x.tail(n).mean();
  const double norms = std::sqrt((a * a).sum() * (b * b).sum());
  return norms > 1e-12 ? (a * b).sum() / norms : 0.0;
}

}  // namespace

BarCues bar_cues(const Analysis& a, const std::vector<double>& beats) {
  const int n = int(beats.size()), T = a.num_frames();
  BarCues cues = BarCues::Zero(n, kNumBarCues);
  if (n < 2 || T < 2) return cues;
  std::vector<int> frames(n);
  for (int i = 0; i < n; ++i) frames[i] = std::clamp(int(std::lround(beats[i] * kFrameRate)), 0, T - 1);

  const std::vector<Eigen::VectorXf> chroma = beat_chroma(a, frames);
  for (int i = 1; i < n; ++i) cues(i, kHarmonyChange) = cosine_distance(chroma[i], chroma[i - 1]);
  for (int i = 2; i + 1 < n; ++i)
    cues(i, kHalfBarChange) = cosine_distance(chroma[i - 2] + chroma[i - 1], chroma[i] + chroma[i + 1]);

  // Analysis::onset is the dB onset over all the bands; the top bands' mean onset is the
  // difference of its sum and the sum over [0, 20).
  const std::vector<std::vector<float>> db = onset_strengths(a.log_mel, {kBassBands, kHighFrom});
  const std::vector<float> bass_rise = onset_strength(a.log_mel, kBassBands, OnsetScale::kMagnitude);
  std::vector<float> high(T);
  for (int t = 0; t < T; ++t)
    high[t] = (kMelBands * a.onset[t] - kHighFrom * db[1][t]) / float(kMelBands - kHighFrom);
  for (int i = 0; i < n; ++i) {
    cues(i, kBassOnset) = peak_near(db[0], frames[i]);
    cues(i, kBassLoudnessRise) = peak_near(bass_rise, frames[i]);
    cues(i, kOnset) = peak_near(a.onset, frames[i]);
    cues(i, kHighOnset) = std::max(0.0f, peak_near(high, frames[i]));
    const int end = std::min(T, frames[i] + kLevelFrames);
    cues(i, kLevel) = a.log_mel.middleRows(frames[i], end - frames[i]).cast<double>().mean();
  }
  for (int c = 0; c < kNumBarCues; ++c) zscore(cues.col(c));
  return cues;
}

Eigen::VectorXd grid_features(const BarCues& cues, const BarGrid& grid) {
  const int n = int(cues.rows()), m = grid.beats_per_bar;
  Eigen::VectorXd f = Eigen::VectorXd::Zero((m + 1) * kNumBarCues);
  std::vector<int> count(m, 0);
  for (int i = 0; i < n; ++i) {
    const int k = bar_position(i, grid);
    f.segment(k * kNumBarCues, kNumBarCues) += cues.row(i).transpose();
    ++count[k];
  }
  for (int k = 0; k < m; ++k)
    if (count[k]) f.segment(k * kNumBarCues, kNumBarCues) /= double(count[k]);
  for (int c = 0; c < kNumBarCues; ++c) f(m * kNumBarCues + c) = lagged_correlation(cues.col(c), m);
  return f;
}

Eigen::VectorXd template_vector(const MeterTemplate& t) {
  const int m = t.beats_per_bar;
  Eigen::VectorXd w((m + 1) * kNumBarCues);
  for (int k = 0; k < m; ++k) w.segment(k * kNumBarCues, kNumBarCues) = t.position_weights.row(k).transpose();
  w.tail(kNumBarCues) = t.repeat_weights.transpose();
  return w;
}

std::vector<std::pair<BarGrid, double>> score_bar_grids(const BarModel& model, const BarCues& cues) {
  std::vector<std::pair<BarGrid, double>> scored;
  for (const MeterTemplate& t : model.meters) {
    const Eigen::VectorXd w = template_vector(t);
    for (const BarGrid& g : bar_grids({t.beats_per_bar}, int(cues.rows())))
      scored.push_back({g, w.dot(grid_features(cues, g)) + t.bias});
  }
  return scored;
}

BestGrid best_bar_grid(const BarModel& model, const BarCues& cues) {
  const std::vector<std::pair<BarGrid, double>> scored = score_bar_grids(model, cues);
  BestGrid best;
  if (scored.empty()) return best;
  const auto top = std::max_element(scored.begin(), scored.end(),
                                    [](const auto& x, const auto& y) { return x.second < y.second; });
  double sum = 0;
  for (const auto& [grid, s] : scored) sum += std::exp(s - top->second);
  return {top->first, 1.0 / sum};
}

std::vector<double> grid_downbeats(const std::vector<double>& beats, const BarGrid& grid) {
  std::vector<double> out;
  if (grid.beats_per_bar < 1) return out;
  for (size_t i = size_t(std::max(0, grid.phase)); i < beats.size(); i += size_t(grid.beats_per_bar))
    out.push_back(beats[i]);
  return out;
}

BarTrack track_bars(const Analysis& a, const std::vector<double>& beats, const BarOptions& opt) {
  BarTrack out;
  const BarModel& model = opt.model ? *opt.model : default_bar_model();
  const int n = int(beats.size());
  if (a.num_frames() < 2 || n < 2) return out;
  const BarCues cues = bar_cues(a, beats);
  const BestGrid best = best_bar_grid(model, cues);
  const int meter = best.grid.beats_per_bar;
  if (meter == 0) return out;
  out.beats_per_bar = meter;
  out.confidence = best.probability;
  out.downbeats = grid_downbeats(beats, best.grid);
  out.beat_in_bar.resize(n);
  for (int i = 0; i < n; ++i) out.beat_in_bar[i] = bar_position(i, best.grid);

  // Phrases: of the bars_per_phrase downbeat grids, the one whose starts look most like
  // downbeats (the winning template's downbeat row against its mean row, beat by beat).
  const MeterTemplate& t = *std::find_if(model.meters.begin(), model.meters.end(),
                                         [&](const MeterTemplate& x) { return x.beats_per_bar == meter; });
  const Eigen::VectorXd downbeat_row = (t.position_weights.row(0) - t.position_weights.colwise().mean()).transpose();
  const Eigen::VectorXd evidence = cues * downbeat_row;
  BarGrid phrase{meter * std::max(1, opt.bars_per_phrase), best.grid.phase};
  double phrase_best = -INFINITY;
  for (int p = best.grid.phase; p < phrase.beats_per_bar; p += meter) {
    double sum = 0;
    int count = 0;
    for (int i = p; i < n; i += phrase.beats_per_bar) sum += evidence(i), ++count;
    const double mean = count ? sum / count : -INFINITY;
    if (mean > phrase_best) phrase_best = mean, phrase.phase = p;
  }
  out.phrase_starts = grid_downbeats(beats, phrase);
  out.beat_in_phrase.resize(n);
  for (int i = 0; i < n; ++i) out.beat_in_phrase[i] = bar_position(i, phrase);
  return out;
}

}  // namespace dancenet::audio
