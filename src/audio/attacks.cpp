// The beats' offset from the notes' attacks (attacks.hpp).
#include "dancenet/audio/attacks.hpp"

#include <algorithm>
#include <cmath>

#include "dancenet/audio/constants.hpp"
#include "dancenet/audio/features.hpp"

namespace dancenet::audio {

double attack_latency(const std::vector<float>& block_energy, const std::vector<double>& beats) {
  constexpr int kWindowBlocks = 4;  // 256 samples, 11.6 ms
  constexpr double kBefore = 0.08, kAfter = 0.03;
  const int n = int(block_energy.size()) - kWindowBlocks + 1;
  if (n < 2) return 0.0;
  // log energy of window j (blocks j .. j+3); its rise to window j+1 is block j+4 coming in,
  // timed at that block's centre.
  std::vector<float> level(n);
  double sum = 0;
  for (int i = 0; i < kWindowBlocks; ++i) sum += block_energy[i];
  for (int j = 0; j < n; ++j) {
    if (j > 0) sum += double(block_energy[j + kWindowBlocks - 1]) - block_energy[j - 1];
    level[j] = float(10.0 * std::log10(1e-10 + std::max(0.0, sum) / (kWindowBlocks * kEnergyBlock)));
  }
  const double block_s = double(kEnergyBlock) / kSampleRate;
  auto rise_time = [&](int j) { return (j + kWindowBlocks + 0.5) * block_s; };
  std::vector<double> offsets;
  for (double b : beats) {
    const int lo = std::max(0, int(std::ceil((b - kBefore) / block_s - kWindowBlocks - 0.5)));
    const int hi = std::min(n - 2, int(std::floor((b + kAfter) / block_s - kWindowBlocks - 0.5)));
    int best = -1;
    float steepest = 0;
    for (int j = lo; j <= hi; ++j)
      if (level[j + 1] - level[j] > steepest) steepest = level[j + 1] - level[j], best = j;
    if (best >= 0) offsets.push_back(rise_time(best) - b);
  }
  if (offsets.size() < 8) return 0.0;
  std::nth_element(offsets.begin(), offsets.begin() + offsets.size() / 2, offsets.end());
  return offsets[offsets.size() / 2];
}

}  // namespace dancenet::audio
