// Assembly of one stage's generator and discriminator.
#include "dancenet/model/stage_model.hpp"

#include <string>

namespace dancenet::model {

StageModel::StageModel(const ModelConfig& cfg, int stage, uint64_t seed) : cfg_(cfg), stage_(stage) {
  const StageDims& sd = cfg.dims(stage);
  core::Rng rng(seed);
  const std::string pre = "s" + std::to_string(stage) + ".";
  encoder = Encoder(cfg, sd.in_dim, Builder(generator_params, rng, pre + "encoder."));
  decoder = MoTransDecoder(cfg, sd.dec_in, sd.out, Builder(generator_params, rng, pre + "decoder."));
  disc = Discriminator(cfg, stage, Builder(discriminator_params, rng, pre + "disc."));
}

StageModel::Output StageModel::forward(const Tensor& music, const Tensor& dec_in, const std::vector<int>& lengths) const {
  Output o;
  o.enc = encoder.forward(music, lengths);
  o.fake = decoder.forward(dec_in, decoder.project_memory(o.enc), lengths);
  return o;
}

}  // namespace dancenet::model
