// One stage of DanceNet3D: the generator (transformer encoder + MoTrans decoder) and its
// discriminator, with their parameters under the reference's names ("s1." / "s1.disc.").
#pragma once

#include "dancenet/model/config.hpp"
#include "dancenet/model/decoder.hpp"
#include "dancenet/model/discriminator.hpp"
#include "dancenet/model/encoder.hpp"
#include "dancenet/model/normalisation.hpp"
#include "dancenet/model/params.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace dancenet::model {

// Noise codes [B, L, dim]: N(0, 1), one code per phrase of `phrase_steps` steps counted from
// step 0, drawn from `seed` (the same seed gives the same codes).
Tensor phrase_noise(int batch, int steps, int dim, int phrase_steps, uint64_t seed);

class StageModel {
 public:
  // Builds and initialises (reference init rules, our generator seeded with `seed`).
  StageModel(const ModelConfig& cfg, int stage, uint64_t seed = 0);
  StageModel(const StageModel&) = delete;
  StageModel& operator=(const StageModel&) = delete;

  struct Output {
    Tensor fake;  // [B, L, J, out]
    Tensor enc;   // [B, L, d] encoder output (what the discriminator's music branch reads)
  };
  // Teacher-forced generator pass. music [B, L, in_dim], dec_in [B, L, J, dec_in], noise
  // [B, L, noise dim] (config "noise"; undefined: zeros, the model's central dance).
  Output forward(const Tensor& music, const Tensor& dec_in, const std::vector<int>& lengths = {},
                 const Tensor& noise = {}) const;
  // The encoder output with the noise code added: what the decoder's memory is made from.
  Tensor encode(const Tensor& music, const std::vector<int>& lengths = {}, const Tensor& noise = {}) const;

  const ModelConfig& config() const { return cfg_; }
  int stage() const { return stage_; }
  const StageDims& dims() const { return cfg_.dims(stage_); }

  core::ParameterStore generator_params;    // "sK.encoder.*", "sK.decoder.*"
  core::ParameterStore discriminator_params;  // "sK.disc.*"
  Encoder encoder;
  MoTransDecoder decoder;
  Discriminator disc;
  Linear noise_proj;  // "sK.noise.proj": noise dim → d_model; undefined without a noise code
  // The space the generator works in (normalisation.hpp): identity until training sets it
  // from the data; saved with the weights ("sK.norm.*").
  StageNorm norm;

 private:
  ModelConfig cfg_;
  int stage_;
};

}  // namespace dancenet::model
