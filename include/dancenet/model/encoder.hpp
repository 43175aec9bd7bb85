// The transformer encoder over the music features (pre-LN, sinusoidal positions, full
// bidirectional multi-head attention, ReLU FFN, final layer norm), as the reference's.
#pragma once

#include "dancenet/model/config.hpp"
#include "dancenet/model/params.hpp"

#include <vector>

namespace dancenet::model {

// PE[t, 2i] = sin(t / 10000^(2i/d)), PE[t, 2i+1] = cos(...), computed in double → [L, d].
std::vector<float> sinusoidal_positions(int len, int d);

class Encoder {
 public:
  Encoder() = default;
  // Registers in_proj, layers.{i}.{norm1, attn.{q,k,v,o}, norm2, fc1, fc2}, norm under `b`.
  Encoder(const ModelConfig& cfg, int in_dim, const Builder& b);
  // music [B, L, in_dim] → [B, L, d_model]. Padded steps (t ≥ lengths[b]) are never
  // attended to; their own outputs are unspecified.
  Tensor forward(const Tensor& music, const std::vector<int>& lengths = {}) const;
  int d_model() const { return d_; }

 private:
  struct Layer {
    Norm norm1;
    Linear q, k, v, o;
    Norm norm2;
    Linear fc1, fc2;
  };
  Linear in_proj_;
  std::vector<Layer> layers_;
  Norm norm_;
  int heads_ = 1, d_ = 0, in_dim_ = 0;
};

}  // namespace dancenet::model
