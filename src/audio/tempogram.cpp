// Tempogram and the local beat period through it (tempogram.hpp).
#include "dancenet/audio/tempogram.hpp"

#include <algorithm>
#include <cmath>

#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/constants.hpp"

namespace dancenet::audio {

Tempogram tempogram(const std::vector<float>& onset, int win) {
  Tempogram tg;
  tg.window = win;
  const int T = int(onset.size()), half = win / 2;
  const int step = std::max(1, int(std::lround(kFrameRate)));
  std::vector<double> w(win), seg(win);
  for (int i = 0; i < win; ++i) w[i] = 0.5 - 0.5 * std::cos(2.0 * M_PI * i / win);
  auto fill = [&](int centre) {  // the window's mean-removed, Hann-weighted envelope
    double sum = 0;
    int n = 0;
    for (int i = 0; i < win; ++i) {
      const int t = centre - half + i;
      if (t >= 0 && t < T) sum += onset[t], ++n;
    }
    const double mean = n ? sum / n : 0.0;
    double energy = 0;
    for (int i = 0; i < win; ++i) {
      const int t = centre - half + i;
      seg[i] = (t >= 0 && t < T) ? w[i] * (onset[t] - mean) : 0.0;
      energy += seg[i] * seg[i];
    }
    return energy;
  };
  double loudest = 0;
  for (int centre = 0; centre < T; centre += step) loudest = std::max(loudest, fill(centre));
  for (int centre = 0; centre < T; centre += step) {
    const double energy = fill(centre);
    std::vector<double> acf(win, 0.0);
    const bool used = loudest > 1e-12 && energy >= 1e-4 * loudest;
    if (used)
      for (int lag = 0; lag < win; ++lag) {
        double s = 0;
        for (int i = lag; i < win; ++i) s += seg[i] * seg[i - lag];
        acf[lag] = s / energy;
      }
    tg.centres.push_back(centre);
    tg.acf.push_back(std::move(acf));
    tg.used.push_back(used);
  }
  return tg;
}

std::vector<double> local_period(const Tempogram& tg, int frames, double period, const TempoOptions& prior,
                                 const LocalTempoOptions& opt) {
  std::vector<double> steady(std::max(0, frames), period);
  const int lo = std::max(2, int(std::floor(period * std::exp2(-opt.range_octaves))));
  const int hi = std::min(tg.window / 2 - 1, int(std::ceil(period * std::exp2(opt.range_octaves))));
  std::vector<int> windows;  // the used ones
  for (int k = 0; k < int(tg.centres.size()); ++k)
    if (tg.used[k]) windows.push_back(k);
  if (hi - lo < 2 || int(windows.size()) < 2 * opt.min_windows) return steady;

  const int S = hi - lo + 1, W = int(windows.size());
  std::vector<double> weight(S);  // the tempo prior of estimate_tempo
  for (int s = 0; s < S; ++s) {
    const double octaves = std::log2(60.0 * kFrameRate / (lo + s) / prior.prior_bpm) / prior.prior_octaves;
    weight[s] = std::exp(-0.5 * octaves * octaves);
  }
  auto emission = [&](int k, int s) {
    const std::vector<double>& a = tg.acf[windows[k]];
    return weight[s] * std::max(0.0, a[lo + s] + 0.5 * a[2 * (lo + s)]);
  };
  std::vector<double> score(S), next(S);
  std::vector<std::vector<int>> back(W, std::vector<int>(S, 0));
  for (int s = 0; s < S; ++s) score[s] = emission(0, s);
  for (int k = 1; k < W; ++k) {
    for (int s = 0; s < S; ++s) {
      double best = -INFINITY;
      int arg = s;
      for (int r = 0; r < S; ++r) {
        const double c = score[r] - opt.jump_cost * std::abs(std::log2(double(lo + s) / double(lo + r)));
        if (c > best) best = c, arg = r;
      }
      next[s] = best + emission(k, s);
      back[k][s] = arg;
    }
    std::swap(score, next);
  }
  std::vector<int> path(W);
  path[W - 1] = int(std::max_element(score.begin(), score.end()) - score.begin());
  for (int k = W - 1; k > 0; --k) path[k - 1] = back[k][path[k]];

  // A tempo change: two neighbouring stretches of the path, each of min_windows or more at its
  // own lag, whose tempi each lose their periodicity in the other's stretch. One stretch (a
  // steady song at another metrical level than `period`), or two where both tempi hold
  // throughout (a competing 3:2 or 4:3 pulse), is not a change.
  struct Stretch {
    int from, to, state;  // windows [from, to), path state at its start
  };
  std::vector<Stretch> stretches;
  for (int k = 0; k < W;) {
    int e = k;
    while (e < W && std::abs(double(lo + path[e]) / double(lo + path[k]) - 1.0) < opt.min_change) ++e;
    if (e - k >= opt.min_windows) stretches.push_back({k, e, path[k]});
    k = e;
  }
  auto mean_emission = [&](const Stretch& where, int state) {
    double sum = 0;
    for (int k = where.from; k < where.to; ++k) sum += emission(k, state);
    return sum / (where.to - where.from);
  };
  bool changes = false;
  for (size_t i = 0; i + 1 < stretches.size() && !changes; ++i) {
    const Stretch &a = stretches[i], &b = stretches[i + 1];
    if (std::abs(double(lo + a.state) / double(lo + b.state) - 1.0) < opt.min_change) continue;
    changes = mean_emission(b, a.state) < opt.max_held * mean_emission(a, a.state) &&
              mean_emission(a, b.state) < opt.max_held * mean_emission(b, b.state);
  }
  if (!changes) return steady;

  // Each window's lag refined to a fraction of a frame (parabola through its neighbours).
  std::vector<double> lag(W);
  for (int k = 0; k < W; ++k) {
    const int s = path[k];
    lag[k] = lo + s;
    if (s > 0 && s + 1 < S) {
      const double a = emission(k, s - 1), b = emission(k, s), c = emission(k, s + 1), den = a - 2 * b + c;
      if (den < 0) lag[k] += std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
    }
  }
  // Linear between the used windows' centres, constant beyond the first and last.
  std::vector<double> out(std::max(0, frames));
  int k = 0;
  for (int t = 0; t < frames; ++t) {
    while (k + 1 < W && tg.centres[windows[k + 1]] <= t) ++k;
    if (k + 1 >= W || t <= tg.centres[windows[k]]) {
      out[t] = lag[k];
      continue;
    }
    const double c0 = tg.centres[windows[k]], c1 = tg.centres[windows[k + 1]];
    out[t] = lag[k] + (lag[k + 1] - lag[k]) * (t - c0) / (c1 - c0);
  }
  return out;
}

}  // namespace dancenet::audio
