// Autoregressive generation with a key/value cache.
//
// The encoder runs once over the whole song; each layer group's cross-attention keys and
// values are computed once for all positions; each causal self-attention appends its k/v
// to a [J, B, L, D] cache and reads only the window [t−R, t]. One step therefore costs
// O(window) attention plus the per-position layers: a song of L steps is O(L·window).
// Step t of the cached decoder gives the same numbers as row t of the teacher-forced
// pass over the same inputs (tested).
#pragma once

#include "dancenet/model/stage_model.hpp"

#include <functional>
#include <vector>

namespace dancenet::model {

// The decoder for one batch of B sequences of L steps, one step at a time, no autograd.
class IncrementalDecoder {
 public:
  // mem [J, B·L, D] = decoder.project_memory(encoder output).
  IncrementalDecoder(const MoTransDecoder& decoder, const Tensor& mem, int batch);
  // Decodes position t = steps() (0, 1, ... in order): in [B, J, dec_in] → out [B, J, out].
  void step(const float* in, float* out);
  int steps() const { return t_; }
  int length() const { return len_; }

 private:
  const MoTransDecoder& dec_;
  int B_, len_, t_ = 0;
  std::vector<std::vector<float>> cross_k_, cross_v_, self_k_, self_v_;  // per layer group
  std::vector<float> x_, in_, h_, q_, att_, tmp_, z_, hh_, u_, y_;
};

struct Generated {
  Tensor output;  // [B, L, J, out], raw numbers (the model's normalisation undone; stage 2 of
                  // a residual_knots model: absolute, its key-pose line added back, key_line.hpp)
  Tensor dec_in;  // [B, L, J, dec_in]: the decoder inputs actually used (fed-back outputs),
                  // in the model's standardised space
};

// Stage 1: `start` is the start pose [B, J, 7]; step t is fed the previous output pose.
// Stage 2: `start` is the key poses [B, L+1, J, 7]; step m is fed the previous 56 curve
// numbers (zeros at m = 0) and key poses m and m+1. music [B, L, in_dim].
// Start poses and key poses are raw numbers; they are standardised with the model's `norm`.
// `sample(t, out)`, when given, may change step t's raw output [B, J, out] in place before it
// is kept and fed back: drawing from a distribution around the model's prediction.
using Sampler = std::function<void(int step, float* out)>;
// `noise` [B, L, noise dim] is the model's noise code (StageModel::forward; undefined: zeros).
Generated generate(const StageModel& model, const Tensor& music, const Tensor& start, const Sampler& sample = {},
                   const Tensor& noise = {});

}  // namespace dancenet::model
