// Seedable, deterministic random numbers for initialisation, dropout and data shuffling.
//
// Counter-based: the k-th number drawn from a generator is a hash of (seed, k), so a fill of
// n numbers can be computed in any order and on any number of threads and still give the
// same values; the same seed gives the same sequence on every run and machine (integer
// arithmetic plus IEEE float, no platform RNG).
#pragma once

#include "dancenet/core/tensor.hpp"

#include <cstdint>

namespace dancenet::core {

class Rng {
 public:
  explicit Rng(uint64_t seed = 0);

  uint64_t next_u64();         // 64 random bits
  float uniform();             // [0, 1)
  float normal();              // N(0, 1)
  int64_t randint(int64_t n);  // [0, n), n > 0

  // Fill n values; each consumes one counter step per value, in index order.
  void fill_uniform(float* out, int64_t n, float lo = 0.0f, float hi = 1.0f);
  void fill_normal(float* out, int64_t n, float mean = 0.0f, float stddev = 1.0f);
  Tensor uniform(const Shape& shape, float lo = 0.0f, float hi = 1.0f);
  Tensor normal(const Shape& shape, float mean = 0.0f, float stddev = 1.0f);

  // Moves past the next n numbers without drawing them (free: the numbers are counter-based),
  // e.g. to draw only some rows of a tensor that would be filled in one go.
  void skip(uint64_t n) { counter_ += n; }

  uint64_t seed() const { return seed_; }
  uint64_t counter() const { return counter_; }  // how many numbers were drawn so far

 private:
  uint64_t seed_;
  uint64_t key_;
  uint64_t counter_ = 0;
};

}  // namespace dancenet::core
