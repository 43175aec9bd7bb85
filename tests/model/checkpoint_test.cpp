// Checkpoints: round trip of both stages with statistics, the reference's exported
// weights, and clear errors for bad files.
#include "dancenet/model/checkpoint.hpp"

#include "dancenet/core/autograd.hpp"
#include "dancenet/core/rng.hpp"
#include "dancenet/core/safetensors.hpp"

#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace dancenet::model {
namespace {

ModelConfig tiny() { return ModelConfig::load(std::string(DANCENET_SOURCE_DIR) + "/configs/tiny.json"); }

void expect_same_params(const core::ParameterStore& a, const core::ParameterStore& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    const auto& [na, ta] = a.items()[i];
    const auto& [nb, tb] = b.items()[i];
    ASSERT_EQ(na, nb);
    ASSERT_EQ(ta.to_vector(), tb.to_vector()) << na;
  }
}

TEST(Checkpoint, RoundTripsBothStagesWithFeatureStatistics) {
  const test::TempDir tmp;
  const std::string path = tmp.file("ck_roundtrip.safetensors");
  StageModel s1(tiny(), 1, 11), s2(tiny(), 2, 12);
  FeatureStats st1{std::vector<float>(52, 0.5f), std::vector<float>(52, 2.0f)};
  save_checkpoint(path, {&s1, &s2}, {{1, st1}}, {{"step", "1234"}});
  Checkpoint ck = load_checkpoint(path);
  ASSERT_TRUE(ck.stage1 && ck.stage2);
  EXPECT_TRUE(ck.has_discriminator);
  expect_same_params(ck.stage1->generator_params, s1.generator_params);
  expect_same_params(ck.stage2->discriminator_params, s2.discriminator_params);
  EXPECT_EQ(ck.feature_stats.at(1).stddev, st1.stddev);
  EXPECT_EQ(ck.feature_stats.count(2), 0u);
  EXPECT_EQ(ck.metadata.at("step"), "1234");
  EXPECT_EQ(ck.metadata.at("format"), kCheckpointFormat);
  core::NoGradGuard ng;
  core::Rng rng(1);
  const Tensor music = rng.normal({1, 5, 52}), dec = rng.normal({1, 5, 24, 7});
  EXPECT_EQ(ck.stage(1).forward(music, dec).fake.to_vector(), s1.forward(music, dec).fake.to_vector());
}

TEST(Checkpoint, LoadsTheReferenceExportedWeights) {
  Checkpoint ck = load_checkpoint(std::string(DANCENET_TEST_DATA) + "/model/tiny-s2/weights.safetensors");
  EXPECT_FALSE(ck.stage1);
  ASSERT_TRUE(ck.stage2);
  EXPECT_TRUE(ck.has_discriminator);
  EXPECT_THROW(ck.stage(1), std::runtime_error);
}

TEST(Checkpoint, BadFilesGiveClearErrors) {
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  EXPECT_THROW(load_checkpoint(dir + "/does_not_exist.safetensors"), std::runtime_error);
  // a valid safetensors file that is no checkpoint
  core::write_safetensors(dir + "/plain.safetensors", {{"x", Tensor::zeros({2})}});
  EXPECT_TRUE(test::throws_one_clear_line([&] { load_checkpoint(dir + "/plain.safetensors"); },
                                          dir + "/plain.safetensors", "no config"));
  // a checkpoint with a parameter missing
  StageModel s1(tiny(), 1);
  std::map<std::string, Tensor> t;
  for (const auto& [n, v] : s1.generator_params.items()) t[n] = v.detach();
  t.erase("s1.decoder.head.bias");
  core::write_safetensors(dir + "/missing.safetensors", t, {{"config", tiny().json.dump()}, {"stage", "1"}});
  EXPECT_TRUE(test::throws_one_clear_line([&] { load_checkpoint(dir + "/missing.safetensors"); },
                                          dir + "/missing.safetensors", "s1.decoder.head.bias"));
  // NaN weights
  t["s1.decoder.head.bias"] = Tensor::full({24, 7}, NAN);
  core::write_safetensors(dir + "/nan.safetensors", t, {{"config", tiny().json.dump()}, {"stage", "1"}});
  EXPECT_THROW(load_checkpoint(dir + "/nan.safetensors"), std::runtime_error);
  // statistics of the wrong width are refused on save
  EXPECT_THROW(save_checkpoint(dir + "/x.safetensors", {&s1}, {{1, FeatureStats{{1.0f}, {1.0f}}}}), std::runtime_error);
  // truncated file
  const std::string good = dir + "/good.safetensors";
  save_checkpoint(good, {&s1});
  const auto size = std::filesystem::file_size(good);
  std::filesystem::resize_file(good, size / 2);
  EXPECT_THROW(load_checkpoint(good), std::runtime_error);
}

}  // namespace
}  // namespace dancenet::model
