// Mean/std accumulation and standardisation (see stats.hpp).
#include "dancenet/data/stats.hpp"

#include <cmath>
#include <stdexcept>

namespace dancenet::data {

StatsAccumulator::StatsAccumulator(int dim) : dim_(dim), mean_(dim, 0.0), m2_(dim, 0.0) {
  if (dim <= 0) throw std::runtime_error("statistics need a positive dimension");
}

void StatsAccumulator::add(const float* rows, size_t num_rows) {
  for (size_t r = 0; r < num_rows; ++r) {
    ++count_;
    const float* x = rows + r * dim_;
    for (int i = 0; i < dim_; ++i) {
      const double d = x[i] - mean_[i];
      mean_[i] += d / count_;
      m2_[i] += d * (x[i] - mean_[i]);
    }
  }
}

Stats StatsAccumulator::finish(double min_std) const {
  Stats s;
  s.mean.resize(dim_);
  s.std.resize(dim_);
  for (int i = 0; i < dim_; ++i) {
    const double sd = count_ ? std::sqrt(m2_[i] / count_) : 0.0;
    s.mean[i] = static_cast<float>(count_ ? mean_[i] : 0.0);
    s.std[i] = static_cast<float>(sd >= min_std ? sd : 1.0);
  }
  return s;
}

void standardize(float* rows, size_t num_rows, const Stats& stats) {
  const int dim = stats.dim();
  for (size_t r = 0; r < num_rows; ++r)
    for (int i = 0; i < dim; ++i) rows[r * dim + i] = (rows[r * dim + i] - stats.mean[i]) / stats.std[i];
}

}  // namespace dancenet::data
