// Normalisation statistics: per-dimension mean and standard deviation over many rows, and
// the standardisation that features go through before they reach the model.
#pragma once

#include "dancenet/data/cache.hpp"

#include <cstddef>

namespace dancenet::data {

// Accumulates rows of a fixed width in double precision (Welford), so the result does not
// depend on how rows are grouped into songs beyond floating-point rounding.
class StatsAccumulator {
 public:
  explicit StatsAccumulator(int dim);
  void add(const float* rows, size_t num_rows);  // rows: num_rows × dim, row-major
  size_t count() const { return count_; }
  // Mean and population std; a dimension whose std is below `min_std` (constant in the
  // data, e.g. a quaternion component that never moves) gets std 1 so standardising it
  // subtracts the mean without blowing up noise. No rows at all: mean 0, std 1.
  Stats finish(double min_std = 1e-4) const;

 private:
  int dim_;
  size_t count_ = 0;
  std::vector<double> mean_, m2_;
};

// x ← (x − mean) / std, for num_rows rows of stats.dim() values.
void standardize(float* rows, size_t num_rows, const Stats& stats);

}  // namespace dancenet::data
