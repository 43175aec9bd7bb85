// The MoTrans decoder: KCN output embedding, G layer groups of (causal self LLA, cross
// LLA over the projected encoder memory, KCN feed-forward) with pre-LN per-joint layer
// norms and residuals, a final per-joint layer norm and per-joint linear heads.
// Internally joint-major [J, B·L, D]; see docs/model.md.
#pragma once

#include "dancenet/model/config.hpp"
#include "dancenet/model/kernels.hpp"
#include "dancenet/model/params.hpp"

#include <vector>

namespace dancenet::model {

struct FkIkBlock {
  JointLinear fk, ik;  // [J, D, D] / [J, D] each
};

// Kinematic convolution network: optional per-joint lift to D, then a chain of blocks.
struct Kcn {
  JointLinear in_proj;  // undefined tensors when the input already has width D
  std::vector<FkIkBlock> blocks;
};

// Structured attention with LLA: one head per joint, per-joint q, k, v (D → D), a
// 2R+1-tap kernel per joint, no output projection.
struct LlaAttention {
  Tensor kernel;  // [J, 2R+1]
  JointLinear q, k, v;
};

struct DecoderLayer {
  Norm norm1;
  LlaAttention self_attn;  // causal
  Norm norm2;
  LlaAttention cross_attn;  // over the memory
  Norm norm3;
  Kcn ffn;
};

class MoTransDecoder {
 public:
  MoTransDecoder() = default;
  MoTransDecoder(const ModelConfig& cfg, int dec_in, int out, const Builder& b);

  // enc [B, L, d] → mem [J, B·L, D]: the 24 parallel Linear(d → D).
  Tensor project_memory(const Tensor& enc) const;
  // Teacher-forced pass: dec_in [B, L, J, dec_in], mem [J, B·Lk, D] → [B, L, J, out].
  // lengths: valid steps per sequence (memory keys past them are masked).
  Tensor forward(const Tensor& dec_in, const Tensor& mem, const std::vector<int>& lengths = {}) const;
  // x [J, N, din or D] through a KCN (also used by incremental decoding's reference path).
  Tensor kcn(const Kcn& net, const Tensor& x) const;

  Kcn embed;
  JointLinear mem_proj;
  std::vector<DecoderLayer> layers;
  Norm norm;
  JointLinear head;
  kernels::KinematicTree tree;
  float slope = 0.2f;
  int joints = 0, dim = 0, dec_in = 0, out = 0, half_window = 8;
};

}  // namespace dancenet::model
