// A room's reverberation by convolution with decaying velvet noise (synth/reverb.hpp).
#include "dancenet/synth/reverb.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <utility>

namespace dancenet::synth {

void add_reverberation(std::vector<float>& x, int rate, double rt60, uint64_t seed) {
  if (!(rt60 > 0 && rt60 <= 10)) throw std::invalid_argument("add_reverberation: rt60 must be in (0, 10] s");
  if (rate <= 0) throw std::invalid_argument("add_reverberation: the sample rate must be positive");
  std::mt19937_64 rng(seed ^ 0x5eb0c1a5u);
  const int segment = std::max(1, rate / 1000);
  std::vector<std::pair<size_t, float>> taps;  // (delay in samples, gain)
  for (size_t start = segment; start < size_t(rt60 * rate); start += segment) {
    const size_t at = start + size_t(rng() % uint64_t(segment));
    const double decay = std::exp(-std::log(1000.0) * double(at) / (rt60 * rate));  // 60 dB at rt60
    taps.emplace_back(at, float((rng() & 1) ? decay : -decay));
  }
  std::vector<float> wet(x.size(), 0.0f);
  for (const auto& [at, gain] : taps)
    for (size_t k = at; k < x.size(); ++k) wet[k] += gain * x[k - at];
  double dry_energy = 0, wet_energy = 0;
  for (size_t k = 0; k < x.size(); ++k) dry_energy += double(x[k]) * x[k], wet_energy += double(wet[k]) * wet[k];
  const float scale = wet_energy > 0 ? float(std::sqrt(dry_energy / wet_energy)) : 0.0f;
  for (size_t k = 0; k < x.size(); ++k) x[k] += scale * wet[k];
}

}  // namespace dancenet::synth
