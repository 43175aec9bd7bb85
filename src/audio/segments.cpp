// Beat- and interval-pooled features and their dataset statistics.
#include "dancenet/audio/segments.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dancenet/audio/features.hpp"

namespace dancenet::audio {
namespace {

int nearest_frame(double t, int T) { return std::clamp(int(std::lround(t / frame_time(1))), 0, T - 1); }

}  // namespace

Matrix beat_features(const Matrix& frames, const std::vector<double>& beats) {
  const int T = int(frames.rows()), L = int(beats.size());
  Matrix out = Matrix::Zero(L, frames.cols());
  if (T == 0) return out;
  const double half = kBeatWindowSeconds / 2, dt = frame_time(1);
  for (int i = 0; i < L; ++i) {
    int lo = std::max(0, int(std::ceil((beats[i] - half) / dt)));
    int hi = std::min(T - 1, int(std::floor((beats[i] + half) / dt)));
    double total = 0;
    for (int t = lo; t <= hi; ++t) {
      double w = 0.54 + 0.46 * std::cos(2 * M_PI * (frame_time(t) - beats[i]) / kBeatWindowSeconds);
      out.row(i) += float(w) * frames.row(t);
      total += w;
    }
    if (total > 0) out.row(i) /= float(total);
    else out.row(i) = frames.row(nearest_frame(beats[i], T));
  }
  return out;
}

Matrix interval_features(const Matrix& frames, const std::vector<double>& beats, int sub_windows) {
  if (sub_windows < 1) throw std::invalid_argument("interval_features: sub_windows must be >= 1");
  const int T = int(frames.rows()), D = int(frames.cols());
  const int M = std::max(0, int(beats.size()) - 1);
  Matrix out = Matrix::Zero(M, sub_windows * D);
  if (T == 0) return out;
  const double dt = frame_time(1);
  for (int i = 0; i < M; ++i) {
    const double span = (beats[i + 1] - beats[i]) / sub_windows;
    for (int s = 0; s < sub_windows; ++s) {
      const double a = beats[i] + s * span, b = a + span;
      int lo = std::max(0, int(std::ceil(a / dt))), hi = std::min(T - 1, int(std::ceil(b / dt)) - 1);
      auto block = out.block(i, s * D, 1, D);
      if (hi >= lo) {
        for (int t = lo; t <= hi; ++t) block += frames.row(t);
        block /= float(hi - lo + 1);
      } else {
        block = frames.row(nearest_frame(0.5 * (a + b), T));
      }
    }
  }
  return out;
}

}  // namespace dancenet::audio
