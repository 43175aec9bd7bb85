// Per-channel standardisation of a stage's outputs and key poses (see normalisation.hpp).
#include "dancenet/model/normalisation.hpp"

#include <cmath>
#include <stdexcept>

namespace dancenet::model {

ChannelNorm ChannelNorm::identity(int channels) {
  return {std::vector<float>(channels, 0.0f), std::vector<float>(channels, 1.0f)};
}

ChannelNorm ChannelNorm::from_rows(const float* rows, size_t num_rows, int channels, double constant_below,
                                   double floor) {
  if (channels <= 0) throw std::runtime_error("channel statistics need a positive number of channels");
  std::vector<double> sum(channels, 0.0), sq(channels, 0.0);
  for (size_t r = 0; r < num_rows; ++r)
    for (int c = 0; c < channels; ++c) sum[c] += rows[r * channels + c];
  ChannelNorm n = identity(channels);
  if (num_rows == 0) return n;
  for (int c = 0; c < channels; ++c) sum[c] /= double(num_rows);
  // Two passes: the spread of a channel near a large mean (a knot time near 1/3) must not
  // drown in cancellation.
  for (size_t r = 0; r < num_rows; ++r)
    for (int c = 0; c < channels; ++c) {
      const double d = rows[r * channels + c] - sum[c];
      sq[c] += d * d;
    }
  for (int c = 0; c < channels; ++c) {
    const double sd = std::sqrt(sq[c] / double(num_rows));
    n.mean[c] = float(sum[c]);
    n.std[c] = sd < constant_below ? 0.0f : float(std::max(sd, floor));
  }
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
