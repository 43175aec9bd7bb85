// Counter-based RNG (see rng.hpp): value k = SplitMix64 finaliser of (key + k·golden ratio).
#include "dancenet/core/rng.hpp"

#include "kernels.hpp"

#include <cmath>
#include <stdexcept>

namespace dancenet::core {
namespace {

inline uint64_t mix(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
inline uint64_t bits(uint64_t key, uint64_t k) { return mix(key + k * 0x9E3779B97F4A7C15ull); }
// 24 random bits → a float in [0, 1) (exactly representable, no rounding up to 1).
inline float unit(uint64_t x) { return static_cast<float>(x >> 40) * (1.0f / 16777216.0f); }
// Box–Muller from the two 32-bit halves of one hash: u1 in (0, 1], u2 in [0, 1).
inline float gauss(uint64_t x) {
  const double u1 = (static_cast<double>(x >> 32) + 1.0) * (1.0 / 4294967296.0);
  const double u2 = static_cast<double>(x & 0xffffffffull) * (1.0 / 4294967296.0);
  return static_cast<float>(std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2));
}

}  // namespace

Rng::Rng(uint64_t seed) : seed_(seed), key_(mix(seed ^ 0x6A09E667F3BCC909ull)) {}

uint64_t Rng::next_u64() { return bits(key_, counter_++); }
float Rng::uniform() { return unit(next_u64()); }
float Rng::normal() { return gauss(next_u64()); }

int64_t Rng::randint(int64_t n) {
  if (n <= 0) throw std::invalid_argument("Rng::randint: need n > 0, got " + std::to_string(n));
  return static_cast<int64_t>(next_u64() % static_cast<uint64_t>(n));
}

void Rng::fill_uniform(float* out, int64_t n, float lo, float hi) {
  const uint64_t key = key_, base = counter_;
  const float span = hi - lo;
  parallel_chunks(n, [&](int64_t s, int64_t e) {
    for (int64_t i = s; i < e; ++i) out[i] = lo + span * unit(bits(key, base + i));
  });
  counter_ += n;
}

void Rng::fill_normal(float* out, int64_t n, float mean, float stddev) {
  const uint64_t key = key_, base = counter_;
  parallel_chunks(n, [&](int64_t s, int64_t e) {
    for (int64_t i = s; i < e; ++i) out[i] = mean + stddev * gauss(bits(key, base + i));
  });
  counter_ += n;
}

Tensor Rng::uniform(const Shape& shape, float lo, float hi) {
  Tensor t = Tensor::empty(shape);
  fill_uniform(t.data(), t.numel(), lo, hi);
  return t;
}

Tensor Rng::normal(const Shape& shape, float mean, float stddev) {
  Tensor t = Tensor::empty(shape);
  fill_normal(t.data(), t.numel(), mean, stddev);
  return t;
}

}  // namespace dancenet::core
