// One training iteration (D step, then G step through the updated D).
#include "dancenet/train/step.hpp"

#include "dancenet/core/ops.hpp"
#include "dancenet/model/discriminator.hpp"

#include <cmath>

namespace dancenet::train {
namespace {

void set_requires_grad(core::ParameterStore& ps, bool on) {
  for (auto& [name, t] : ps.items()) {
    core::Tensor h = t;
    h.requires_grad_(on);
  }
}

// −w·tanh(mean|f(2i) − f(2i+1)| / mean|z(2i) − z(2i+1)|) over the pairs of a paired batch.
core::Tensor diversity_term(const core::Tensor& fake, const Batch& batch, double weight) {
  const int64_t pairs = fake.dim(0) / 2;
  std::vector<int64_t> even, odd;
  for (int64_t i = 0; i < pairs; ++i) even.push_back(2 * i), odd.push_back(2 * i + 1);
  const core::Tensor d = core::sub(core::index_select(fake, 0, even), core::index_select(fake, 0, odd));
  const core::Tensor spread = core::mean_all(core::pow_scalar(core::add_scalar(core::mul(d, d), 1e-6f), 0.5f));
  double dz = 0;
  const int64_t per = batch.noise.numel() / batch.noise.dim(0);
  for (int64_t i = 0; i < pairs; ++i)
    for (int64_t k = 0; k < per; ++k)
      dz += std::abs(batch.noise.data()[2 * i * per + k] - batch.noise.data()[(2 * i + 1) * per + k]);
  dz = std::max(dz / double(pairs * per), 1e-6);
  return core::mul_scalar(core::tanh(core::mul_scalar(spread, float(1.0 / dz))), -float(weight));
}

}  // namespace

core::AdamOptions adam_options(const model::ModelConfig& cfg) {
  core::AdamOptions o;
  o.lr = cfg.optim.lr;
  o.beta1 = cfg.optim.beta1;
  o.beta2 = cfg.optim.beta2;
  o.eps = cfg.optim.eps;
  return o;
}

StepLosses train_step(model::StageModel& model, core::Adam& opt_g, core::Adam& opt_d, const Batch& batch,
                      const StepOptions& options) {
  StepLosses r;
  const auto out = model.forward(batch.music, batch.dec_in, batch.lengths, batch.noise);
  // A non-finite loss or gradient norm skips the update, so the weights stay the last good ones.
  auto update = [&](core::Adam& opt, double loss) {
    const double norm = opt.clip_grad_norm(options.grad_clip > 0 ? options.grad_clip : HUGE_VAL);
    if (!std::isfinite(loss) || !std::isfinite(norm)) return false;
    opt.step();
    return true;
  };
  const auto not_finite = [] { return StepLosses{NAN, NAN, NAN, NAN}; };

  const model::ModelConfig& cfg = model.config();
  model::JudgeContext ctx;
  ctx.lengths = batch.lengths;
  ctx.norm = &model.norm;
  ctx.loss = model::adv_loss_from_name(cfg.training.adv_loss);
  ctx.instance_noise = float(cfg.training.instance_noise[model.stage() - 1]);
  ctx.noise_seed = options.noise_seed;
  if (model.stage() == 2) {  // the key poses at both ends: the last 14 decoder inputs per joint
    const int64_t keys = 2 * cfg.stage1.out;
    ctx.keys = core::narrow(batch.dec_in, 3, batch.dec_in.dim(3) - keys, keys);
  }

  set_requires_grad(model.discriminator_params, true);
  opt_d.zero_grad();
  auto dl = model::discriminator_loss(model.disc, out.enc, batch.target, out.fake, ctx);
  r.loss_d = dl.loss.item();
  dl.loss.backward();
  if (!update(opt_d, r.loss_d)) return not_finite();

  // Frozen D: the adversarial gradient reaches G through the fake poses only, and no D
  // weight gradients are computed.
  struct Frozen {  // unfreezes D however this scope is left
    core::ParameterStore& ps;
    explicit Frozen(core::ParameterStore& p) : ps(p) { set_requires_grad(ps, false); }
    ~Frozen() { set_requires_grad(ps, true); }
  } frozen(model.discriminator_params);
  opt_g.zero_grad();
  auto gl = model::generator_loss(model.disc, out.enc, out.fake, batch.target, cfg.lambda_rec, ctx, options.adv_weight);
  if (batch.paired && cfg.training.diversity > 0) gl.loss = core::add(gl.loss, diversity_term(out.fake, batch, cfg.training.diversity));
  r.loss_g = gl.loss.item();
  r.loss_g_adv = gl.adv.item();
  r.loss_g_rec = gl.rec.item();
  gl.loss.backward();
  if (!update(opt_g, r.loss_g)) return not_finite();
  return r;
}

}  // namespace dancenet::train
