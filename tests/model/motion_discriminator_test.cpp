// The motion discriminator and the adversarial losses: what it must not see (padding,
// constant channels, the length of quaternions), that it sees order, finite differences
// through it, and the values of the three losses.
#include "dancenet/model/discriminator.hpp"
#include "dancenet/model/ops.hpp"
#include "dancenet/model/stage_model.hpp"

#include "dancenet/core/autograd.hpp"
#include "dancenet/core/gradcheck.hpp"
#include "dancenet/core/ops.hpp"
#include "dancenet/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dancenet::model {
namespace {

ModelConfig motion_config() {
  ModelConfig c = ModelConfig::load(std::string(DANCENET_SOURCE_DIR) + "/configs/tiny.json");
  c.disc_kind = ModelConfig::DiscKind::kMotion;
  return c;
}

// A stage normalisation with every fourth channel constant and a spread on the others.
StageNorm some_norm(int stage) {
  auto make = [](int n) {
    ChannelNorm c = ChannelNorm::identity(n);
    for (int i = 0; i < n; ++i) {
      c.mean[i] = i % 7 == 6 ? 0.9f : 0.01f * float(i % 5);
      c.std[i] = i % 4 == 1 ? 0.0f : 0.2f + 0.02f * float(i % 3);
    }
    return c;
  };
  return stage == 1 ? StageNorm{make(24 * 7), {}} : StageNorm{make(24 * 56), make(24 * 7)};
}

struct Judged {
  StageModel model;
  StageNorm norm;
  Tensor pose, enc, keys;
  JudgeContext ctx;
  Judged(int stage, int B, int L) : model(motion_config(), stage, 3), norm(some_norm(stage)) {
    core::Rng rng(9);
    pose = rng.normal({B, L, 24, model.dims().out}, 0.0f, 1.0f);
    enc = rng.normal({B, L, model.config().encoder.d_model});
    if (stage == 2) keys = rng.normal({B, L, 24, 14});
    ctx.norm = &norm;
    ctx.keys = keys;
  }
  double logit(const Tensor& p, int b = 0) const {
    core::NoGradGuard ng;
    return model.disc.logits(p, enc, ctx).data()[b];
  }
};

TEST(MotionDiscriminator, IgnoresPaddingAndConstantChannels) {
  for (int stage : {1, 2}) {
    Judged s(stage, 2, 10);
    s.ctx.lengths = {10, 6};
    const double full = s.logit(s.pose, 0), padded = s.logit(s.pose, 1);
    Tensor p = s.pose.clone();
    const int64_t per = 24 * s.model.dims().out;
    for (int64_t t = 6; t < 10; ++t)
      for (int64_t k = 0; k < per; ++k) p.data()[(10 + t) * per + k] += 5.0f;  // sequence 1's padding
    for (int64_t i = 0; i < p.numel(); ++i)
      if (s.norm.output.is_constant(int(i % per))) p.data()[i] = 100.0f;  // constant channels
    EXPECT_FLOAT_EQ(s.logit(p, 0), full) << "stage " << stage;
    EXPECT_FLOAT_EQ(s.logit(p, 1), padded) << "stage " << stage;
    p.data()[5 * per + 2] += 1.0f;  // a varying channel of a valid step does count
    EXPECT_NE(s.logit(p, 0), full) << "stage " << stage;
  }
}

TEST(MotionDiscriminator, StageOneJudgesRotationsNotTheLengthOfQuaternionsNorLimbPositions) {
  Judged s(1, 1, 8);
  s.norm = {ChannelNorm::identity(24 * 7), {}};  // raw numbers, so a quaternion can be scaled
  const double base = s.logit(s.pose);
  Tensor p = s.pose.clone();
  for (int64_t t = 0; t < 8; ++t)
    for (int j = 0; j < 24; ++j) {
      float* x = p.data() + (t * 24 + j) * 7;
      for (int c = 3; c < 7; ++c) x[c] *= 1.7f;              // same rotation, longer quaternion
      if (j > 0) x[0] += 0.3f, x[1] -= 0.2f;                  // a limb position generation discards
    }
  EXPECT_NEAR(s.logit(p), base, 1e-4);
  p.data()[3 * 24 * 7 + 0] += 0.5f;  // the root's position counts
  EXPECT_GT(std::abs(s.logit(p) - base), 1e-5);
}

TEST(MotionDiscriminator, SeesTheOrderOfSteps) {
  // The paper's pooled bag of poses cannot tell a sequence from its reverse; this one can.
  Judged s(1, 1, 12);
  Tensor reversed = s.pose.clone();
  const int64_t per = 24 * 7;
  for (int64_t t = 0; t < 12; ++t)
    std::copy_n(s.pose.data() + (11 - t) * per, per, reversed.data() + t * per);
  Tensor enc_rev = s.enc.clone();
  const int64_t d = s.enc.dim(2);
  for (int64_t t = 0; t < 12; ++t) std::copy_n(s.enc.data() + (11 - t) * d, d, enc_rev.data() + t * d);
  core::NoGradGuard ng;
  const double fwd = s.model.disc.logits(s.pose, s.enc, s.ctx).data()[0];
  const double rev = s.model.disc.logits(reversed, enc_rev, s.ctx).data()[0];
  EXPECT_GT(std::abs(fwd - rev), 1e-5);
}

TEST(MotionDiscriminator, FiniteDifferencesThroughTheFeatures) {
  // Every number of a short padded batch in stage 1 (quaternion normalisation, velocities,
  // convolutions, masks); in stage 2 the first two curve numbers of every joint, the rest fixed.
  for (int stage : {1, 2}) {
    Judged s(stage, 2, stage == 1 ? 3 : 2);
    s.ctx.lengths = {int(s.pose.dim(1)), 1};
    s.ctx.instance_noise = 0.1f;  // fixed by the seed, so the function stays deterministic
    const int64_t k = stage == 1 ? 7 : 2, C = s.pose.dim(3);
    const Tensor rest = core::narrow(s.pose, 3, k, C - k);
    const auto f = [&](const std::vector<Tensor>& in) {
      const Tensor pose = k == C ? in[0] : core::concat({in[0], rest}, 3);
      return core::sum_all(s.model.disc.logits(pose, s.enc, s.ctx));
    };
    const core::GradCheckResult r = core::gradcheck(f, {core::narrow(s.pose, 3, 0, k)});
    EXPECT_LT(r.max_rel_error, 2e-2) << "stage " << stage << ": " << r.worst;
  }
}

TEST(AdversarialLoss, TheThreeLossesHaveTheirTextbookValues) {
  // Each loss recomputed by hand from the logits it was given (d_real, d_fake).
  Judged s(1, 2, 4);
  core::NoGradGuard ng;
  const Tensor real = s.pose, fake = core::mul_scalar(s.pose, 0.5f);
  for (AdvLoss kind : {AdvLoss::kBce, AdvLoss::kLeastSquares, AdvLoss::kHinge}) {
    s.ctx.loss = kind;
    const DiscriminatorLoss dl = discriminator_loss(s.model.disc, s.enc, real, fake, s.ctx);
    double want = 0;
    for (int b = 0; b < 2; ++b) {
      const double r = dl.d_real.data()[b], f = dl.d_fake.data()[b];
      if (kind == AdvLoss::kBce) want += std::log1p(std::exp(-r)) + std::log1p(std::exp(f));
      if (kind == AdvLoss::kLeastSquares) want += (r - 1) * (r - 1) + f * f;
      if (kind == AdvLoss::kHinge) want += std::max(0.0, 1 - r) + std::max(0.0, 1 + f);
    }
    EXPECT_NEAR(dl.loss.item(), want / 2, 1e-5) << int(kind);
    const GeneratorLoss gl = generator_loss(s.model.disc, s.enc, fake, real, 10.0f, s.ctx);
    double g = 0;
    for (int b = 0; b < 2; ++b) {
      const double f = gl.d_fake.data()[b];
      g += kind == AdvLoss::kBce ? std::log1p(std::exp(-f)) : kind == AdvLoss::kLeastSquares ? (f - 1) * (f - 1) : -f;
    }
    EXPECT_NEAR(gl.adv.item(), g / 2, 1e-5) << int(kind);
  }
  EXPECT_EQ(adv_loss_from_name("lsgan"), AdvLoss::kLeastSquares);
  EXPECT_THROW(adv_loss_from_name("wgan"), std::runtime_error);
}

TEST(AdversarialLoss, ReconstructionCountsOnlyVaryingChannels) {
  Judged s(1, 1, 3);
  core::NoGradGuard ng;
  const Tensor target = Tensor::zeros(s.pose.shape());
  Tensor fake = Tensor::zeros(s.pose.shape());
  const int per = 24 * 7;
  int varying = 0;
  for (int k = 0; k < per; ++k) varying += !s.norm.output.is_constant(k);
  for (int64_t i = 0; i < fake.numel(); ++i) fake.data()[i] = s.norm.output.is_constant(int(i % per)) ? 50.0f : 1.0f;
  // Every varying channel is off by 1: the mean over them is 1, the constants do not count.
  EXPECT_NEAR(generator_loss(s.model.disc, s.enc, fake, target, 1.0f, s.ctx).rec.item(), 1.0, 1e-6);
  s.ctx.norm = nullptr;  // without a normalisation every channel counts
  const double all = (double(varying) + double(per - varying) * 2500.0) / per;
  EXPECT_NEAR(generator_loss(s.model.disc, s.enc, fake, target, 1.0f, s.ctx).rec.item(), all, 1e-3 * all);
}

}  // namespace
}  // namespace dancenet::model
