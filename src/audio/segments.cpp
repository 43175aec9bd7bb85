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

FeatureStats::FeatureStats(int dim) : mean_(dim, 0.0), m2_(dim, 0.0) {}

void FeatureStats::add(const Matrix& rows) {
  if (rows.rows() == 0) return;
  if (rows.cols() != dim())
    throw std::runtime_error("FeatureStats: rows have " + std::to_string(rows.cols()) + " columns, expected " +
                             std::to_string(dim()));
  FeatureStats batch(dim());
  batch.count_ = rows.rows();
  for (int c = 0; c < dim(); ++c) {
    double s = 0;
    for (Eigen::Index r = 0; r < rows.rows(); ++r) s += rows(r, c);
    const double m = s / double(rows.rows());
    double q = 0;
    for (Eigen::Index r = 0; r < rows.rows(); ++r) q += (rows(r, c) - m) * (rows(r, c) - m);
    batch.mean_[c] = m;
    batch.m2_[c] = q;
  }
  merge(batch);
}

void FeatureStats::merge(const FeatureStats& o) {
  if (o.count_ == 0) return;
  if (o.dim() != dim()) throw std::runtime_error("FeatureStats: merging stats of different dimensions");
  const double n = double(count_), m = double(o.count_), total = n + m;
  for (int c = 0; c < dim(); ++c) {
    const double d = o.mean_[c] - mean_[c];
    mean_[c] += d * m / total;
    m2_[c] += o.m2_[c] + d * d * n * m / total;
  }
  count_ += o.count_;
}

std::vector<float> FeatureStats::mean() const { return {mean_.begin(), mean_.end()}; }

std::vector<float> FeatureStats::std() const {
  std::vector<float> s(dim(), 1.0f);
  for (int c = 0; c < dim() && count_ > 0; ++c) {
    double v = std::sqrt(m2_[c] / double(count_));
    s[c] = v < 1e-6 ? 1.0f : float(v);
  }
  return s;
}

Matrix FeatureStats::standardize(const Matrix& rows) const {
  if (rows.cols() != dim())
    throw std::runtime_error("FeatureStats: rows have " + std::to_string(rows.cols()) + " columns, expected " +
                             std::to_string(dim()));
  Matrix out = rows;
  const auto m = mean(), s = std();
  for (int c = 0; c < dim(); ++c) out.col(c) = (out.col(c).array() - m[c]) / s[c];
  return out;
}

nlohmann::json FeatureStats::to_json() const {
  return {{"dim", dim()}, {"count", count_}, {"mean", mean_}, {"std", std()}, {"m2", m2_}};
}

FeatureStats FeatureStats::from_json(const nlohmann::json& j) {
  auto bad = [](const std::string& why) { throw std::runtime_error("feature statistics: " + why); };
  if (!j.is_object() || !j.contains("dim") || !j.contains("count") || !j.contains("mean") || !j.contains("m2"))
    bad("expected an object with dim, count, mean, m2");
  FeatureStats s;
  try {
    int dim = j.at("dim").get<int>();
    if (dim <= 0 || dim > 1 << 20) bad("dim " + std::to_string(dim) + " is out of range");
    s = FeatureStats(dim);
    s.count_ = j.at("count").get<long long>();
    s.mean_ = j.at("mean").get<std::vector<double>>();
    s.m2_ = j.at("m2").get<std::vector<double>>();
  } catch (const nlohmann::json::exception& e) {
    bad(std::string("malformed: ") + e.what());
  }
  if (s.count_ < 0) bad("negative count");
  if (int(s.mean_.size()) != int(s.m2_.size()) || s.mean_.empty() || int(s.mean_.size()) != j.at("dim").get<int>())
    bad("mean and m2 must both have dim entries");
  for (size_t c = 0; c < s.mean_.size(); ++c)
    if (!std::isfinite(s.mean_[c]) || !std::isfinite(s.m2_[c]) || s.m2_[c] < 0) bad("non-finite or negative entry");
  return s;
}

}  // namespace dancenet::audio
