// Transformer encoder: h = in_proj(x) + PE; per layer h += MHA(LN1 h), h += FFN(LN2 h).
#include "dancenet/model/encoder.hpp"

#include "dancenet/core/ops.hpp"
#include "dancenet/model/ops.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dancenet::model {

std::vector<float> sinusoidal_positions(int len, int d) {
  std::vector<float> pe(size_t(len) * d);
  for (int t = 0; t < len; ++t)
    for (int i = 0; i < d; i += 2) {
      const double ang = t / std::pow(10000.0, double(i) / d);
      pe[size_t(t) * d + i] = float(std::sin(ang));
      if (i + 1 < d) pe[size_t(t) * d + i + 1] = float(std::cos(ang));
    }
  return pe;
}

Encoder::Encoder(const ModelConfig& cfg, int in_dim, const Builder& b)
    : heads_(cfg.encoder.heads), d_(cfg.encoder.d_model), in_dim_(in_dim) {
  const int d = d_, ffn = cfg.encoder.ffn;
  in_proj_ = b.linear("in_proj", in_dim, d);
  for (int i = 0; i < cfg.encoder.layers; ++i) {
    Builder lb = b.sub("layers." + std::to_string(i));
    Layer l;
    l.norm1 = lb.norm("norm1", {d}, cfg.ln_eps);
    Builder ab = lb.sub("attn");
    l.q = ab.linear("q", d, d);
    l.k = ab.linear("k", d, d);
    l.v = ab.linear("v", d, d);
    l.o = ab.linear("o", d, d);
    l.norm2 = lb.norm("norm2", {d}, cfg.ln_eps);
    l.fc1 = lb.linear("fc1", d, ffn);
    l.fc2 = lb.linear("fc2", ffn, d);
    layers_.push_back(l);
  }
  norm_ = b.norm("norm", {d}, cfg.ln_eps);
}

Tensor Encoder::forward(const Tensor& music, const std::vector<int>& lengths) const {
  if (music.ndim() != 3 || music.dim(2) != in_dim_)
    throw std::runtime_error("encoder: music features " + core::shape_str(music.shape()) + " are not [B, L, " +
                             std::to_string(in_dim_) + "]");
  const int B = int(music.dim(0)), L = int(music.dim(1));
  const std::vector<float> pe = sinusoidal_positions(L, d_);
  Tensor pos = Tensor::empty({B, L, d_});
  for (int b = 0; b < B; ++b) std::copy(pe.begin(), pe.end(), pos.data() + size_t(b) * L * d_);
  Tensor h = core::add(in_proj_(music), pos);
  for (const Layer& l : layers_) {
    const Tensor a = l.norm1(h);
    h = core::add(h, l.o(ops::mha(l.q(a), l.k(a), l.v(a), heads_, lengths)));
    h = core::add(h, l.fc2(core::relu(l.fc1(l.norm2(h)))));
  }
  return norm_(h);
}

}  // namespace dancenet::model
