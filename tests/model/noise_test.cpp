// The noise code: one draw per phrase, seeded; it changes the dance, and cached generation
// with a code equals the teacher-forced pass with the same code.
#include "dancenet/model/generate.hpp"
#include "dancenet/model/stage_model.hpp"

#include "dancenet/core/autograd.hpp"
#include "dancenet/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dancenet::model {
namespace {

ModelConfig with_noise(int dim) {
  ModelConfig c = ModelConfig::load(std::string(DANCENET_SOURCE_DIR) + "/configs/tiny.json");
  c.noise.dim = dim;
  c.noise.phrase_steps = 4;
  c.training.residual_knots = model::KeyLine::kNone;  // generate is compared with the decoder's own terms (model/key_line.hpp)
  return c;
}

TEST(PhraseNoise, OneCodePerPhraseAndPerSeed) {
  const Tensor z = phrase_noise(2, 10, 3, 4, 7);
  ASSERT_EQ(z.shape(), (core::Shape{2, 10, 3}));
  auto at = [&](int b, int t, int k) { return z.data()[(b * 10 + t) * 3 + k]; };
  for (int b = 0; b < 2; ++b)
    for (int t = 0; t < 10; ++t)
      for (int k = 0; k < 3; ++k) ASSERT_EQ(at(b, t, k), at(b, t - t % 4, k));  // constant within a phrase
  EXPECT_NE(at(0, 0, 0), at(0, 4, 0));  // a new code each phrase
  EXPECT_NE(at(0, 0, 0), at(1, 0, 0));  // and each sequence
  EXPECT_EQ(phrase_noise(2, 10, 3, 4, 7).to_vector(), z.to_vector());
  EXPECT_NE(phrase_noise(2, 10, 3, 4, 8).to_vector(), z.to_vector());
  EXPECT_THROW(phrase_noise(1, 5, 0, 4, 1), std::runtime_error);
}

TEST(PhraseNoise, TheCodeChangesTheDanceAndGenerationMatchesTheTeacherForcedPass) {
  for (int stage : {1, 2}) {
    StageModel m(with_noise(6), stage, 5);
    ASSERT_TRUE(m.generator_params.contains("s" + std::to_string(stage) + ".noise.proj.weight"));
    const StageDims sd = m.dims();
    core::Rng rng(3);
    const int L = 9;
    const Tensor music = rng.normal({1, L, sd.in_dim});
    const Tensor start = stage == 1 ? rng.normal({1, 24, 7}, 0.0f, 0.5f) : rng.normal({1, L + 1, 24, 7}, 0.0f, 0.5f);
    const Tensor z1 = phrase_noise(1, L, 6, 4, 1), z2 = phrase_noise(1, L, 6, 4, 2);
    const Generated a = generate(m, music, start, {}, z1), b = generate(m, music, start, {}, z2);
    double diff = 0;
    for (int64_t i = 0; i < a.output.numel(); ++i) diff = std::max(diff, double(std::abs(a.output.data()[i] - b.output.data()[i])));
    EXPECT_GT(diff, 1e-3) << "stage " << stage;
    core::NoGradGuard ng;
    const Tensor tf = m.forward(music, a.dec_in, {}, z1).fake;
    for (int64_t i = 0; i < tf.numel(); ++i) ASSERT_NEAR(tf.data()[i], a.output.data()[i], 1e-5f) << i;
    // No code is the zero code.
    const Tensor zero = Tensor::zeros({1, L, 6});
    EXPECT_EQ(generate(m, music, start).output.to_vector(), generate(m, music, start, {}, zero).output.to_vector());
    EXPECT_THROW(generate(m, music, start, {}, Tensor::zeros({1, L, 5})), std::runtime_error);
  }
}

}  // namespace
}  // namespace dancenet::model
