// Behaviour of the assembled model: parameter counts, causality, LLA window boundaries,
// padding masks, cached generation against the teacher-forced pass, and end-to-end finite
// differences on a few parameters.
#include "dancenet/model/key_line.hpp"
#include "dancenet/model/discriminator.hpp"
#include "dancenet/model/generate.hpp"
#include "dancenet/model/ops.hpp"
#include "dancenet/model/stage_model.hpp"

#include "dancenet/core/autograd.hpp"
#include "dancenet/core/rng.hpp"

#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <utility>
#include <vector>

namespace dancenet::model {
namespace {

// The shipped sizes with the paper's discriminator: these tests are about the reference's
// architecture (motion_discriminator_test.cpp has the other kind).
ModelConfig config(const std::string& name) {
  ModelConfig c = ModelConfig::load(std::string(DANCENET_SOURCE_DIR) + "/configs/" + name + ".json");
  c.disc_kind = ModelConfig::DiscKind::kPaper;
  return c;
}

Tensor randn(core::Rng& rng, const core::Shape& s, float scale = 1.0f) { return rng.normal(s, 0.0f, scale); }

float max_abs_diff(const float* a, const float* b, int64_t n) {
  float m = 0;
  for (int64_t i = 0; i < n; ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

// Rows [t0, t1) of step-major [B, L, ...] tensors, sequence b.
float step_diff(const Tensor& a, const Tensor& b, int seq, int t0, int t1) {
  const int64_t L = a.dim(1), step = a.numel() / (a.dim(0) * L);
  return max_abs_diff(a.data() + (seq * L + t0) * step, b.data() + (seq * L + t0) * step, (t1 - t0) * step);
}

TEST(StageModel, ParameterCountsMatchTheReference) {
  // The PyTorch reference's parameter table ("Configs" in its README; not in this repository).
  const struct { const char* cfg; int stage; int64_t g, d; } expect[] = {
      {"tiny", 1, 42776, 13857},        {"tiny", 2, 70448, 51489},
      {"small", 1, 1541432, 536833},    {"small", 2, 1648592, 837889}};
  for (const auto& e : expect) {
    StageModel m(config(e.cfg), e.stage);
    EXPECT_EQ(m.generator_params.numel(), e.g) << e.cfg << " s" << e.stage;
    EXPECT_EQ(m.discriminator_params.numel(), e.d) << e.cfg << " s" << e.stage;
  }
  StageModel m(config("tiny"), 1);
  EXPECT_TRUE(m.generator_params.contains("s1.decoder.layers.0.self_attn.kernel"));
  EXPECT_TRUE(m.discriminator_params.contains("s1.disc.head.2.bias"));
}

TEST(StageModel, NoInformationFlowsFromLaterDecoderInputsToEarlierOutputs) {
  core::NoGradGuard ng;
  StageModel m(config("tiny"), 1, 3);
  core::Rng rng(1);
  const int L = 30, t0 = 20;
  Tensor music = randn(rng, {1, L, 52}), dec = randn(rng, {1, L, 24, 7});
  const Tensor a = m.forward(music, dec).fake;
  Tensor dec2 = dec.clone();
  for (int i = 0; i < 24 * 7; ++i) dec2.data()[t0 * 24 * 7 + i] += 1.0f;
  const Tensor b = m.forward(music, dec2).fake;
  EXPECT_EQ(step_diff(a, b, 0, 0, t0), 0.0f);
  EXPECT_GT(step_diff(a, b, 0, t0, t0 + 1), 1e-4f);
}

TEST(StageModel, CrossAttentionSeesOnlyTheWindow) {
  // Perturbing memory step p changes no output before p − R (self-attention is causal, the
  // cross window of t reaches p only when t ≥ p − R) and changes step p − R itself.
  core::NoGradGuard ng;
  StageModel m(config("tiny"), 1, 4);
  core::Rng rng(2);
  const int L = 40, p = 30, R = 8;
  Tensor music = randn(rng, {1, L, 52}), dec = randn(rng, {1, L, 24, 7});
  const Tensor mem = m.decoder.project_memory(m.encoder.forward(music));
  Tensor mem2 = mem.clone();  // [J, L, D]
  for (int j = 0; j < 24; ++j)
    for (int d = 0; d < 8; ++d) mem2.data()[(j * L + p) * 8 + d] += 1.0f;
  const Tensor a = m.decoder.forward(dec, mem), b = m.decoder.forward(dec, mem2);
  EXPECT_EQ(step_diff(a, b, 0, 0, p - R), 0.0f);
  EXPECT_GT(step_diff(a, b, 0, p - R, p - R + 1), 1e-5f);
}

TEST(StageModel, PaddedBatchEqualsUnpaddedSingleRuns) {
  for (int stage : {1, 2}) {
    StageModel m(config("tiny"), stage, 5);
    const StageDims sd = m.dims();
    core::Rng rng(3);
    const int L = 26;
    const std::vector<int> lens = {26, 11};
    Tensor music = randn(rng, {2, L, sd.in_dim}), dec = randn(rng, {2, L, 24, sd.dec_in});
    Tensor target = randn(rng, {2, L, 24, sd.out});
    auto padded = m.forward(music, dec, lens);
    const Tensor mcode = m.disc.music_code(padded.enc.detach(), lens);
    const Tensor logits = m.disc.judge(padded.fake.detach(), mcode, lens);
    for (int b = 0; b < 2; ++b) {
      const int n = lens[b];
      auto cut = [&](const Tensor& t) {  // sequence b, steps [0, n)
        const int64_t step = t.numel() / (t.dim(0) * t.dim(1));
        core::Shape s = t.shape();
        s[0] = 1;
        s[1] = n;
        std::vector<float> v(t.data() + b * L * step, t.data() + (b * L + n) * step);
        return Tensor::from_vector(std::move(v), s);
      };
      auto single = m.forward(cut(music), cut(dec));
      const int64_t step = padded.fake.numel() / (2 * L);
      EXPECT_LT(max_abs_diff(padded.fake.data() + b * L * step, single.fake.data(), n * step), 1e-5f)
          << "stage " << stage << " sequence " << b;
      const Tensor lg = m.disc.judge(single.fake.detach(), m.disc.music_code(single.enc.detach()));
      EXPECT_NEAR(logits.data()[b], lg.data()[0], 1e-5f);
    }
    // masked MSE = element-weighted mean of the per-sequence MSEs
    const Tensor rec = ops::mse(padded.fake.detach(), target, lens);
    double num = 0;
    const int64_t step = target.numel() / (2 * L);
    for (int b = 0; b < 2; ++b)
      for (int64_t i = 0; i < lens[b] * step; ++i) {
        const double d = padded.fake.data()[b * L * step + i] - target.data()[b * L * step + i];
        num += d * d;
      }
    EXPECT_NEAR(rec.item(), num / ((lens[0] + lens[1]) * step), 1e-5);
  }
}

TEST(Generate, CachedStepsEqualTheTeacherForcedPassOverTheGeneratedInputs) {
  for (int stage : {1, 2}) {
    StageModel m(config("tiny"), stage, 6);
    const StageDims sd = m.dims();
    core::Rng rng(4);
    const int B = 2, L = 30;  // longer than the window: the cache's left cut-off is exercised
    const Tensor music = randn(rng, {B, L, sd.in_dim});
    const Tensor start = stage == 1 ? randn(rng, {B, 24, 7}, 0.5f) : randn(rng, {B, L + 1, 24, 7}, 0.5f);
    Generated g = generate(m, music, start);
    if (stage == 2)  // back in the decoder's own terms
      for (int b = 0; b < B; ++b)
        subtract_key_line(g.output.data() + size_t(b) * L * 24 * sd.out, start.data() + size_t(b) * (L + 1) * 24 * 7, L, 24 * 7,
                          m.config().training.residual_knots);
    core::NoGradGuard ng;
    const Tensor tf = m.forward(music, g.dec_in).fake;
    EXPECT_LT(max_abs_diff(g.output.data(), tf.data(), tf.numel()), 1e-5f) << "stage " << stage;
    // the fed-back inputs are the previous outputs
    const int64_t row = 24 * sd.dec_in;
    for (int t = 1; t < L; ++t)
      for (int j = 0; j < 24; ++j)
        for (int k = 0; k < sd.out; ++k)
          ASSERT_NEAR(g.dec_in.data()[t * row + j * sd.dec_in + k], g.output.data()[((t - 1) * 24 + j) * sd.out + k],
                      1e-5f);  // exact but for the key-pose line's round trip (residual_knots)
  }
}

TEST(Generate, ASamplerChangesWhatIsKeptAndFedBack) {
  // Step t's output shifted by t: the kept output and the next step's input both carry it.
  StageModel m(config("tiny"), 1, 6);
  core::Rng rng(4);
  const int L = 6;
  const Tensor music = randn(rng, {1, L, 52}), start = randn(rng, {1, 24, 7}, 0.5f);
  std::vector<int> seen;
  const Generated g = generate(m, music, start, [&](int t, float* out) {
    seen.push_back(t);
    for (int k = 0; k < 24 * 7; ++k) out[k] += float(t);
  });
  EXPECT_EQ(seen, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  for (int t = 1; t < L; ++t)
    for (int k = 0; k < 24 * 7; ++k) ASSERT_EQ(g.dec_in.data()[t * 24 * 7 + k], g.output.data()[(t - 1) * 24 * 7 + k]);
  const Generated plain = generate(m, music, start);
  EXPECT_NEAR(g.output.data()[0], plain.output.data()[0], 1e-6f);  // step 0 shifted by 0
  EXPECT_GT(std::abs(g.output.data()[3 * 24 * 7] - plain.output.data()[3 * 24 * 7]), 0.5f);
}

TEST(Generate, RejectsWrongStartShapes) {
  StageModel m(config("tiny"), 1);
  EXPECT_THROW(generate(m, Tensor::zeros({1, 5, 52}), Tensor::zeros({1, 24, 6})), std::runtime_error);
  StageModel m2(config("tiny"), 2);
  EXPECT_THROW(generate(m2, Tensor::zeros({1, 5, 208}), Tensor::zeros({1, 5, 24, 7})), std::runtime_error);
  EXPECT_THROW(generate(m, Tensor::full({1, 5, 52}, NAN), Tensor::zeros({1, 24, 7})), std::runtime_error);
  EXPECT_THROW(generate(m, Tensor::zeros({1, 5, 52}), Tensor::full({1, 24, 7}, INFINITY)), std::runtime_error);
  EXPECT_THROW(generate(m, Tensor::zeros({1, 0, 52}), Tensor::zeros({1, 24, 7})), std::runtime_error);
}

TEST(StageModel, EndToEndFiniteDifferencesOnAFewParameters) {
  // d(loss_g + loss_d)/dθ for single elements of parameters spread over the network.
  StageModel m(config("tiny"), 1, 7);
  core::Rng rng(5);
  const int B = 2, L = 12;
  const Tensor music = randn(rng, {B, L, 52}), dec = randn(rng, {B, L, 24, 7}, 0.5f), target = randn(rng, {B, L, 24, 7}, 0.5f);
  Tensor fake0, enc0;
  {
    core::NoGradGuard ng;
    auto o = m.forward(music, dec);
    fake0 = o.fake;
    enc0 = o.enc;
  }
  auto loss = [&] {  // D sees the fixed fake0/enc0, as in the reference's selftest
    auto o = m.forward(music, dec);
    return ops::add_scaled(generator_loss(m.disc, enc0, o.fake, target, 10.0f).loss,
                           discriminator_loss(m.disc, enc0, target, fake0).loss, 1.0f);
  };
  Tensor l = loss();
  l.backward();
  const std::pair<const char*, int> probes[] = {
      {"s1.encoder.in_proj.weight", 17},          {"s1.encoder.layers.0.attn.q.weight", 40},
      {"s1.encoder.layers.0.norm2.weight", 3},    {"s1.decoder.embed.in_proj.weight", 100},
      {"s1.decoder.embed.blocks.0.fk.weight", 5}, {"s1.decoder.mem_proj.weight", 321},
      {"s1.decoder.layers.0.self_attn.kernel", 8}, {"s1.decoder.layers.0.cross_attn.kernel", 30},
      {"s1.decoder.layers.0.cross_attn.q.weight", 77}, {"s1.decoder.layers.0.ffn.blocks.1.ik.bias", 12},
      {"s1.decoder.norm.weight", 9},               {"s1.decoder.head.bias", 50},
      {"s1.disc.pose.0.weight", 200},              {"s1.disc.head.2.weight", 4}};
  core::NoGradGuard ng;
  for (auto [name, idx] : probes) {
    Tensor p = m.generator_params.contains(name) ? m.generator_params.at(name) : m.discriminator_params.at(name);
    const float keep = p.data()[idx], eps = 1e-2f;
    p.data()[idx] = keep + eps;
    const double lp = loss().item();
    p.data()[idx] = keep - eps;
    const double lm = loss().item();
    p.data()[idx] = keep;
    const double fd = (lp - lm) / (2 * eps), an = p.grad().data()[idx];
    EXPECT_NEAR(an, fd, 2e-3 + 2e-2 * std::abs(fd)) << name << "[" << idx << "]";
  }
}

TEST(ModelConfig, BadConfigsGiveClearErrors) {
  EXPECT_THROW(ModelConfig::load("/nonexistent/config.json"), std::runtime_error);
  const test::TempDir tmp;
  const std::string path = tmp.write("bad_config.json", "{not json");
  EXPECT_THROW(ModelConfig::load(path), std::runtime_error);
  nlohmann::json j = config("tiny").json;
  j["encoder"].erase("heads");
  try {
    ModelConfig::from_json(j, "x.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("encoder.heads"), std::string::npos) << e.what();
  }
  j = config("tiny").json;
  j["encoder"]["heads"] = 5;
  EXPECT_THROW(ModelConfig::from_json(j), std::runtime_error);
  j = config("tiny").json;
  j["parents"][3] = 5;
  EXPECT_THROW(StageModel(ModelConfig::from_json(j), 1), std::runtime_error);
  EXPECT_THROW(config("tiny").dims(3), std::runtime_error);
  // The optional training block and discriminator kind: without them, the reference's
  // train_step; bad values throw.
  j = config("tiny").json;
  j.erase("train");
  j["discriminator"].erase("kind");
  const ModelConfig plain = ModelConfig::from_json(j);
  EXPECT_EQ(plain.training.adv_weight, (std::array<double, 2>{1.0, 1.0}));
  EXPECT_EQ(plain.training.adv_warmup_steps, 0);
  EXPECT_FALSE(plain.training.normalise);
  EXPECT_EQ(plain.training.residual_knots, KeyLine::kNone);
  EXPECT_EQ(plain.training.adv_loss, "bce");
  EXPECT_EQ(plain.training.scheduled_sampling, (std::array<double, 2>{0.0, 0.0}));
  EXPECT_EQ(plain.disc_kind, ModelConfig::DiscKind::kPaper);
  j["discriminator"]["kind"] = "motion";
  EXPECT_EQ(ModelConfig::from_json(j).disc_kind, ModelConfig::DiscKind::kMotion);
  j["discriminator"]["kind"] = "patch";
  EXPECT_THROW(ModelConfig::from_json(j), std::runtime_error);
  for (const nlohmann::json& bad : {nlohmann::json{{"adv_loss", "wgan"}}, {{"normalise", 1}},
                                    {{"scheduled_sampling", 1.5}}, {{"instance_noise", -0.1}}, {{"residual_knots", 1}}, {{"residual_knots", "curved"}},
                                    {{"d_lr_scale", -1}}, {{"key_noise", "x"}}}) {
    j = config("tiny").json;
    j["train"] = bad;
    EXPECT_THROW(ModelConfig::from_json(j), std::runtime_error) << bad.dump();
  }
  for (const auto& [value, line] : std::vector<std::pair<nlohmann::json, KeyLine>>{
           {true, KeyLine::kStraight}, {false, KeyLine::kNone}, {"none", KeyLine::kNone},
           {"straight", KeyLine::kStraight}, {"spline", KeyLine::kSpline}}) {  // true: model files from before the spline
    j = config("tiny").json;
    j["train"] = {{"residual_knots", value}};
    EXPECT_EQ(ModelConfig::from_json(j).training.residual_knots, line) << value.dump();
  }
  j = config("tiny").json;
  j["train"] = {{"adv_weight", 0.25}, {"adv_warmup_steps", 0}, {"grad_clip", 2.0}};
  const ModelConfig t = ModelConfig::from_json(j);
  EXPECT_EQ(t.training.adv_weight, (std::array<double, 2>{0.25, 0.25}));
  j["train"] = {{"adv_weight", {0.2, 1.0}}};
  EXPECT_EQ(ModelConfig::from_json(j).training.adv_weight, (std::array<double, 2>{0.2, 1.0}));
  j["train"] = {{"scheduled_sampling", {0.0, 0.25}}};
  EXPECT_EQ(ModelConfig::from_json(j).training.scheduled_sampling, (std::array<double, 2>{0.0, 0.25}));
  j["train"] = {{"scheduled_sampling", {0.0, 2.0}}};
  EXPECT_THROW(ModelConfig::from_json(j), std::runtime_error);
  EXPECT_EQ(t.training.grad_clip, 2.0);
  for (auto [key, value] : {std::pair<const char*, double>{"adv_weight", -1}, {"adv_warmup_steps", -3},
                            {"grad_clip", -0.5}}) {
    j = config("tiny").json;
    j["train"] = {{key, value}};
    EXPECT_THROW(ModelConfig::from_json(j), std::runtime_error) << key;
  }
}

}  // namespace
}  // namespace dancenet::model
