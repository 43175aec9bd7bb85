// Discriminator forward and the GAN losses.
#include "dancenet/model/discriminator.hpp"

#include "dancenet/core/autograd.hpp"
#include "dancenet/core/ops.hpp"
#include "dancenet/model/ops.hpp"

#include <stdexcept>
#include <string>

namespace dancenet::model {

Discriminator::Discriminator(const ModelConfig& cfg, int stage, const Builder& b) : slope_(cfg.act_slope) {
  const int H = cfg.disc_hidden, d = cfg.encoder.d_model, pose_dim = cfg.joints * cfg.dims(stage).out;
  for (int i = 0; i < 3; ++i) music_[i] = b.sub("music").linear(std::to_string(i), i == 0 ? d : H, H);
  for (int i = 0; i < 3; ++i) pose_[i] = b.sub("pose").linear(std::to_string(i), i == 0 ? pose_dim : H, H);
  for (int i = 0; i < 3; ++i) head_[i] = b.sub("head").linear(std::to_string(i), i == 0 ? 2 * H : H, i == 2 ? 1 : H);
}

Tensor Discriminator::music_code(const Tensor& enc, const std::vector<int>& lengths) const {
  Tensor h = enc;
  for (const Linear& l : music_) h = l(h, slope_);
  return ops::time_mean(h, lengths);
}

Tensor Discriminator::judge(const Tensor& pose, const Tensor& mcode, const std::vector<int>& lengths) const {
  if (pose.ndim() != 4) throw std::runtime_error("discriminator: pose " + core::shape_str(pose.shape()) + " is not [B, L, J, k]");
  Tensor h = pose.reshape({pose.dim(0), pose.dim(1), pose.dim(2) * pose.dim(3)});
  for (const Linear& l : pose_) h = l(h, slope_);
  Tensor z = ops::concat_columns(ops::time_mean(h, lengths), mcode);
  z = head_[0](z, slope_);
  z = head_[1](z, slope_);
  z = head_[2](z);
  return z.reshape({z.dim(0)});
}

DiscriminatorLoss discriminator_loss(const Discriminator& d, const Tensor& enc, const Tensor& real,
                                     const Tensor& fake, const std::vector<int>& lengths) {
  const Tensor mcode = d.music_code(enc.detach(), lengths);
  std::vector<int> both = lengths;
  both.insert(both.end(), lengths.begin(), lengths.end());
  const int64_t B = real.dim(0);
  const Tensor logits = d.judge(ops::concat_rows(real, fake.detach()), ops::concat_rows(mcode, mcode), both);
  DiscriminatorLoss r;
  r.d_real = logits.slice(0, B);
  r.d_fake = logits.slice(B, 2 * B);
  r.loss = ops::add_scaled(ops::bce_with_logits(r.d_real, true), ops::bce_with_logits(r.d_fake, false), 1.0f);
  return r;
}

GeneratorLoss generator_loss(const Discriminator& d, const Tensor& enc, const Tensor& fake, const Tensor& target,
                             float lambda, const std::vector<int>& lengths, float adv_weight) {
  GeneratorLoss r;
  r.rec = ops::mse(fake, target, lengths);
  if (adv_weight == 0.0f) {
    core::NoGradGuard no_grad;
    r.d_fake = d.judge(fake.detach(), d.music_code(enc.detach(), lengths), lengths);
    r.adv = ops::bce_with_logits(r.d_fake, true);
  } else {
    r.d_fake = d.judge(fake, d.music_code(enc.detach(), lengths), lengths);
    r.adv = ops::bce_with_logits(r.d_fake, true);
  }
  r.loss = adv_weight == 0.0f ? core::mul_scalar(r.rec, lambda)
                              : ops::add_scaled(core::mul_scalar(r.adv, adv_weight), r.rec, lambda);
  return r;
}

}  // namespace dancenet::model
