// The per-channel standardisation a stage model works in: its outputs (and the fed-back
// outputs and key poses it reads) are z = (x − mean) / std of the training data, so that
// every pose parameter counts alike in the reconstruction loss and the discriminator, and
// channels that never change in the data (std 0: a knot time fixed at 1/3, a joint that is
// never moved) are exactly their constant once de-standardised, whatever the network says.
//
// A model trained on raw numbers (the reference's, models from before this existed) has the
// identity normalisation: mean 0, std 1 everywhere, and nothing changes.
#pragma once

#include <cstddef>
#include <vector>

namespace dancenet::model {

struct ChannelNorm {
  std::vector<float> mean, std;  // per channel; std 0 marks a constant channel

  static ChannelNorm identity(int channels);
  // From a per-channel mean and population std (e.g. data::StatsAccumulator::finish(0)): a
  // channel whose std is below `constant_below` gets std 0 (constant); any other std is
  // floored at `floor`, so a channel that barely moves is not blown up into noise.
  static ChannelNorm from_spread(std::vector<float> mean, const std::vector<float>& std,
                                 double constant_below = 1e-5, double floor = 1e-3);
  int channels() const { return static_cast<int>(mean.size()); }
  bool is_identity() const;
  bool is_constant(int c) const { return std[c] == 0.0f; }
  int varying_channels() const;  // channels with std > 0
  // x ← (x − mean) / std in place over num_rows rows (constant channels → 0).
  void standardise(float* x, size_t num_rows) const;
  // z ← mean + std · z in place (constant channels → their mean).
  void restore(float* z, size_t num_rows) const;
  // 1 for varying channels, 0 for constant ones.
  std::vector<float> varying_mask() const;
};

// What one stage standardises: its outputs (stage 1: key poses, 24×7; stage 2: curve numbers,
// 24×56) and, for stage 2, the key poses it reads at both ends of an interval (24×7).
struct StageNorm {
  ChannelNorm output;
  ChannelNorm key;  // stage 2 only (empty for stage 1, whose inputs are its outputs)
};

}  // namespace dancenet::model
