// MoTrans decoder forward (teacher forcing) from the fused ops.
#include "dancenet/model/decoder.hpp"

#include "dancenet/core/ops.hpp"
#include "dancenet/model/ops.hpp"

#include <stdexcept>
#include <string>

namespace dancenet::model {
namespace {

Kcn make_kcn(const Builder& b, int J, int D, int blocks, int din) {
  Kcn k;
  if (din > 0) k.in_proj = b.joint_linear("in_proj", J, din, D);
  for (int i = 0; i < blocks; ++i) {
    Builder bb = b.sub("blocks." + std::to_string(i));
    k.blocks.push_back({bb.joint_linear("fk", J, D, D), bb.joint_linear("ik", J, D, D)});
  }
  return k;
}

LlaAttention make_lla(const Builder& b, int J, int D, int R, double sigma) {
  LlaAttention a;
  a.kernel = b.kernel("kernel", J, R, sigma);
  a.q = b.joint_linear("q", J, D, D);
  a.k = b.joint_linear("k", J, D, D);
  a.v = b.joint_linear("v", J, D, D);
  return a;
}

}  // namespace

MoTransDecoder::MoTransDecoder(const ModelConfig& cfg, int din, int dout, const Builder& b)
    : tree(kernels::KinematicTree::from_parents(cfg.parents)),
      slope(cfg.act_slope),
      joints(cfg.joints),
      dim(cfg.decoder.joint_dim),
      dec_in(din),
      out(dout),
      half_window(cfg.decoder.half_window) {
  const int J = joints, D = dim, R = half_window;
  embed = make_kcn(b.sub("embed"), J, D, cfg.decoder.embed_blocks, din);
  mem_proj = b.joint_linear("mem_proj", J, cfg.encoder.d_model, D);
  for (int g = 0; g < cfg.decoder.groups; ++g) {
    Builder lb = b.sub("layers." + std::to_string(g));
    DecoderLayer l;
    l.norm1 = lb.norm("norm1", {J, D}, cfg.ln_eps);
    l.self_attn = make_lla(lb.sub("self_attn"), J, D, R, cfg.decoder.sigma);
    l.norm2 = lb.norm("norm2", {J, D}, cfg.ln_eps);
    l.cross_attn = make_lla(lb.sub("cross_attn"), J, D, R, cfg.decoder.sigma);
    l.norm3 = lb.norm("norm3", {J, D}, cfg.ln_eps);
    l.ffn = make_kcn(lb.sub("ffn"), J, D, cfg.decoder.ffn_blocks, 0);
    layers.push_back(l);
  }
  norm = b.norm("norm", {J, D}, cfg.ln_eps);
  head = b.joint_linear("head", J, D, dout);
}

Tensor MoTransDecoder::project_memory(const Tensor& enc) const {
  if (enc.ndim() != 3) throw core::ShapeError("decoder: encoder output " + core::shape_str(enc.shape()) + " is not [B, L, d]");
  return mem_proj(enc.reshape({enc.dim(0) * enc.dim(1), enc.dim(2)}));
}

Tensor MoTransDecoder::kcn(const Kcn& net, const Tensor& x) const {
  Tensor h = net.in_proj.weight.defined() ? net.in_proj(x) : x;
  for (const FkIkBlock& blk : net.blocks)
    h = ops::fkik_block(h, blk.fk.weight, blk.fk.bias, blk.ik.weight, blk.ik.bias, tree, slope);
  return h;
}

Tensor MoTransDecoder::forward(const Tensor& dec_in_t, const Tensor& mem, const std::vector<int>& lengths) const {
  if (dec_in_t.ndim() != 4 || dec_in_t.dim(2) != joints || dec_in_t.dim(3) != dec_in)
    throw core::ShapeError("decoder: input " + core::shape_str(dec_in_t.shape()) + " is not [B, L, " +
                             std::to_string(joints) + ", " + std::to_string(dec_in) + "]");
  const int B = int(dec_in_t.dim(0));
  Tensor x = kcn(embed, ops::to_joint_major(dec_in_t));
  for (const DecoderLayer& l : layers) {
    const Tensor h = l.norm1(x);
    const LlaAttention& sa = l.self_attn;
    x = core::add(x, ops::lla(sa.q(h), sa.k(h), sa.v(h), sa.kernel, B, true, lengths));
    const LlaAttention& ca = l.cross_attn;
    x = core::add(x, ops::lla(ca.q(l.norm2(x)), ca.k(mem), ca.v(mem), ca.kernel, B, false, lengths));
    x = core::add(x, kcn(l.ffn, l.norm3(x)));
  }
  return ops::from_joint_major(head(norm(x)), B);
}

}  // namespace dancenet::model
