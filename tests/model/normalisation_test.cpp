// The model's standardised space: statistics with constant channels, the round trip, the
// checkpoint entries, and generation that takes and gives raw numbers.
#include "dancenet/model/checkpoint.hpp"
#include "dancenet/model/generate.hpp"
#include "dancenet/model/normalisation.hpp"

#include "dancenet/core/rng.hpp"
#include "dancenet/core/safetensors.hpp"

#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dancenet::model {
namespace {

// tiny.json in the decoder's own terms: these tests compare generate's output with the
// decoder's, which the key-pose line (residual_knots, model/key_line.hpp) would offset.
ModelConfig tiny() {
  ModelConfig c = ModelConfig::load(std::string(DANCENET_SOURCE_DIR) + "/configs/tiny.json");
  c.training.residual_knots = model::KeyLine::kNone;
  return c;
}

// A normalisation with a spread per channel and every third channel constant.
ChannelNorm some_norm(int channels) {
  ChannelNorm n = ChannelNorm::identity(channels);
  for (int c = 0; c < channels; ++c) {
    n.mean[c] = 0.1f * float(c % 7) - 0.2f;
    n.std[c] = c % 3 == 0 ? 0.0f : 0.05f + 0.01f * float(c % 5);
  }
  return n;
}

TEST(ChannelNorm, FindsConstantChannelsFloorsTinySpreadsAndRoundTrips) {
  // Three channels: varying (std 2), constant at 1/3 (a fixed knot time, its spread only
  // rounding), barely moving.
  const ChannelNorm n = ChannelNorm::from_spread({1.0f, 1.0f / 3.0f, 5e-5f}, {2.0f, 1e-9f, 5e-5f});
  EXPECT_NEAR(n.mean[0], 1.0f, 1e-6);
  EXPECT_NEAR(n.std[0], 2.0f, 1e-6);
  EXPECT_TRUE(n.is_constant(1));
  EXPECT_FLOAT_EQ(n.mean[1], 1.0f / 3.0f);
  EXPECT_FLOAT_EQ(n.std[2], 1e-3f);  // 5e-5 is above the constant threshold, below the floor
  EXPECT_EQ(n.varying_channels(), 2);
  EXPECT_EQ(n.varying_mask(), (std::vector<float>{1, 0, 1}));
  std::vector<float> x = {5.0f, 0.9f, 0.0f};
  n.standardise(x.data(), 1);
  EXPECT_FLOAT_EQ(x[0], 2.0f);
  EXPECT_EQ(x[1], 0.0f);
  x[1] = 7.0f;  // whatever the network says, a constant channel restores to its constant
  n.restore(x.data(), 1);
  EXPECT_FLOAT_EQ(x[0], 5.0f);
  EXPECT_FLOAT_EQ(x[1], 1.0f / 3.0f);
  EXPECT_TRUE(ChannelNorm::identity(4).is_identity());
  EXPECT_FALSE(n.is_identity());
}

TEST(ChannelNorm, TheCheckpointCarriesItAndOldFilesKeepTheIdentity) {
  const test::TempDir tmp;
  StageModel s1(tiny(), 1, 3), s2(tiny(), 2, 4);
  s1.norm.output = some_norm(24 * 7);
  s2.norm.output = some_norm(24 * 56);
  s2.norm.key = some_norm(24 * 7);
  save_checkpoint(tmp.file("n.safetensors"), {&s1, &s2});
  const Checkpoint ck = load_checkpoint(tmp.file("n.safetensors"));
  EXPECT_EQ(ck.stage(1).norm.output.std, s1.norm.output.std);
  EXPECT_EQ(ck.stage(2).norm.output.mean, s2.norm.output.mean);
  EXPECT_EQ(ck.stage(2).norm.key.std, s2.norm.key.std);

  StageModel plain(tiny(), 1, 3);  // identity: nothing is written, the identity comes back
  save_checkpoint(tmp.file("p.safetensors"), {&plain});
  EXPECT_EQ(core::read_safetensors(tmp.file("p.safetensors")).tensors.count("s1.norm.output.mean"), 0u);
  EXPECT_TRUE(load_checkpoint(tmp.file("p.safetensors")).stage(1).norm.output.is_identity());

  // A spread with the wrong width or a negative value is refused, naming the entry.
  auto file = core::read_safetensors(tmp.file("n.safetensors"));
  file.tensors["s1.norm.output.std"] = Tensor::full({24 * 7}, -1.0f);
  core::write_safetensors(tmp.file("bad.safetensors"), file.tensors, file.metadata);
  try {
    load_checkpoint(tmp.file("bad.safetensors"));
    FAIL() << "a negative spread loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("s1.norm.output.std"), std::string::npos) << e.what();
  }
  file.tensors["s1.norm.output.std"] = Tensor::full({5}, 1.0f);
  core::write_safetensors(tmp.file("bad.safetensors"), file.tensors, file.metadata);
  EXPECT_THROW(load_checkpoint(tmp.file("bad.safetensors")), std::runtime_error);
}

TEST(ChannelNorm, GenerationReadsAndWritesRawNumbers) {
  // The same network under a normalisation generates, in raw numbers, what it generates in
  // its standardised space under the identity with standardised inputs, restored.
  for (int stage : {1, 2}) {
    StageModel m(tiny(), stage, 8);
    const StageDims sd = m.dims();
    core::Rng rng(2);
    const int L = 9;
    const Tensor music = rng.normal({1, L, sd.in_dim});
    const Tensor start = stage == 1 ? rng.normal({1, 24, 7}, 0.0f, 0.5f) : rng.normal({1, L + 1, 24, 7}, 0.0f, 0.5f);
    const Generated in_z = generate(m, music, [&] {  // identity model, standardised start
      Tensor s = start.detach().clone();
      some_norm(24 * 7).standardise(s.data(), s.numel() / (24 * 7));
      return s;
    }());
    m.norm.output = some_norm(24 * sd.out);
    if (stage == 2) m.norm.key = some_norm(24 * 7);
    if (stage == 1) {
      // Stage 1 feeds its outputs back: in raw space they pass through restore and
      // standardise, which zeroes constant channels, so compare only the first step.
      const Generated raw = generate(m, music, start);
      std::vector<float> want(in_z.output.data(), in_z.output.data() + 24 * 7);
      m.norm.output.restore(want.data(), 1);
      for (int k = 0; k < 24 * 7; ++k) ASSERT_NEAR(raw.output.data()[k], want[k], 1e-5f) << k;
      for (int k = 0; k < 24 * 7; k += 3) ASSERT_EQ(raw.output.data()[k], m.norm.output.mean[k]);  // constants
    } else {
      const Generated raw = generate(m, music, start);
      // Stage 2's own outputs are fed back standardised; the first interval sees zeros and
      // the standardised key poses in both runs.
      std::vector<float> want(in_z.output.data(), in_z.output.data() + 24 * 56);
      m.norm.output.restore(want.data(), 1);
      for (int k = 0; k < 24 * 56; ++k) ASSERT_NEAR(raw.output.data()[k], want[k], 1e-5f) << k;
    }
  }
}

}  // namespace
}  // namespace dancenet::model
