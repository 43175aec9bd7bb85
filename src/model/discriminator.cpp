// The two discriminator networks (see discriminator.hpp); the losses are in gan_loss.cpp.
#include "dancenet/model/discriminator.hpp"

#include "dancenet/core/autograd.hpp"
#include "dancenet/core/ops.hpp"
#include "dancenet/model/ops.hpp"

#include <stdexcept>
#include <string>

namespace dancenet::model {

namespace {

constexpr int kQuat = 3;  // first quaternion channel of a joint's 7 (px, py, pz, qx, qy, qz, qw)

// Width of the motion kind's per-step features (see discriminator.hpp).
int motion_feature_dim(const ModelConfig& cfg, int stage) {
  return stage == 1 ? 2 * (cfg.joints * 4 + 3) : cfg.joints * (cfg.stage2.out + 2 * cfg.stage1.out);
}

Tensor constant(const std::vector<float>& v, const core::Shape& shape) { return Tensor::from_vector(v, shape); }

// x [B, L, H] moved one step later (+1) or earlier (−1) in time, zero filled.
Tensor shifted(const Tensor& x, int by) {
  const int64_t B = x.dim(0), L = x.dim(1), H = x.dim(2);
  const Tensor zero = Tensor::zeros({B, 1, H});
  if (L == 1) return Tensor::zeros({B, 1, H});
  return by > 0 ? core::concat({zero, core::narrow(x, 1, 0, L - 1)}, 1) : core::concat({core::narrow(x, 1, 1, L - 1), zero}, 1);
}

// [B, L, 1]: 1 on the valid steps, 0 on padding.
Tensor step_mask(int64_t B, int64_t L, const std::vector<int>& lengths) {
  std::vector<float> m(size_t(B * L), 1.0f);
  if (!lengths.empty())
    for (int64_t b = 0; b < B; ++b)
      for (int64_t t = lengths[b]; t < L; ++t) m[b * L + t] = 0.0f;
  return constant(m, {B, L, 1});
}

}  // namespace

Discriminator::Discriminator(const ModelConfig& cfg, int stage, const Builder& b)
    : kind_(cfg.disc_kind), stage_(stage), slope_(cfg.act_slope) {
  const int H = cfg.disc_hidden, d = cfg.encoder.d_model, pose_dim = cfg.joints * cfg.dims(stage).out;
  if (kind_ == ModelConfig::DiscKind::kPaper) {
    for (int i = 0; i < 3; ++i) music_[i] = b.sub("music").linear(std::to_string(i), i == 0 ? d : H, H);
    for (int i = 0; i < 3; ++i) pose_[i] = b.sub("pose").linear(std::to_string(i), i == 0 ? pose_dim : H, H);
    for (int i = 0; i < 3; ++i) head_[i] = b.sub("head").linear(std::to_string(i), i == 0 ? 2 * H : H, i == 2 ? 1 : H);
    return;
  }
  m_music_ = b.linear("music", d, H);
  m_in_ = b.linear("in", motion_feature_dim(cfg, stage) + H, H);
  for (int i = 0; i < 2; ++i) m_conv_[i] = b.sub("conv").linear(std::to_string(i), 3 * H, H);
  m_head_ = b.linear("head", H, 1);
}

Tensor Discriminator::logits(const Tensor& pose, const Tensor& enc, const JudgeContext& ctx) const {
  if (kind_ == ModelConfig::DiscKind::kPaper) return judge(pose, music_code(enc.detach(), ctx.lengths), ctx.lengths);
  return motion_logits(pose, enc, ctx);
}

Tensor Discriminator::motion_features(const Tensor& pose, const JudgeContext& ctx) const {
  const int64_t B = pose.dim(0), L = pose.dim(1), J = pose.dim(2), C = pose.dim(3);
  const ChannelNorm out = ctx.norm ? ctx.norm->output : ChannelNorm::identity(int(J * C));
  // Constant channels carry nothing but the network's failure to output exactly zero.
  const Tensor z = core::mul(pose, constant(out.varying_mask(), {J, C}));
  if (stage_ == 2) {
    if (!ctx.keys.defined() || ctx.keys.shape() != core::Shape{B, L, J, 14})
      throw core::ShapeError("motion discriminator: stage 2 needs the key poses [B, L, J, 14] at both interval ends");
    return core::concat({z.reshape({B, L, J * C}), ctx.keys.reshape({B, L, J * 14})}, 2);
  }
  // Stage 1: rotations as unit quaternions, re-standardised, and the root position.
  std::vector<float> mean(J * 4), sd(J * 4), inv(J * 4);
  for (int64_t j = 0; j < J; ++j)
    for (int c = 0; c < 4; ++c) {
      const int k = int(j * C + kQuat + c), i = int(j * 4 + c);
      mean[i] = out.mean[k];
      sd[i] = out.std[k];
      inv[i] = out.std[k] > 0 ? 1.0f / out.std[k] : 0.0f;
    }
  const Tensor m = constant(mean, {J, 4});
  const Tensor q = core::add(core::mul(core::narrow(z, 3, kQuat, 4), constant(sd, {J, 4})), m);
  const Tensor len = core::pow_scalar(core::add_scalar(core::sum(core::mul(q, q), 3, true), 1e-8f), -0.5f);
  const Tensor unit = core::mul(core::sub(core::mul(q, len), m), constant(inv, {J, 4}));
  const Tensor root = core::narrow(core::narrow(z, 2, 0, 1), 3, 0, 3).reshape({B, L, 3});
  const Tensor f = core::concat({unit.reshape({B, L, J * 4}), root}, 2);
  const Tensor before = L > 1 ? core::concat({core::narrow(f, 1, 0, 1), core::narrow(f, 1, 0, L - 1)}, 1) : f;
  return core::concat({f, core::sub(f, before)}, 2);
}

Tensor Discriminator::motion_logits(const Tensor& pose, const Tensor& enc, const JudgeContext& ctx) const {
  if (pose.ndim() != 4 || enc.ndim() != 3 || enc.dim(0) != pose.dim(0) || enc.dim(1) != pose.dim(1))
    throw core::ShapeError("motion discriminator: pose " + core::shape_str(pose.shape()) + " and music " +
                             core::shape_str(enc.shape()) + " are not [B, L, J, k] and [B, L, d]");
  const int64_t B = pose.dim(0), L = pose.dim(1);
  Tensor f = motion_features(pose, ctx);
  if (ctx.instance_noise > 0) {
    core::Rng rng(ctx.noise_seed);
    if (ctx.noise_rows.empty()) {
      f = core::add(f, rng.normal(f.shape(), 0.0f, ctx.instance_noise));
    } else {  // row i is row noise_rows[i] of a draw over noise_total rows; only those rows are drawn
      if (int64_t(ctx.noise_rows.size()) != B)
        throw core::ShapeError("motion discriminator: " + std::to_string(ctx.noise_rows.size()) +
                               " noise rows for a batch of " + std::to_string(B));
      const int64_t per = f.numel() / B;
      Tensor noise = Tensor::empty(f.shape());
      for (int64_t i = 0; i < B; ++i) {
        core::Rng row = rng;
        row.skip(uint64_t(ctx.noise_rows[size_t(i)] * per));
        row.fill_normal(noise.data() + i * per, per, 0.0f, ctx.instance_noise);
      }
      f = core::add(f, noise);
    }
  }
  const Tensor mask = step_mask(B, L, ctx.lengths);
  Tensor h = core::mul(m_in_(core::concat({f, m_music_(enc.detach(), slope_)}, 2), slope_), mask);
  for (const Linear& conv : m_conv_)
    h = core::mul(core::add(h, conv(core::concat({shifted(h, 1), h, shifted(h, -1)}, 2), slope_)), mask);
  const Tensor z = m_head_(ops::time_mean(h, ctx.lengths));
  return z.reshape({B});
}

Tensor Discriminator::music_code(const Tensor& enc, const std::vector<int>& lengths) const {
  Tensor h = enc;
  for (const Linear& l : music_) h = l(h, slope_);
  return ops::time_mean(h, lengths);
}

Tensor Discriminator::judge(const Tensor& pose, const Tensor& mcode, const std::vector<int>& lengths) const {
  if (pose.ndim() != 4) throw core::ShapeError("discriminator: pose " + core::shape_str(pose.shape()) + " is not [B, L, J, k]");
  Tensor h = pose.reshape({pose.dim(0), pose.dim(1), pose.dim(2) * pose.dim(3)});
  for (const Linear& l : pose_) h = l(h, slope_);
  Tensor z = ops::concat_columns(ops::time_mean(h, lengths), mcode);
  z = head_[0](z, slope_);
  z = head_[1](z, slope_);
  z = head_[2](z);
  return z.reshape({z.dim(0)});
}

}  // namespace dancenet::model
