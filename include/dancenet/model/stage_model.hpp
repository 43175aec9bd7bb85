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
  // Teacher-forced generator pass. music [B, L, in_dim], dec_in [B, L, J, dec_in].
  Output forward(const Tensor& music, const Tensor& dec_in, const std::vector<int>& lengths = {}) const;

  const ModelConfig& config() const { return cfg_; }
  int stage() const { return stage_; }
  const StageDims& dims() const { return cfg_.dims(stage_); }

  core::ParameterStore generator_params;    // "sK.encoder.*", "sK.decoder.*"
  core::ParameterStore discriminator_params;  // "sK.disc.*"
  Encoder encoder;
  MoTransDecoder decoder;
  Discriminator disc;
  // The space the generator works in (normalisation.hpp): identity until training sets it
  // from the data; saved with the weights ("sK.norm.*").
  StageNorm norm;

 private:
  ModelConfig cfg_;
  int stage_;
};

}  // namespace dancenet::model
