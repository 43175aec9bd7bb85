// Assembly of one stage's generator and discriminator.
#include "dancenet/model/stage_model.hpp"

#include <malloc.h>

#include <mutex>
#include <string>

namespace dancenet::model {
namespace {

// Training allocates and frees the same few-megabyte activations every iteration. glibc
// serves blocks that large with mmap/munmap by default, so every iteration page-faults
// and zero-fills them afresh (measured: ~30 % of a small-config iteration in the kernel).
// Raising the thresholds keeps them on the heap, where freed blocks are reused.
void keep_large_blocks_on_the_heap() {
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_MMAP_THRESHOLD, 512 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
  });
}

}  // namespace

StageModel::StageModel(const ModelConfig& cfg, int stage, uint64_t seed) : cfg_(cfg), stage_(stage) {
  keep_large_blocks_on_the_heap();
  const StageDims& sd = cfg.dims(stage);
  core::Rng rng(seed);
  const std::string pre = "s" + std::to_string(stage) + ".";
  encoder = Encoder(cfg, sd.in_dim, Builder(generator_params, rng, pre + "encoder."));
  decoder = MoTransDecoder(cfg, sd.dec_in, sd.out, Builder(generator_params, rng, pre + "decoder."));
  disc = Discriminator(cfg, stage, Builder(discriminator_params, rng, pre + "disc."));
  norm.output = ChannelNorm::identity(cfg.joints * sd.out);
  if (stage == 2) norm.key = ChannelNorm::identity(cfg.joints * cfg.stage1.out);
}

StageModel::Output StageModel::forward(const Tensor& music, const Tensor& dec_in, const std::vector<int>& lengths) const {
  Output o;
  o.enc = encoder.forward(music, lengths);
  o.fake = decoder.forward(dec_in, decoder.project_memory(o.enc), lengths);
  return o;
}

}  // namespace dancenet::model
