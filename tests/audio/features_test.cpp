// Analytic checks of the frame features: pitch classes of known tones, silence, framing,
// streaming equivalence, the filterbanks and the Savitzky–Golay deltas.
#include "dancenet/audio/features.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

namespace dancenet::audio {
namespace {

std::vector<float> tones(const std::vector<double>& freqs, double seconds) {
  std::vector<float> x(size_t(seconds * kSampleRate), 0.0f);
  for (size_t i = 0; i < x.size(); ++i)
    for (double f : freqs) x[i] += float(0.2 * std::sin(2 * M_PI * f * i / kSampleRate));
  return x;
}

// Mean chroma over the middle frames (away from the zero-padded edges).
std::vector<double> mean_chroma(const Analysis& a) {
  std::vector<double> c(kChroma, 0.0);
  int n = 0;
  for (int t = 5; t < a.num_frames() - 5; ++t, ++n)
    for (int k = 0; k < kChroma; ++k) c[k] += a.frames(t, kChromaOffset + k);
  for (double& v : c) v /= n;
  return c;
}

double midi_hz(int note) { return 440.0 * std::pow(2.0, (note - 69) / 12.0); }

TEST(Features, FrameCountAndCentring) {
  for (size_t n : {1ul, 511ul, 512ul, 513ul, 22050ul}) {
    Analysis a = analyze(std::vector<float>(n, 0.0f));
    EXPECT_EQ(a.num_frames(), int(1 + n / kHop)) << n;
    EXPECT_EQ(a.frames.cols(), kFeatureDim);
    EXPECT_EQ(int(a.onset.size()), a.num_frames());
  }
  EXPECT_NEAR(frame_time(43), 43 * 512.0 / 22050.0, 1e-12);
}

TEST(Features, A440PeaksInChromaA) {
  auto c = mean_chroma(analyze(tones({440.0}, 1.0)));
  EXPECT_EQ(std::max_element(c.begin(), c.end()) - c.begin(), 9);  // C=0 ... A=9
  EXPECT_GT(c[9], 0.99);
  for (int k : {0, 2, 4, 5, 7}) EXPECT_LT(c[k], 0.3) << k;
}

TEST(Features, CMajorTriadLightsCEAndG) {
  auto c = mean_chroma(analyze(tones({midi_hz(60), midi_hz(64), midi_hz(67)}, 1.0)));
  std::vector<int> order(kChroma);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return c[a] > c[b]; });
  std::vector<int> top(order.begin(), order.begin() + 3);
  std::sort(top.begin(), top.end());
  EXPECT_EQ(top, (std::vector<int>{0, 4, 7}));
  EXPECT_LT(c[order[3]], 0.6 * c[order[2]]);
}

TEST(Features, SilenceGivesFiniteFeatures) {
  Analysis a = analyze(std::vector<float>(kSampleRate, 0.0f));
  for (Eigen::Index i = 0; i < a.frames.size(); ++i) ASSERT_TRUE(std::isfinite(a.frames.data()[i]));
  for (float o : a.onset) EXPECT_EQ(o, 0.0f);
  EXPECT_NEAR(a.frames(3, kEnergyOffset), std::log(1e-10), 1e-3);
  EXPECT_NEAR(a.log_mel(3, 0), -100.0, 1e-3);  // 10·log10(1e-10)
  for (int k = 0; k < kChroma; ++k) EXPECT_EQ(a.frames(3, kChromaOffset + k), 0.0f);
}

TEST(Features, EightyDecibelFloorBelowThePeak) {
  auto x = tones({1000.0}, 0.5);
  x.resize(x.size() * 2, 0.0f);  // then silence
  Analysis a = analyze(x);
  float peak = a.log_mel.maxCoeff(), low = a.log_mel.minCoeff();
  EXPECT_NEAR(peak - low, 80.0f, 1e-3);
}

TEST(Features, StreamingInPiecesEqualsWholeSignal) {
  std::mt19937 rng(3);
  std::normal_distribution<float> n(0.0f, 0.1f);
  std::vector<float> x(3 * kSampleRate + 123);
  for (float& v : x) v = n(rng);
  Analysis whole = analyze(x);
  FrameAnalyzer fa;
  for (size_t i = 0; i < x.size();) {
    size_t k = std::min(x.size() - i, size_t(1 + rng() % 5000));
    fa.push(x.data() + i, k);
    i += k;
  }
  Analysis parts = fa.finish();
  ASSERT_EQ(parts.num_frames(), whole.num_frames());
  EXPECT_EQ((parts.frames - whole.frames).cwiseAbs().maxCoeff(), 0.0f);
  EXPECT_EQ(parts.onset, whole.onset);
}

TEST(Features, NonFiniteSamplesAreRefused) {
  std::vector<float> x(1000, 0.1f);
  x[700] = std::nanf("");
  EXPECT_THROW(analyze(x), std::runtime_error);
}

TEST(Features, MelFilterbankIsSlaneyNormalised) {
  Matrix fb = mel_filterbank(kMelBands, kSampleRate, kNfft);
  ASSERT_EQ(fb.rows(), kMelBands);
  ASSERT_EQ(fb.cols(), kBins);
  EXPECT_NEAR(hz_to_mel(1000.0), 15.0, 1e-12);
  EXPECT_NEAR(mel_to_hz(hz_to_mel(3456.0)), 3456.0, 1e-9);
  const double df = double(kSampleRate) / kNfft;
  for (int m = 0; m < kMelBands; ++m) {
    // Triangles of height 2/(f_hi − f_lo) have unit area in Hz: Σ w·df ≈ 1.
    EXPECT_NEAR(fb.row(m).sum() * df, 1.0, m < 3 ? 0.35 : 0.05) << m;
    EXPECT_GE(fb.row(m).minCoeff(), 0.0f);
  }
}

TEST(Features, DeltasAreSavitzkyGolayDerivatives) {
  // Rows t: x = 2t + 0.5 t² → first derivative 2 + t, second derivative 1 everywhere
  // for a quadratic fitted exactly (order 2); order 1's linear fit recovers the slope at
  // interior frames.
  const int T = 30;
  Matrix x(T, 1);
  for (int t = 0; t < T; ++t) x(t, 0) = float(2 * t + 0.5 * t * t);
  Matrix d1 = delta(x, 1), d2 = delta(x, 2);
  for (int t = 4; t < T - 4; ++t) EXPECT_NEAR(d1(t, 0), 2 + t, 1e-3) << t;
  for (int t = 0; t < T; ++t) EXPECT_NEAR(d2(t, 0), 1.0, 1e-3) << t;
  EXPECT_NEAR(d1(0, 0), d1(4, 0), 1e-4);  // edges: the first window's fit
  EXPECT_NEAR(d1(T - 1, 0), d1(T - 5, 0), 1e-4);
  Matrix few(2, 1);
  few << 1, 3;
  EXPECT_NEAR(delta(few, 1)(0, 0), 2.0, 1e-6);
  EXPECT_EQ(delta(few, 2)(0, 0), 0.0f);
  EXPECT_THROW(delta(x, 3), std::invalid_argument);
}

TEST(Features, OnsetEnvelopePeaksAtTheOnset) {
  std::vector<float> x(2 * kSampleRate, 0.0f);
  const size_t at = kSampleRate;  // a click-like noise burst at 1.0 s
  std::mt19937 rng(5);
  std::normal_distribution<float> n(0.0f, 0.3f);
  for (size_t i = at; i < at + 2000; ++i) x[i] = n(rng) * std::exp(-float(i - at) / 400.0f);
  Analysis a = analyze(x);
  int peak = int(std::max_element(a.onset.begin(), a.onset.end()) - a.onset.begin());
  EXPECT_NEAR(frame_time(peak), 1.0, 0.035);
}

// Every band count of onset_strengths, in dB and in magnitude, against the definition
// written out: the mean over bands [0, B) of the positive rise from frame t − 2 to t − 1.
TEST(Features, OnsetEnvelopesOfEveryWidthFollowTheDefinition) {
  std::vector<float> x = tones({110.0, 440.0}, 2.0);
  for (size_t i = kSampleRate; i < kSampleRate + 3000; ++i) x[i] += 0.5f * std::sin(float(i) * 0.9f) * std::exp(-float(i - kSampleRate) / 500.0f);
  const Analysis a = analyze(x);
  const std::vector<int> widths = {0, kAccentBands, 2, 1};
  for (OnsetScale scale : {OnsetScale::kDecibel, OnsetScale::kMagnitude}) {
    const auto level = [&](int t, int m) {
      return scale == OnsetScale::kMagnitude ? std::pow(10.0, a.log_mel(t, m) / 20.0) : double(a.log_mel(t, m));
    };
    const std::vector<std::vector<float>> envelopes = onset_strengths(a.log_mel, widths, scale);
    ASSERT_EQ(envelopes.size(), widths.size());
    for (size_t k = 0; k < widths.size(); ++k) {
      const int B = widths[k] > 0 ? widths[k] : kMelBands;
      ASSERT_EQ(int(envelopes[k].size()), a.num_frames());
      EXPECT_EQ(envelopes[k], onset_strength(a.log_mel, widths[k], scale)) << B << " bands";
      double peak = 0;
      for (float v : envelopes[k]) peak = std::max(peak, double(v));
      for (int t = 0; t < a.num_frames(); ++t) {
        double want = 0;
        if (t >= 2)
          for (int m = 0; m < B; ++m) want += std::max(0.0, level(t - 1, m) - level(t - 2, m)) / B;
        ASSERT_NEAR(envelopes[k][t], want, 1e-4 * peak + 1e-6) << B << " bands, frame " << t;
      }
    }
  }
  EXPECT_EQ(a.onset, onset_strength(a.log_mel));
  EXPECT_EQ(a.accent, onset_strength(a.log_mel, kAccentBands));
}

}  // namespace
}  // namespace dancenet::audio
