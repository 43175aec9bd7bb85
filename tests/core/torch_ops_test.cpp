// Forward values and input gradients of core's fused ops against PyTorch's on the same
// inputs (tests/fixtures/core/torch_reference.safetensors, tools/make_core_fixtures.py).
// The model's layer ops (layer_norm, bce_with_logits) are checked the same way in
// tests/model/torch_ops_test.cpp.
#include "dancenet/core/ops.hpp"

#include "common/torch_reference.hpp"

#include <gtest/gtest.h>

namespace dancenet::core {
namespace {

using test::check_against_torch;

TEST(TorchOps, Gelu) {
  check_against_torch("gelu", 1, [](auto& x) { return gelu(x[0]); });
}
TEST(TorchOps, Softmax) {
  check_against_torch("softmax", 1, [](auto& x) { return softmax(x[0]); });
}
TEST(TorchOps, LogSoftmax) {
  check_against_torch("log_softmax", 1, [](auto& x) { return log_softmax(x[0]); });
}

}  // namespace
}  // namespace dancenet::core
