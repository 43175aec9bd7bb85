// A model with a noise code (config "noise") dances a song differently for each seed even
// from one start pose, and seed 0 keeps the zero code.
#include "dancenet/generate/dance.hpp"
#include "dancenet/model/generate.hpp"
#include "dancenet/model/stage_model.hpp"

#include "dancenet/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dancenet::generate {
namespace {

TEST(NoiseSeed, TheSeedDrawsTheCodeAndZeroKeepsTheZeroCode) {
  model::ModelConfig cfg = model::ModelConfig::load(std::string(DANCENET_SOURCE_DIR) + "/configs/tiny.json");
  cfg.noise.dim = 4;
  const model::StageModel s1(cfg, 1, 2), s2(cfg, 2, 3);
  const model::FeatureStats f1{std::vector<float>(52, 0.0f), std::vector<float>(52, 1.0f)};
  const model::FeatureStats f2{std::vector<float>(208, 0.0f), std::vector<float>(208, 1.0f)};
  const DanceModel m{&s1, &s2, &f1, &f2, {}};
  core::Rng rng(1);
  const int L = 12;
  audio::Matrix beats(L, 52), intervals(L - 1, 208);
  for (int i = 0; i < beats.size(); ++i) beats.data()[i] = rng.normal();
  for (int i = 0; i < intervals.size(); ++i) intervals.data()[i] = rng.normal();
  DanceOptions opt;
  opt.start_pose = start_pose_for_seed(0);  // the same start pose for every seed
  auto keys = [&](uint64_t seed) {
    opt.seed = seed;
    return generate_key_poses(m, beats, opt);
  };
  auto distance = [](const std::vector<float>& a, const std::vector<float>& b) {
    double d = 0;
    for (size_t i = 0; i < a.size(); ++i) d = std::max(d, double(std::abs(a[i] - b[i])));
    return d;
  };
  EXPECT_GT(distance(keys(1), keys(2)), 1e-3);
  EXPECT_EQ(keys(1), keys(1));
  // Seed 0 is the zero code: the same as the model without a code input at all.
  const model::Tensor music = model::Tensor::from_vector(std::vector<float>(beats.data(), beats.data() + beats.size()), {1, L, 52});
  const std::vector<float> k0 = keys(0);
  std::vector<float> start(opt.start_pose->data(), opt.start_pose->data() + 168);
  const model::Tensor plain = model::generate(s1, music, model::Tensor::from_vector(start, {1, 24, 7})).output;
  for (int k : {0, 1, 2, 100, 7 * 23 + 1})  // positions: not renormalised like the quaternions
    EXPECT_NEAR(k0[k], plain.data()[k], 1e-5) << k;
  const auto c1 = generate_curves(m, intervals, k0.data(), 1), c2 = generate_curves(m, intervals, k0.data(), 2);
  EXPECT_GT(distance(c1, c2), 1e-3);
}

}  // namespace
}  // namespace dancenet::generate
