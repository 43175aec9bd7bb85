// One training iteration (D step, then G step through the updated D).
#include "dancenet/train/step.hpp"

#include "dancenet/core/ops.hpp"
#include "dancenet/model/discriminator.hpp"
#include "dancenet/train/sharded_update.hpp"

#include <algorithm>
#include <cmath>
#include <span>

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
  // Several ranks shard the optimiser over the packed parameters (sharded_update.hpp),
  // packed before the forward pass, while no graph holds views of the weights.
  const bool sharded = options.ranks && options.ranks->size() > 1;
  if (sharded)
    for (core::ParameterStore* ps : {&model.generator_params, &model.discriminator_params})
      pack_for_ranks(*options.ranks, *ps);
  const auto out = model.forward(batch.music, batch.dec_in, batch.lengths, batch.noise);
  // On several ranks each rank's losses are weighted by its share of the global batch, so
  // the gradients summed over the ranks are the global batch's mean gradient; the losses go
  // along in the sum. A non-finite loss or gradient norm skips the update, so the weights
  // stay the last good ones.
  const double clip = options.grad_clip > 0 ? options.grad_clip : HUGE_VAL;
  auto update = [&](core::ParameterStore& ps, core::Adam& opt, std::span<double> losses) {
    if (sharded) return sharded_update(*options.ranks, ps, opt, clip, losses);
    const double norm = opt.clip_grad_norm(clip);
    if (!std::isfinite(losses[0]) || !std::isfinite(norm)) return false;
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

  if (options.rows.total > 0) {  // this batch's rows within the global batch's instance noise
    ctx.noise_total = options.rows.total;
    for (int64_t i = 0; i < batch.music.dim(0); ++i) ctx.noise_rows.push_back(options.rows.first + i);
  }
  if (batch.paired && sharded)
    throw AllRanksError("the diversity term is a function of the whole batch and is not split over ranks; "
                        "train a config with \"diversity\" on one rank");
  const float row_share = float(options.row_share), step_share = float(options.step_share);

  set_requires_grad(model.discriminator_params, true);
  model.discriminator_params.zero_grad();
  auto dl = model::discriminator_loss(model.disc, out.enc, batch.target, out.fake, ctx);
  core::Tensor weighted_d = core::mul_scalar(dl.loss, row_share);
  r.loss_d = weighted_d.item();
  weighted_d.backward();
  if (!update(model.discriminator_params, opt_d, std::span<double>(&r.loss_d, 1))) return not_finite();

  // Frozen D: the adversarial gradient reaches G through the fake poses only, and no D
  // weight gradients are computed.
  struct Frozen {  // unfreezes D however this scope is left
    core::ParameterStore& ps;
    explicit Frozen(core::ParameterStore& p) : ps(p) { set_requires_grad(ps, false); }
    ~Frozen() { set_requires_grad(ps, true); }
  } frozen(model.discriminator_params);
  model.generator_params.zero_grad();
  // The shares scale the two terms' weights, so gl.loss is this rank's part of the global loss.
  auto gl = model::generator_loss(model.disc, out.enc, out.fake, batch.target, cfg.lambda_rec * step_share, ctx,
                                  options.adv_weight * row_share);
  if (batch.paired && cfg.training.diversity > 0) gl.loss = core::add(gl.loss, diversity_term(out.fake, batch, cfg.training.diversity));
  r.loss_g = gl.loss.item();
  r.loss_g_adv = gl.adv.item() * row_share;
  r.loss_g_rec = gl.rec.item() * step_share;
  gl.loss.backward();
  double g_losses[3] = {r.loss_g, r.loss_g_adv, r.loss_g_rec};
  const bool updated = update(model.generator_params, opt_g, g_losses);
  r.loss_g = g_losses[0], r.loss_g_adv = g_losses[1], r.loss_g_rec = g_losses[2];
  if (!updated) return not_finite();
  return r;
}

}  // namespace dancenet::train
