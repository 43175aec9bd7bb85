// The model's fused layer ops against PyTorch on the same inputs: forward values and input
// gradients (tests/fixtures/core/torch_reference.safetensors, tools/make_core_fixtures.py;
// core's own ops are checked the same way in tests/core/torch_ops_test.cpp). The network's
// parity with the reference as a whole is tests/model/parity_test.cpp.
#include "dancenet/model/ops.hpp"

#include "common/torch_reference.hpp"

#include <gtest/gtest.h>

namespace dancenet::model::ops {
namespace {

using test::check_against_torch;

TEST(TorchModelOps, LayerNormShared) {
  check_against_torch("layer_norm", 3, [](auto& x) { return ops::layer_norm(x[0], x[1], x[2], 1e-5f); });
}
TEST(TorchModelOps, LayerNormPerJoint) {
  check_against_torch("layer_norm_joint", 3, [](auto& x) { return ops::layer_norm(x[0], x[1], x[2], 1e-5f); });
}
// F.binary_cross_entropy_with_logits(z, ones / zeros): a scalar of shape (), as ours.
TEST(TorchModelOps, BceWithLogitsReal) {
  check_against_torch("bce_real", 1, [](auto& x) { return ops::bce_with_logits(x[0], true); });
}
TEST(TorchModelOps, BceWithLogitsFake) {
  check_against_torch("bce_fake", 1, [](auto& x) { return ops::bce_with_logits(x[0], false); });
}

}  // namespace
}  // namespace dancenet::model::ops
