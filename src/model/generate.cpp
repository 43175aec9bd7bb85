// Cached incremental decoding: the same kernels as the teacher-forced pass, applied to
// one position (B rows per joint) at a time.
#include "dancenet/model/generate.hpp"

#include "dancenet/model/key_line.hpp"

#include "dancenet/core/autograd.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dancenet::model {
namespace {

using kernels::JointLinearShape;

void linear_rows(const JointLinear& l, int J, int rows, const float* x, float* y) {
  JointLinearShape s{J, rows, int(l.weight.dim(2)), int(l.weight.dim(1)), false};
  kernels::joint_linear_forward(s, x, l.weight.data(), l.bias.data(), y);
}

void norm_rows(const Norm& n, int J, int rows, const float* x, float* y) {
  kernels::NormShape s{J, rows, int(n.weight.dim(1)), n.eps};
  kernels::layer_norm_forward(s, x, n.weight.data(), n.bias.data(), y, nullptr, nullptr);
}

}  // namespace

IncrementalDecoder::IncrementalDecoder(const MoTransDecoder& decoder, const Tensor& mem, int batch)
    : dec_(decoder), B_(batch) {
  const int J = dec_.joints, D = dec_.dim;
  if (batch <= 0 || mem.ndim() != 3 || mem.dim(0) != J || mem.dim(2) != D || mem.dim(1) % batch != 0)
    throw core::ShapeError("incremental decoder: memory " + core::shape_str(mem.shape()) +
                             " does not fit a batch of " + std::to_string(batch));
  len_ = int(mem.dim(1) / batch);
  const size_t n = size_t(J) * B_ * len_ * D;
  for (const DecoderLayer& l : dec_.layers) {
    cross_k_.emplace_back(n);
    cross_v_.emplace_back(n);
    self_k_.emplace_back(n, 0.0f);
    self_v_.emplace_back(n, 0.0f);
    linear_rows(l.cross_attn.k, J, B_ * len_, mem.data(), cross_k_.back().data());
    linear_rows(l.cross_attn.v, J, B_ * len_, mem.data(), cross_v_.back().data());
  }
  const size_t row = size_t(J) * B_ * std::max({D, dec_.dec_in, dec_.out});
  for (auto* v : {&x_, &in_, &h_, &q_, &att_, &tmp_, &z_, &hh_, &u_, &y_}) v->assign(row, 0.0f);
}

void IncrementalDecoder::step(const float* in, float* out) {
  if (t_ >= len_) throw std::runtime_error("incremental decoder: all " + std::to_string(len_) + " steps decoded");
  const int J = dec_.joints, D = dec_.dim, B = B_, t = t_;
  const size_t m = size_t(B) * D;
  // [B, J, din] → joint-major [J, B, din]
  for (int b = 0; b < B; ++b)
    for (int j = 0; j < J; ++j)
      std::copy_n(in + (size_t(b) * J + j) * dec_.dec_in, dec_.dec_in, in_.data() + (size_t(j) * B + b) * dec_.dec_in);
  auto kcn = [&](const Kcn& net, float* x) {  // x [J, B, D] in place
    for (const FkIkBlock& blk : net.blocks) {
      kernels::FkIkShape s{&dec_.tree, B, D, dec_.slope};
      kernels::fkik_forward(s, x, blk.fk.weight.data(), blk.fk.bias.data(), blk.ik.weight.data(),
                            blk.ik.bias.data(), tmp_.data(), z_.data(), hh_.data(), u_.data());
      std::copy_n(tmp_.data(), J * m, x);
    }
  };
  linear_rows(dec_.embed.in_proj, J, B, in_.data(), x_.data());
  kcn(dec_.embed, x_.data());
  for (size_t g = 0; g < dec_.layers.size(); ++g) {
    const DecoderLayer& l = dec_.layers[g];
    // causal self-attention: append k, v at position t, attend over [t − R, t]
    norm_rows(l.norm1, J, B, x_.data(), h_.data());
    linear_rows(l.self_attn.q, J, B, h_.data(), q_.data());
    linear_rows(l.self_attn.k, J, B, h_.data(), tmp_.data());
    linear_rows(l.self_attn.v, J, B, h_.data(), att_.data());
    for (int j = 0; j < J; ++j)
      for (int b = 0; b < B; ++b) {
        const size_t dst = ((size_t(j) * B + b) * len_ + t) * D, src = (size_t(j) * B + b) * D;
        std::copy_n(tmp_.data() + src, D, self_k_[g].data() + dst);
        std::copy_n(att_.data() + src, D, self_v_[g].data() + dst);
      }
    kernels::LlaShape ss{J, B, 1, len_, D, dec_.half_window, true, nullptr, t};
    kernels::lla_forward(ss, q_.data(), self_k_[g].data(), self_v_[g].data(), l.self_attn.kernel.data(), att_.data(), nullptr);
    for (size_t i = 0; i < J * m; ++i) x_[i] += att_[i];
    // cross-attention over the precomputed memory keys/values
    norm_rows(l.norm2, J, B, x_.data(), h_.data());
    linear_rows(l.cross_attn.q, J, B, h_.data(), q_.data());
    kernels::LlaShape cs{J, B, 1, len_, D, dec_.half_window, false, nullptr, t};
    kernels::lla_forward(cs, q_.data(), cross_k_[g].data(), cross_v_[g].data(), l.cross_attn.kernel.data(), att_.data(), nullptr);
    for (size_t i = 0; i < J * m; ++i) x_[i] += att_[i];
    // KCN feed-forward
    norm_rows(l.norm3, J, B, x_.data(), h_.data());
    kcn(l.ffn, h_.data());
    for (size_t i = 0; i < J * m; ++i) x_[i] += h_[i];
  }
  norm_rows(dec_.norm, J, B, x_.data(), h_.data());
  linear_rows(dec_.head, J, B, h_.data(), y_.data());
  for (int j = 0; j < J; ++j)
    for (int b = 0; b < B; ++b)
      std::copy_n(y_.data() + (size_t(j) * B + b) * dec_.out, dec_.out, out + (size_t(b) * J + j) * dec_.out);
  ++t_;
}

Generated generate(const StageModel& model, const Tensor& music, const Tensor& start, const Sampler& sample,
                   const Tensor& noise) {
  core::NoGradGuard no_grad;
  const MoTransDecoder& dec = model.decoder;
  const int J = dec.joints, dout = dec.out, din = dec.dec_in;
  if (music.ndim() != 3) throw core::ShapeError("generate: music " + core::shape_str(music.shape()) + " is not [B, L, F]");
  const int B = int(music.dim(0)), L = int(music.dim(1));
  const bool s1 = model.stage() == 1;
  const core::Shape want = s1 ? core::Shape{B, J, dout} : core::Shape{B, L + 1, J, 7};
  if (start.shape() != want)
    throw core::ShapeError(std::string("generate: ") + (s1 ? "start pose " : "key poses ") +
                             core::shape_str(start.shape()) + " should be " + core::shape_str(want));
  for (int64_t i = 0, n = start.numel(); i < n; ++i)
    if (!std::isfinite(start.data()[i]))
      throw std::runtime_error(std::string("generate: ") + (s1 ? "start pose" : "key poses") + " hold NaN or Inf");
  if (!s1 && din != dout + 14) throw std::runtime_error("generate: stage-2 decoder input must be out + 14");
  IncrementalDecoder inc(dec, dec.project_memory(model.encode(music, {}, noise)), B);
  Generated g{Tensor::empty({B, L, J, dout}), Tensor::empty({B, L, J, din})};
  // The decoder reads and writes the model's standardised space; callers see raw numbers.
  std::vector<float> prev(size_t(B) * J * dout, 0.0f), in(size_t(B) * J * din), out(prev.size());
  std::vector<float> keys;
  if (s1) {
    std::copy_n(start.data(), prev.size(), prev.begin());
    model.norm.output.standardise(prev.data(), B);
  } else {
    keys.assign(start.data(), start.data() + start.numel());
    model.norm.key.standardise(keys.data(), size_t(B) * (L + 1));
  }
  for (int t = 0; t < L; ++t) {
    for (int b = 0; b < B; ++b)
      for (int j = 0; j < J; ++j) {
        float* dst = in.data() + (size_t(b) * J + j) * din;
        std::copy_n(prev.data() + (size_t(b) * J + j) * dout, dout, dst);
        if (!s1) {
          std::copy_n(keys.data() + ((size_t(b) * (L + 1) + t) * J + j) * 7, 7, dst + dout);
          std::copy_n(keys.data() + ((size_t(b) * (L + 1) + t + 1) * J + j) * 7, 7, dst + dout + 7);
        }
      }
    inc.step(in.data(), out.data());
    model.norm.output.restore(out.data(), B);
    if (sample) sample(t, out.data());
    for (int b = 0; b < B; ++b) {
      std::copy_n(in.data() + size_t(b) * J * din, J * din, g.dec_in.data() + (size_t(b) * L + t) * J * din);
      std::copy_n(out.data() + size_t(b) * J * dout, J * dout, g.output.data() + (size_t(b) * L + t) * J * dout);
    }
    prev = out;
    model.norm.output.standardise(prev.data(), B);
  }
  if (!s1)  // absolute numbers for the callers
    for (int b = 0; b < B; ++b)
      add_key_line(g.output.data() + size_t(b) * L * J * dout, start.data() + size_t(b) * (L + 1) * J * 7, L, J * 7,
                   model.config().training.residual_knots);
  return g;
}

}  // namespace dancenet::model
