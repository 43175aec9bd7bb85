// The discriminators and the adversarial + reconstruction losses.
//
// Two kinds (config "discriminator": {"kind": ...}):
// - "paper", the reference's: a music branch on the detached encoder output pooled over
//   time, a per-step pose MLP pooled over time, a head MLP. It sees a bag of poses with no
//   order, velocity or per-beat music, and it reads every channel raw, constants included.
// - "motion": judges motion in the model's standardised space (normalisation.hpp) after
//   making it canonical, so that it cannot win on cues the generator cannot match:
//     stage 1, per beat: the 24 rotations made unit quaternions then standardised, the root
//       position, and the change of both since the previous beat (99 + 99 numbers; the other
//       joints' positions, which generation discards, are left out);
//     stage 2, per interval: the varying curve numbers (constant ones such as fixed knot
//       times are zero) and the two key poses the curves join (24·56 + 24·14);
//   each step's features and that step's music (a per-step layer on the detached encoder
//   output) → a linear layer → two residual temporal convolutions (kernel 3, zero padded,
//   padded steps zeroed) → mean over the valid steps → one logit.
// The loss (config "train": {"adv_loss": ...}) is the paper's BCE, least squares or hinge.
// Implementations: discriminator.cpp (networks), gan_loss.cpp (losses).
#pragma once

#include "dancenet/model/config.hpp"
#include "dancenet/model/normalisation.hpp"
#include "dancenet/model/params.hpp"

#include <cstdint>
#include <vector>

namespace dancenet::model {

enum class AdvLoss { kBce, kLeastSquares, kHinge };
AdvLoss adv_loss_from_name(const std::string& name);  // "bce", "lsgan", "hinge"; throws otherwise

// Everything besides the judged sequence that judging and the losses need.
struct JudgeContext {
  std::vector<int> lengths;          // valid steps per sequence; empty = all
  Tensor keys;                       // stage 2 (motion kind): [B, L, J, 14] standardised key poses at both ends
  const StageNorm* norm = nullptr;   // the model's normalisation (null: identity)
  float instance_noise = 0.0f;       // σ of the noise added to every judged input (motion kind)
  uint64_t noise_seed = 0;           // draws that noise
  // When the judged batch is part of a larger one (data parallelism, train/ranks.hpp): the
  // noise is drawn for noise_total rows and row i gets its row noise_rows[i], as it would in
  // the whole batch. Empty: the batch is the whole.
  std::vector<int64_t> noise_rows;
  int64_t noise_total = 0;
  AdvLoss loss = AdvLoss::kBce;
};

class Discriminator {
 public:
  Discriminator() = default;
  // Registers, under `b`, for "paper": music.{0,1,2}, pose.{0,1,2}, head.{0,1,2}; for
  // "motion": music, in, conv.{0,1}, head.
  Discriminator(const ModelConfig& cfg, int stage, const Builder& b);
  // pose [B, L, J, out] → logits [B]. enc [B, L, d] is read detached.
  Tensor logits(const Tensor& pose, const Tensor& enc, const JudgeContext& ctx) const;

  // The paper kind's two halves (the reference's interface, used by its parity tests):
  // enc [B, L, d] (pass it detached) → [B, H]: mean over valid steps of act(fc3(act(fc2(act(fc1 enc))))).
  Tensor music_code(const Tensor& enc, const std::vector<int>& lengths = {}) const;
  // pose [B, L, J, out], music code [B, H] → logits [B].
  Tensor judge(const Tensor& pose, const Tensor& music_code, const std::vector<int>& lengths = {}) const;

 private:
  Tensor motion_features(const Tensor& pose, const JudgeContext& ctx) const;
  Tensor motion_logits(const Tensor& pose, const Tensor& enc, const JudgeContext& ctx) const;

  ModelConfig::DiscKind kind_ = ModelConfig::DiscKind::kPaper;
  int stage_ = 1;
  Linear music_[3], pose_[3], head_[3];  // paper
  Linear m_music_, m_in_, m_conv_[2], m_head_;  // motion
  float slope_ = 0.2f;
};

struct DiscriminatorLoss {
  Tensor loss;            // real and fake terms of ctx.loss, summed; scalar {}
  Tensor d_real, d_fake;  // logits [B]
};
// Real and fake.detach() judged in one batched pass.
DiscriminatorLoss discriminator_loss(const Discriminator& d, const Tensor& enc, const Tensor& real,
                                     const Tensor& fake, const JudgeContext& ctx = {});

// At adv_weight 0 the adversarial term is still reported but records no graph, so the
// backward pass skips the discriminator entirely.
struct GeneratorLoss {
  Tensor loss;       // adv_weight · adv + lambda · rec, scalar {}
  Tensor adv, rec;   // the generator's term of ctx.loss, and the reconstruction error
  Tensor d_fake;     // logits [B]
};
// rec = mean((fake − target)²) over the valid steps and the varying channels of
// ctx.norm's output (all channels without one): a constant channel is restored to its
// constant whatever the network outputs, so it is not trained.
GeneratorLoss generator_loss(const Discriminator& d, const Tensor& enc, const Tensor& fake, const Tensor& target,
                             float lambda, const JudgeContext& ctx = {}, float adv_weight = 1.0f);

}  // namespace dancenet::model
