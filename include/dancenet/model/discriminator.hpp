// The discriminator (music branch on the detached encoder output, pose branch, head MLP;
// LeakyReLU) and the adversarial + reconstruction losses, as the reference's.
#pragma once

#include "dancenet/model/config.hpp"
#include "dancenet/model/params.hpp"

#include <vector>

namespace dancenet::model {

class Discriminator {
 public:
  Discriminator() = default;
  // Registers music.{0,1,2}, pose.{0,1,2}, head.{0,1,2} under `b`.
  Discriminator(const ModelConfig& cfg, int stage, const Builder& b);
  // enc [B, L, d] (pass it detached) → [B, H]: mean over valid steps of act(fc3(act(fc2(act(fc1 enc))))).
  Tensor music_code(const Tensor& enc, const std::vector<int>& lengths = {}) const;
  // pose [B, L, J, out], music code [B, H] → logits [B].
  Tensor judge(const Tensor& pose, const Tensor& music_code, const std::vector<int>& lengths = {}) const;

 private:
  Linear music_[3], pose_[3], head_[3];
  float slope_ = 0.2f;
};

struct DiscriminatorLoss {
  Tensor loss;            // BCE(D(real), 1) + BCE(D(fake), 0), scalar [1]
  Tensor d_real, d_fake;  // logits [B]
};
// Real and fake.detach() judged in one batched pass; the music code from enc.detach().
DiscriminatorLoss discriminator_loss(const Discriminator& d, const Tensor& enc, const Tensor& real,
                                     const Tensor& fake, const std::vector<int>& lengths = {});

// At adv_weight 0 the adversarial term is still reported but records no graph, so the
// backward pass skips the discriminator entirely.
struct GeneratorLoss {
  Tensor loss;       // adv_weight · adv + lambda · rec, scalar [1]
  Tensor adv, rec;   // BCE(D(fake), 1) and mean((fake − target)²) over valid steps
  Tensor d_fake;     // logits [B]
};
GeneratorLoss generator_loss(const Discriminator& d, const Tensor& enc, const Tensor& fake, const Tensor& target,
                             float lambda, const std::vector<int>& lengths = {}, float adv_weight = 1.0f);

}  // namespace dancenet::model
