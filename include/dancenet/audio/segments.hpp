// Features pooled per beat (stage 1) and per beat interval (stage 2), and the dataset
// statistics that standardise them.
#pragma once

#include <nlohmann/json.hpp>

#include <vector>

#include "dancenet/audio/constants.hpp"
#include "dancenet/audio/filters.hpp"

namespace dancenet::audio {

inline constexpr double kBeatWindowSeconds = 0.5;  // Hamming window centred on each beat
inline constexpr int kDefaultSubWindows = 4;        // S, sub-windows per beat interval

// Per-beat features, L × D for L beats (D = frames.cols(), 52 for frame features): the
// frames within ±0.25 s of each beat, weighted by a Hamming window over that span
// (0.54 + 0.46·cos(2π·(t_frame − t_beat)/0.5 s)) and averaged (weights sum to 1). A beat
// with no frame in its window (beyond the end) takes the nearest frame.
Matrix beat_features(const Matrix& frames, const std::vector<double>& beats);

// Per-interval features, M × (S·D) for the M = L−1 intervals between consecutive beats:
// [b_i, b_{i+1}) is split into S equal sub-windows, the frames whose centre falls in each
// are averaged (an empty sub-window takes the frame nearest its centre), and the S means
// are concatenated in time order. Fewer than 2 beats: 0 × (S·D).
Matrix interval_features(const Matrix& frames, const std::vector<double>& beats,
                         int sub_windows = kDefaultSubWindows);

// Mean and standard deviation of each column over a dataset's feature rows, for
// standardising model inputs: x' = (x − mean) / std. Accumulated in double precision
// (Chan's parallel update), so rows can be added song by song.
class FeatureStats {
 public:
  FeatureStats() = default;
  explicit FeatureStats(int dim);

  void add(const Matrix& rows);     // rows.cols() must equal dim()
  void merge(const FeatureStats& other);
  int dim() const { return int(mean_.size()); }
  long long count() const { return count_; }
  std::vector<float> mean() const;
  // Population standard deviation; columns with std < 1e-6 report 1 so that constant
  // columns pass through standardisation unchanged.
  std::vector<float> std() const;
  Matrix standardize(const Matrix& rows) const;

  // {"dim", "count", "mean": [...], "std": [...], "m2": [...]}; from_json checks shapes
  // and finiteness and throws std::runtime_error naming the problem.
  nlohmann::json to_json() const;
  static FeatureStats from_json(const nlohmann::json& j);

 private:
  long long count_ = 0;
  std::vector<double> mean_, m2_;
};

}  // namespace dancenet::audio
