// One adversarial training iteration of a stage, as the reference's train_step (exactly so
// with the reference's config: the paper discriminator, BCE, no normalisation):
// the generator forward once (teacher forcing), then the discriminator step on
// (real, fake.detach()), then the generator step through the just-updated, frozen
// discriminator. The training loops (train module) are built around it.
#pragma once

#include "dancenet/core/optim.hpp"
#include "dancenet/core/tensor.hpp"
#include "dancenet/model/stage_model.hpp"
#include "dancenet/train/ranks.hpp"

#include <vector>

namespace dancenet::train {

struct Batch {
  core::Tensor music;   // [B, L, in_dim] standardised features
  core::Tensor target;  // [B, L, J, out] ground truth (S1 key poses, S2 curve numbers), in model.norm's space
  core::Tensor dec_in;  // [B, L, J, dec_in] right-shifted decoder input (see reference make_batch), likewise
  std::vector<int> lengths;  // valid steps per sequence; empty = all L
  core::Tensor noise;        // [B, L, noise dim] the model's noise codes; undefined without
  // With the config's "diversity" weight: rows 2i and 2i+1 are the same window with
  // different noise codes, and the generator is also rewarded for how much their outputs
  // differ per unit of code difference (mode seeking, Mao et al. 2019), saturating at 1
  // (−w·tanh(|Δout| / |Δz|)), so that the codes are not ignored.
  bool paired = false;
};

struct StepLosses {
  double loss_d = 0;      // discriminator loss before its update
  double loss_g = 0;      // adv + λ·rec, judged by the updated discriminator
  double loss_g_adv = 0;
  double loss_g_rec = 0;
};

// What the training schedule changes from step to step; the defaults are the reference's
// train_step exactly.
struct StepOptions {
  float adv_weight = 1.0f;  // weight of the adversarial term in the generator loss; at 0 the
                            // generator learns from reconstruction alone (D still trains)
  double grad_clip = 0.0;   // max global gradient norm per network (0: no clipping)
  uint64_t noise_seed = 0;  // this step's random draws (instance noise, scheduled sampling, key noise)
  // Data parallelism (ranks.hpp). The batch is rows [rows.first, rows.first + B) of a global
  // batch of rows.total (total 0: it is the whole batch); the random draws are made for the
  // global batch, so each row gets the same ones whatever the number of ranks (the instance
  // and key-pose noise, the large ones, each rank computes for its own rows alone).
  RowSlice rows;
  Ranks* ranks = nullptr;   // sums gradients and losses over the ranks; null: this process alone
  double row_share = 1.0;   // B / global B: this rank's weight for means over rows (the adversarial terms)
  double step_share = 1.0;  // this batch's valid steps / the global batch's: its weight for the reconstruction mean
};

// Adam options from the model config (lr, betas, eps).
core::AdamOptions adam_options(const model::ModelConfig& cfg);

// opt_g must hold model.generator_params, opt_d model.discriminator_params.
// Returns non-finite losses, without updating anything, when a loss or gradient is not finite.
// With options.ranks (of more than one), each network takes the sharded step of
// sharded_update.hpp: its gradients and the losses are summed over the ranks before its
// clip, NaN guard and update (each rank updating its shard, then gathering the weights),
// and the losses returned are the global batch's. The parameter stores are packed then.
StepLosses train_step(model::StageModel& model, core::Adam& opt_g, core::Adam& opt_d, const Batch& batch,
                      const StepOptions& options = {});

}  // namespace dancenet::train
