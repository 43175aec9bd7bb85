// The adversarial losses (BCE, least squares, hinge) and the reconstruction term (see
// discriminator.hpp); every term is a scalar of shape {}.
#include "dancenet/core/autograd.hpp"
#include "dancenet/core/ops.hpp"
#include "dancenet/model/discriminator.hpp"
#include "dancenet/model/ops.hpp"

#include <stdexcept>
#include <string>

namespace dancenet::model {
namespace {

// The discriminator's term for logits z of real (true) or fake (false) sequences.
Tensor critic_term(const Tensor& z, bool real, AdvLoss kind) {
  switch (kind) {
    case AdvLoss::kBce: return ops::bce_with_logits(z, real);
    case AdvLoss::kLeastSquares: {  // mean (z − 1)² for real, mean z² for fake
      const Tensor e = real ? core::add_scalar(z, -1.0f) : z;
      return core::mean_all(core::mul(e, e));
    }
    case AdvLoss::kHinge:  // mean relu(1 − z) for real, mean relu(1 + z) for fake
      return core::mean_all(core::relu(core::add_scalar(core::mul_scalar(z, real ? -1.0f : 1.0f), 1.0f)));
  }
  throw std::logic_error("unknown adversarial loss");
}

// The generator's term: fool the discriminator on its fakes.
Tensor generator_term(const Tensor& z, AdvLoss kind) {
  if (kind == AdvLoss::kHinge) return core::mul_scalar(core::mean_all(z), -1.0f);
  return critic_term(z, true, kind);
}

JudgeContext twice(const JudgeContext& ctx) {  // the context of a batch [real; fake]
  JudgeContext both = ctx;
  both.lengths.insert(both.lengths.end(), ctx.lengths.begin(), ctx.lengths.end());
  if (ctx.keys.defined()) both.keys = ops::concat_rows(ctx.keys, ctx.keys);
  // [real; fake] of the whole batch: the fakes' rows come after all the reals'.
  for (int64_t r : ctx.noise_rows) both.noise_rows.push_back(r + ctx.noise_total);
  both.noise_total = 2 * ctx.noise_total;
  return both;
}

}  // namespace

AdvLoss adv_loss_from_name(const std::string& name) {
  if (name == "bce") return AdvLoss::kBce;
  if (name == "lsgan") return AdvLoss::kLeastSquares;
  if (name == "hinge") return AdvLoss::kHinge;
  throw std::runtime_error("unknown adversarial loss '" + name + "' (bce, lsgan or hinge)");
}

DiscriminatorLoss discriminator_loss(const Discriminator& d, const Tensor& enc, const Tensor& real,
                                     const Tensor& fake, const JudgeContext& ctx) {
  const int64_t B = real.dim(0);
  const Tensor logits = d.logits(ops::concat_rows(real, fake.detach()), ops::concat_rows(enc, enc), twice(ctx));
  DiscriminatorLoss r;
  r.d_real = logits.slice(0, B);
  r.d_fake = logits.slice(B, 2 * B);
  r.loss = ops::add_scaled(critic_term(r.d_real, true, ctx.loss), critic_term(r.d_fake, false, ctx.loss), 1.0f);
  return r;
}

GeneratorLoss generator_loss(const Discriminator& d, const Tensor& enc, const Tensor& fake, const Tensor& target,
                             float lambda, const JudgeContext& ctx, float adv_weight) {
  GeneratorLoss r;
  const ChannelNorm* out = ctx.norm ? &ctx.norm->output : nullptr;
  if (out && out->varying_channels() < out->channels()) {
    // Mean over the varying channels only: the constant ones are zeroed on both sides.
    const Tensor keep = Tensor::from_vector(out->varying_mask(), {fake.dim(2), fake.dim(3)});
    const float scale = float(out->channels()) / float(std::max(1, out->varying_channels()));
    r.rec = core::mul_scalar(ops::mse(core::mul(fake, keep), core::mul(target, keep), ctx.lengths), scale);
  } else {
    r.rec = ops::mse(fake, target, ctx.lengths);
  }
  JudgeContext g = ctx;
  g.noise_seed = ctx.noise_seed ^ 0x9e3779b97f4a7c15ull;  // fresh instance noise for the generator's pass
  if (adv_weight == 0.0f) {
    core::NoGradGuard no_grad;
    r.d_fake = d.logits(fake.detach(), enc, g);
  } else {
    r.d_fake = d.logits(fake, enc, g);
  }
  r.adv = generator_term(r.d_fake, ctx.loss);
  r.loss = adv_weight == 0.0f ? core::mul_scalar(r.rec, lambda)
                              : ops::add_scaled(core::mul_scalar(r.adv, adv_weight), r.rec, lambda);
  return r;
}

}  // namespace dancenet::model
