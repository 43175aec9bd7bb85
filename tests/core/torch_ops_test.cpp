// Forward values and input gradients of core's fused ops against PyTorch's on the same
// inputs (tests/fixtures/core/torch_reference.safetensors, tools/make_core_fixtures.py).
#include "dancenet/core/ops.hpp"
#include "dancenet/core/safetensors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace dancenet::core {
namespace {

const SafeTensors& fixture() {
  static SafeTensors f = read_safetensors(DANCENET_TEST_DATA "/core/torch_reference.safetensors");
  return f;
}

void expect_close(const Tensor& a, const Tensor& b, double tol, const std::string& what) {
  ASSERT_EQ(a.shape(), b.shape()) << what;
  double worst = 0;
  for (int64_t i = 0; i < a.numel(); ++i)
    worst = std::max(worst, std::abs(double(a.data()[i]) - b.data()[i]) / std::max(1.0, std::abs(double(b.data()[i]))));
  EXPECT_LT(worst, tol) << what;
}

void check(const std::string& name, int inputs, const std::function<Tensor(const std::vector<Tensor>&)>& f) {
  const auto& t = fixture().tensors;
  std::vector<Tensor> in;
  for (int k = 0; k < inputs; ++k) in.push_back(t.at("ops." + name + ".in" + std::to_string(k)).clone().requires_grad_());
  Tensor out = f(in);
  expect_close(out, t.at("ops." + name + ".out"), 2e-6, name + " out");
  sum_all(mul(out, t.at("ops." + name + ".probe"))).backward();
  for (int k = 0; k < inputs; ++k)
    expect_close(in[k].grad(), t.at("ops." + name + ".grad" + std::to_string(k)), 1e-5, name + " grad " + std::to_string(k));
}

TEST(TorchOps, Gelu) { check("gelu", 1, [](auto& x) { return gelu(x[0]); }); }
TEST(TorchOps, LayerNorm) { check("layer_norm", 3, [](auto& x) { return layer_norm(x[0], x[1], x[2], 1e-5f); }); }
TEST(TorchOps, Softmax) { check("softmax", 1, [](auto& x) { return softmax(x[0]); }); }
TEST(TorchOps, LogSoftmax) { check("log_softmax", 1, [](auto& x) { return log_softmax(x[0]); }); }
TEST(TorchOps, BceWithLogits) { check("bce", 2, [](auto& x) { return bce_with_logits(x[0], x[1]).reshape({1}); }); }

}  // namespace
}  // namespace dancenet::core
