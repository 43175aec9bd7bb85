// Model/training configuration: the sizes in configs/{tiny,small,paper}.json (the same
// files as the PyTorch reference's configs/), parsed and validated.
#pragma once

#include "dancenet/model/key_line.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace dancenet::model {

// Input/output widths of one stage (docs/design.md, "The model").
struct StageDims {
  int in_dim = 0;   // encoder input features per step (S1: 52, S2: 4·52)
  int dec_in = 0;   // decoder input per joint (S1: 7, S2: 56 + 14)
  int out = 0;      // output per joint (S1: 7, S2: 56)
};

struct ModelConfig {
  std::string name;
  int joints = 24;
  std::vector<int> parents;       // SMPL tree, parent-first and sorted by depth
  int frame_features = 52;
  int interval_subwindows = 4;
  struct {
    int d_model = 0, heads = 0, layers = 0, ffn = 0;
  } encoder;
  struct {
    int groups = 0, joint_dim = 0, half_window = 8, embed_blocks = 1, ffn_blocks = 2;
    double sigma = 5.0;
  } decoder;
  StageDims stage1, stage2;
  int disc_hidden = 0;
  // "discriminator": {"kind": "paper"} (the default, the reference's: a bag of per-step
  // poses and a pooled music code) or "motion" (discriminator.hpp: canonical pose features,
  // velocities, the music at every step, temporal convolutions).
  enum class DiscKind { kPaper, kMotion } disc_kind = DiscKind::kPaper;
  // Optional "noise": {"dim": Z, "phrase_steps": P}: a random code of Z numbers, drawn anew
  // every P steps (beats or intervals), projected to d_model and added to the encoder output,
  // so that one song can be danced in many ways (stage_model.hpp). Absent: Z = 0, no code.
  struct {
    int dim = 0, phrase_steps = 8;
  } noise;
  float act_slope = 0.2f, ln_eps = 1e-5f, lambda_rec = 10.0f;
  struct {
    float lr = 2e-4f, beta1 = 0.5f, beta2 = 0.999f, eps = 1e-8f, gamma = 0.1f;
    std::vector<long> milestones;
  } optim;
  // Optional "train" block (absent in the reference's configs, whose train_step these
  // defaults reproduce): the adversarial term's weight ramps linearly from 0 to adv_weight
  // over the first adv_warmup_steps of each stage, so the generator learns the poses before
  // the discriminator can dominate it; gradients are clipped to grad_clip (L2, 0: off).
  // Further "train" keys, all off by default (docs/train.md, "The recipe", has the measured
  // effect of each; adv_weight, instance_noise and scheduled_sampling take one number or
  // [stage 1, stage 2]): "normalise" standardises outputs and key poses per channel
  // (normalisation.hpp); "adv_loss" is "bce" (the paper's), "lsgan" or "hinge";
  // "instance_noise" is the σ of Gaussian noise on everything the discriminator judges (in
  // standardised units); "d_lr_scale" multiplies the discriminator's learning rate;
  // "scheduled_sampling" is the share of decoder inputs replaced by the model's own
  // (detached) previous prediction; "key_noise" is the σ of the noise on stage 2's input key
  // poses, so that it learns to join imperfect, generated key poses; "diversity" weighs the
  // mode-seeking term that makes different noise codes give different dances (step.hpp).
  struct {
    std::array<double, 2> adv_weight{1.0, 1.0};  // per stage; JSON: one number or [stage 1, stage 2]
    long adv_warmup_steps = 0;
    double grad_clip = 0.0;
    bool normalise = false;
    KeyLine residual_knots = KeyLine::kNone;  // stage 2's curve numbers relative to a line through the key poses (model/key_line.hpp)
    std::string adv_loss = "bce";
    std::array<double, 2> scheduled_sampling{0.0, 0.0}, instance_noise{0.0, 0.0};  // per stage, like adv_weight
    double d_lr_scale = 1.0, key_noise = 0.0, diversity = 0.0;
  } training;
  nlohmann::json json;  // the document it was parsed from (stored in checkpoints)

  // Throws std::runtime_error naming `source` and the offending key on a missing key, a
  // wrong type or an impossible size (e.g. d_model not divisible by heads, dropout > 0,
  // which this implementation does not support).
  static ModelConfig from_json(const nlohmann::json& j, const std::string& source = "config");
  static ModelConfig load(const std::string& path);
  const StageDims& dims(int stage) const;  // stage 1 or 2; throws otherwise
};

}  // namespace dancenet::model
