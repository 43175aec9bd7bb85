// The velvet-noise reverberation: an impulse's tail decays 60 dB over RT60 and ends there,
// carries the dry sound's energy, is the same for a seed, and bad arguments are refused.
#include "dancenet/synth/reverb.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace dancenet::synth {
namespace {

constexpr int kRate = 22050;

std::vector<float> impulse_response(double rt60, uint64_t seed) {
  std::vector<float> x(2 * kRate, 0.0f);
  x[0] = 1.0f;
  add_reverberation(x, kRate, rt60, seed);
  return x;
}

double energy(const std::vector<float>& x, double from_s, double to_s) {
  double e = 0;
  for (size_t k = size_t(from_s * kRate); k < size_t(to_s * kRate); ++k) e += double(x[k]) * x[k];
  return e;
}

TEST(Reverb, AnImpulsesTailDecays60DbOverRt60AndCarriesItsEnergy) {
  for (double rt60 : {0.5, 1.2}) {
    const std::vector<float> h = impulse_response(rt60, 7);
    EXPECT_EQ(h[0], 1.0f);  // the dry sound itself
    EXPECT_NEAR(energy(h, 1.0 / kRate, 2.0), 1.0, 1e-3) << "the tail's energy is the dry sound's";
    // Energy in 50 ms windows a quarter and three quarters of RT60 in: 30 dB apart.
    const double drop_db = 10 * std::log10(energy(h, 0.25 * rt60, 0.25 * rt60 + 0.05) / energy(h, 0.75 * rt60, 0.75 * rt60 + 0.05));
    EXPECT_NEAR(drop_db, 30.0, 3.0) << "RT60 " << rt60;
    EXPECT_EQ(energy(h, rt60 + 0.002, 2.0), 0.0) << "the tail ends at RT60";
  }
}

TEST(Reverb, TheSameSeedGivesTheSameTail) {
  EXPECT_EQ(impulse_response(0.8, 3), impulse_response(0.8, 3));
  EXPECT_NE(impulse_response(0.8, 3), impulse_response(0.8, 4));
}

TEST(Reverb, RefusesBadArguments) {
  std::vector<float> x(100, 0.5f);
  for (double rt60 : {0.0, -1.0, 10.5, double(NAN)}) EXPECT_THROW(add_reverberation(x, kRate, rt60, 1), std::invalid_argument) << rt60;
  EXPECT_THROW(add_reverberation(x, 0, 1.0, 1), std::invalid_argument);
  EXPECT_EQ(x, std::vector<float>(100, 0.5f));
}

}  // namespace
}  // namespace dancenet::synth
