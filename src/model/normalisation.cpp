// Per-channel standardisation of a stage's outputs and key poses (see normalisation.hpp).
#include "dancenet/model/normalisation.hpp"

#include <algorithm>
#include <stdexcept>

namespace dancenet::model {

ChannelNorm ChannelNorm::identity(int channels) {
  return {std::vector<float>(channels, 0.0f), std::vector<float>(channels, 1.0f)};
}

ChannelNorm ChannelNorm::from_spread(std::vector<float> mean, const std::vector<float>& std, double constant_below,
                                     double floor) {
  if (mean.empty() || mean.size() != std.size())
    throw std::runtime_error("channel statistics need one mean and one std per channel");
  ChannelNorm n{std::move(mean), std::vector<float>(std.size())};
  for (size_t c = 0; c < std.size(); ++c)
    n.std[c] = std[c] < constant_below ? 0.0f : float(std::max(double(std[c]), floor));
  return n;
}

bool ChannelNorm::is_identity() const {
  for (int c = 0; c < channels(); ++c)
    if (mean[c] != 0.0f || std[c] != 1.0f) return false;
  return true;
}

int ChannelNorm::varying_channels() const {
  int n = 0;
  for (float s : std) n += s > 0.0f;
  return n;
}

void ChannelNorm::standardise(float* x, size_t num_rows) const {
  const int C = channels();
  for (size_t r = 0; r < num_rows; ++r)
    for (int c = 0; c < C; ++c) {
      float& v = x[r * C + c];
      v = std[c] > 0.0f ? (v - mean[c]) / std[c] : 0.0f;
    }
}

void ChannelNorm::restore(float* z, size_t num_rows) const {
  const int C = channels();
  for (size_t r = 0; r < num_rows; ++r)
    for (int c = 0; c < C; ++c) z[r * C + c] = mean[c] + std[c] * z[r * C + c];
}

std::vector<float> ChannelNorm::varying_mask() const {
  std::vector<float> m(std.size());
  for (size_t c = 0; c < std.size(); ++c) m[c] = std[c] > 0.0f ? 1.0f : 0.0f;
  return m;
}

}  // namespace dancenet::model
