// Assembly of one stage's generator and discriminator.
#include "dancenet/model/stage_model.hpp"

#include "dancenet/core/ops.hpp"

#include <malloc.h>

#include <mutex>
#include <stdexcept>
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
  if (cfg.noise.dim > 0) noise_proj = Builder(generator_params, rng, pre + "noise.").linear("proj", cfg.noise.dim, cfg.encoder.d_model);
  norm.output = ChannelNorm::identity(cfg.joints * sd.out);
  if (stage == 2) norm.key = ChannelNorm::identity(cfg.joints * cfg.stage1.out);
}

Tensor phrase_noise(int batch, int steps, int dim, int phrase_steps, uint64_t seed) {
  if (batch <= 0 || steps < 0 || dim <= 0 || phrase_steps <= 0)
    throw std::runtime_error("phrase noise needs positive sizes");
  core::Rng rng(seed);
  std::vector<float> z(size_t(batch) * steps * dim);
  std::vector<float> code(dim);
  for (int b = 0; b < batch; ++b)
    for (int t = 0; t < steps; ++t) {
      if (t % phrase_steps == 0) rng.fill_normal(code.data(), dim);
      std::copy(code.begin(), code.end(), z.begin() + (size_t(b) * steps + t) * dim);
    }
  return Tensor::from_vector(std::move(z), {batch, steps, dim});
}

Tensor StageModel::encode(const Tensor& music, const std::vector<int>& lengths, const Tensor& noise) const {
  const Tensor enc = encoder.forward(music, lengths);
  if (!noise_proj.weight.defined()) return enc;
  if (!noise.defined()) return core::add(enc, noise_proj.bias);  // the zero code
  const core::Shape want{music.dim(0), music.dim(1), cfg_.noise.dim};
  if (noise.shape() != want)
    throw core::ShapeError("noise " + core::shape_str(noise.shape()) + " should be " + core::shape_str(want));
  return core::add(enc, noise_proj(noise));
}

StageModel::Output StageModel::forward(const Tensor& music, const Tensor& dec_in, const std::vector<int>& lengths,
                                       const Tensor& noise) const {
  Output o;
  o.enc = encode(music, lengths, noise);
  o.fake = decoder.forward(dec_in, decoder.project_memory(o.enc), lengths);
  return o;
}

}  // namespace dancenet::model
