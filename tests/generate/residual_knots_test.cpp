// A stage-2 model of the "residual_knots" representation predicts its curve numbers relative
// to a line through the key poses (straight or the spline); generate_curves turns them back
// into absolute numbers.
#include "dancenet/data/cache.hpp"
#include "dancenet/generate/dance.hpp"
#include "dancenet/model/config.hpp"
#include "dancenet/model/stage_model.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace dancenet::generate {
namespace {

// Curve numbers from a stage-2 model whose weights are all zero (so it predicts zeros), with
// the representation on or off.
std::vector<float> zero_model_curves(model::KeyLine residual, const std::vector<float>& keys, int M) {
  model::ModelConfig cfg = model::ModelConfig::load(std::string(DANCENET_SOURCE_DIR) + "/configs/tiny.json");
  cfg.training.residual_knots = residual;
  model::StageModel s2(cfg, 2, 2);
  for (core::Tensor t : s2.generator_params.tensors()) std::fill_n(t.data(), t.numel(), 0.0f);  // handles share storage
  const int in = cfg.dims(2).in_dim;
  const model::FeatureStats st{std::vector<float>(in, 0.0f), std::vector<float>(in, 1.0f)};
  const DanceModel m{nullptr, &s2, nullptr, &st, {}};
  return generate_curves(m, audio::Matrix::Ones(M, in), keys.data());
}

TEST(ResidualKnots, GenerationAddsTheKeyPosesLineBack) {
  constexpr int M = 4;
  std::mt19937 gen(2);
  std::normal_distribution<float> n(0.0f, 1.0f);
  std::vector<float> keys(size_t(M + 1) * data::kPoseDim);
  for (float& k : keys) k = n(gen);
  const std::vector<float> plain = zero_model_curves(model::KeyLine::kNone, keys, M),
                           relative = zero_model_curves(model::KeyLine::kStraight, keys, M);
  for (int m = 0; m < M; ++m)
    for (int c = 0; c < data::kPoseDim; ++c) {
      const float a = keys[size_t(m) * data::kPoseDim + c], d = keys[size_t(m + 1) * data::kPoseDim + c] - a;
      const float* p = plain.data() + (size_t(m) * data::kPoseDim + c) * data::kCurveParams;
      const float* r = relative.data() + (size_t(m) * data::kPoseDim + c) * data::kCurveParams;
      // Zeros as predicted: knot times 0 in both; absolute values and slopes 0 without the
      // representation, the line's (value a at u = 0, slope b − a) with it.
      ASSERT_EQ(p[1], 0.0f);
      ASSERT_NEAR(r[1], a, 1e-5f) << m << " " << c;
      ASSERT_NEAR(r[3], a, 1e-5f);
      for (int s = 4; s < 8; ++s) ASSERT_NEAR(r[s], d, 1e-5f);
    }
}

TEST(ResidualKnots, GenerationAddsTheKeyPosesSplineBack) {
  constexpr int M = 4, P = data::kPoseDim;
  std::mt19937 gen(3);
  std::normal_distribution<float> n(0.0f, 1.0f);
  std::vector<float> keys(size_t(M + 1) * P);
  for (float& k : keys) k = n(gen);
  const std::vector<float> spline = zero_model_curves(model::KeyLine::kSpline, keys, M);
  for (int m = 0; m < M; ++m)
    for (int c = 0; c < P; ++c) {
      auto key = [&](int i) { return keys[size_t(i) * P + c]; };
      // Zeros as predicted put both inner knots at u = 0, where the spline has the key value
      // and its start slope; it ends with the slope at the next key pose: central
      // differences of the key poses, the key-to-key slope at the song's ends.
      const float ta = m > 0 ? 0.5f * (key(m + 1) - key(m - 1)) : key(m + 1) - key(m);
      const float tb = m + 1 < M ? 0.5f * (key(m + 2) - key(m)) : key(m + 1) - key(m);
      const float* r = spline.data() + (size_t(m) * P + c) * data::kCurveParams;
      ASSERT_NEAR(r[1], key(m), 1e-5f) << m << " " << c;
      ASSERT_NEAR(r[3], key(m), 1e-5f);
      for (int s = 4; s < 7; ++s) ASSERT_NEAR(r[s], ta, 1e-5f) << m << " " << c << " " << s;
      ASSERT_NEAR(r[7], tb, 1e-5f);
    }
}

}  // namespace
}  // namespace dancenet::generate
