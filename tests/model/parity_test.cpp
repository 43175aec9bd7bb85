// Parity with the PyTorch reference: the same weights and inputs must give the same
// outputs, losses, every gradient and the cached generation (tests/fixtures/model, made
// by tools/make_model_fixtures). Tolerance: per element |c++ − torch| ≤ max(1e-4·|torch|, 1e-6).
#include "dancenet/model/discriminator.hpp"
#include "dancenet/model/generate.hpp"
#include "dancenet/model/ops.hpp"
#include "dancenet/model/stage_model.hpp"
#include "dancenet/train/step.hpp"

#include "dancenet/core/safetensors.hpp"

#include "model/fixture.hpp"

#include <gtest/gtest.h>

namespace dancenet::model {
namespace {

using testing::compare;

struct Export {
  std::map<std::string, Tensor> weights, inputs, outputs;
  ModelConfig cfg;
  int stage = 0;
};

Export load_export(const std::string& name) {
  const std::string dir = std::string(DANCENET_TEST_DATA) + "/model/" + name + "/";
  Export e;
  auto w = core::read_safetensors(dir + "weights.safetensors");
  e.weights = w.tensors;
  e.inputs = core::read_safetensors(dir + "inputs.safetensors").tensors;
  e.outputs = core::read_safetensors(dir + "outputs.safetensors").tensors;
  e.cfg = ModelConfig::from_json(nlohmann::json::parse(w.metadata.at("config")), name);
  e.stage = std::stoi(w.metadata.at("stage"));
  return e;
}

void expect_close(const std::string& what, const Tensor& got, const Tensor& ref) {
  ASSERT_TRUE(got.defined()) << what << " not computed";
  ASSERT_EQ(got.numel(), ref.numel()) << what;
  const auto c = compare(got.data(), ref.data(), ref.numel());
  EXPECT_EQ(c.bad, 0) << what << ": max abs error " << c.max_abs << ", worst rel " << c.worst_rel;
}

// [J, B·L, D] → [B, L, J, D], as the export stores mem.
Tensor unjoint(const Tensor& x, int B) { return ops::from_joint_major(x.detach(), B); }

void run_parity(const std::string& name) {
  Export e = load_export(name);
  StageModel m(e.cfg, e.stage, 123);
  m.generator_params.load(e.weights, false);
  m.discriminator_params.load(e.weights, false);
  EXPECT_EQ(m.generator_params.items().size() + m.discriminator_params.items().size(), e.weights.size());
  const Tensor& music = e.inputs.at("music");
  const Tensor& target = e.inputs.at("target");
  const int B = int(music.dim(0));

  auto out = m.forward(music, e.inputs.at("dec_in"));
  expect_close("enc_out", out.enc, e.outputs.at("enc_out"));
  expect_close("mem", unjoint(m.decoder.project_memory(out.enc), B), e.outputs.at("mem"));
  expect_close("fake", out.fake, e.outputs.at("fake"));

  auto dl = discriminator_loss(m.disc, out.enc, target, out.fake);
  expect_close("loss_d", dl.loss, e.outputs.at("loss_d"));
  expect_close("d_real", dl.d_real, e.outputs.at("d_real"));
  expect_close("d_fake", dl.d_fake, e.outputs.at("d_fake"));
  dl.loss.backward();
  int checked_d = 0;
  for (const auto& [pname, p] : m.discriminator_params.items())
    if (e.outputs.count("grad_d." + pname)) {
      expect_close("grad_d." + pname, p.grad(), e.outputs.at("grad_d." + pname));
      ++checked_d;
    }
  m.discriminator_params.zero_grad();

  auto gl = generator_loss(m.disc, out.enc, out.fake, target, e.cfg.lambda_rec);
  expect_close("loss_g", gl.loss, e.outputs.at("loss_g"));
  expect_close("loss_g_adv", gl.adv, e.outputs.at("loss_g_adv"));
  expect_close("loss_g_rec", gl.rec, e.outputs.at("loss_g_rec"));
  gl.loss.backward();
  int checked = 0;
  for (const core::ParameterStore* ps : {&m.generator_params, &m.discriminator_params})
    for (const auto& [pname, p] : ps->items()) {
      const Tensor& ref = e.outputs.at("grad." + pname);
      // unused parameters (causal taps 9..16) have no gradient at all: torch exports zeros
      expect_close("grad." + pname, p.grad().defined() ? p.grad() : Tensor::zeros(ref.shape()), ref);
      ++checked;
    }
  EXPECT_EQ(checked, int(e.weights.size()));
  if (e.stage == 1) {
    EXPECT_EQ(checked_d, int(m.discriminator_params.items().size()));
  }

  auto gen = generate(m, music, e.stage == 1 ? e.inputs.at("start_pose") : e.inputs.at("keyposes"));
  expect_close("gen_out", gen.output, e.outputs.at("gen_out"));
  if (e.outputs.count("gen_dec_in")) expect_close("gen_dec_in", gen.dec_in, e.outputs.at("gen_dec_in"));
}

// One train_step (D step, then G step through the updated D) with fresh Adam state: both
// losses and every parameter afterwards (the fixture's after.*; stage 1 only, see
// tools/make_model_fixtures).
TEST(Parity, Stage1TinyTrainingIterationUpdatesEveryParameterLikeTorch) {
  Export e = load_export("tiny-s1");
  StageModel m(e.cfg, e.stage, 123);
  m.generator_params.load(e.weights, false);
  m.discriminator_params.load(e.weights, false);
  core::Adam opt_g(m.generator_params, train::adam_options(e.cfg));
  core::Adam opt_d(m.discriminator_params, train::adam_options(e.cfg));
  train::Batch batch{e.inputs.at("music"), e.inputs.at("target"), e.inputs.at("dec_in"), {}};
  const train::StepLosses l = train::train_step(m, opt_g, opt_d, batch);
  EXPECT_NEAR(l.loss_d, e.outputs.at("step.loss_d").item(), 1e-4 * std::abs(e.outputs.at("step.loss_d").item()));
  EXPECT_NEAR(l.loss_g, e.outputs.at("step.loss_g").item(), 1e-4 * std::abs(e.outputs.at("step.loss_g").item()));
  int checked = 0;
  for (const core::ParameterStore* ps : {&m.generator_params, &m.discriminator_params})
    for (const auto& [pname, p] : ps->items()) {
      ++checked;
      if (pname.size() > 7 && pname.compare(pname.size() - 7, 7, ".k.bias") == 0) {
        // Attention key biases have an identically zero true gradient (softmax ignores a
        // shift common to all scores), so both sides hold rounding noise and Adam's first
        // step turns it into ±lr: check only that they moved by at most lr.
        const Tensor& before = e.weights.at(pname);
        for (int64_t i = 0; i < p.numel(); ++i)
          EXPECT_LE(std::abs(p.data()[i] - before.data()[i]), 1.001 * e.cfg.optim.lr) << pname;
        continue;
      }
      expect_close("after." + pname, p, e.outputs.at("after." + pname));
    }
  EXPECT_EQ(checked, int(e.weights.size()));
  for (const auto& [pname, p] : m.discriminator_params.items()) EXPECT_TRUE(p.requires_grad()) << pname;
}

TEST(Parity, Stage1TinyOutputsLossesEveryGradientAndGeneration) { run_parity("tiny-s1"); }
TEST(Parity, Stage2TinyOutputsLossesEveryGradientAndGeneration) { run_parity("tiny-s2"); }

}  // namespace
}  // namespace dancenet::model
