// The C++ analysis against tools/audio_reference.py (numpy/scipy, written independently):
// the script's features for three committed 1.5 s signals are in tests/fixtures/audio.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

#include "dancenet/audio/features.hpp"
#include "dancenet/audio/io.hpp"

namespace dancenet::audio {
namespace {

struct Reference {
  int frames;
  std::vector<float> log_mel, features, onset;
};

Reference read_reference(const std::string& name) {
  std::ifstream in(std::string(DANCENET_TEST_DATA) + "/audio/" + name + ".json");
  auto j = nlohmann::json::parse(in);
  return {j["frames"], j["log_mel"], j["features"], j["onset"]};
}

// Largest |a − b| / max(floor, |b|) over a column range of T × D row-major data.
double max_rel_error(const Matrix& got, const std::vector<float>& want, int c0, int c1, double floor) {
  double worst = 0;
  for (int t = 0; t < got.rows(); ++t)
    for (int c = c0; c < c1; ++c) {
      double w = want[size_t(t) * got.cols() + c];
      worst = std::max(worst, std::abs(got(t, c) - w) / std::max(floor, std::abs(w)));
    }
  return worst;
}

class ReferenceTest : public testing::TestWithParam<std::string> {};

TEST_P(ReferenceTest, FeaturesMatchTheNumpyReference) {
  const std::string name = GetParam();
  Reference ref = read_reference(name);
  Analysis a = analyze(load_audio(std::string(DANCENET_TEST_DATA) + "/audio/" + name + ".wav").samples);
  ASSERT_EQ(a.num_frames(), ref.frames);
  ASSERT_EQ(ref.features.size(), size_t(ref.frames) * kFeatureDim);
  // Tolerances (relative, absolute below 1): float32 FFT and sums against float64 numpy.
  // Measured: ≤ 7e-6 on log-mel, ≤ 1e-4 on MFCC, ≤ 1e-5 on Δ/ΔΔ/onset, ≤ 5e-7 on
  // energy and chroma; the bounds leave room for other compilers' float rounding.
  double mel = max_rel_error(a.log_mel, ref.log_mel, 0, kMelBands, 1.0);
  double mfcc = max_rel_error(a.frames, ref.features, kMfccOffset, kMfccOffset + kMfcc, 1.0);
  double d1 = max_rel_error(a.frames, ref.features, kDeltaOffset, kDeltaOffset + kMfcc, 1.0);
  double d2 = max_rel_error(a.frames, ref.features, kDelta2Offset, kDelta2Offset + kMfcc, 1.0);
  double energy = max_rel_error(a.frames, ref.features, kEnergyOffset, kEnergyOffset + 1, 1.0);
  double chroma = max_rel_error(a.frames, ref.features, kChromaOffset, kChromaOffset + kChroma, 1.0);
  Matrix onset = Eigen::Map<const Matrix>(a.onset.data(), a.num_frames(), 1);
  double on = max_rel_error(onset, ref.onset, 0, 1, 1.0);
  std::printf("%s: log-mel %.2e  mfcc %.2e  d1 %.2e  d2 %.2e  energy %.2e  chroma %.2e  onset %.2e\n", name.c_str(),
              mel, mfcc, d1, d2, energy, chroma, on);
  EXPECT_LT(mel, 1e-4);
  EXPECT_LT(mfcc, 1e-3);
  EXPECT_LT(d1, 1e-4);
  EXPECT_LT(d2, 1e-4);
  EXPECT_LT(energy, 1e-5);
  EXPECT_LT(chroma, 1e-5);
  EXPECT_LT(on, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Signals, ReferenceTest, testing::Values("chirp_noise", "triads", "drums"));

}  // namespace
}  // namespace dancenet::audio
