// Test helper: an op against PyTorch's answers in tests/fixtures/core/torch_reference.safetensors
// (tools/make_core_fixtures.py). For a fixture entry NAME the file holds the inputs
// ops.NAME.in<k>, torch's output ops.NAME.out, a random probe ops.NAME.probe and torch's
// input gradients ops.NAME.grad<k> of sum(out · probe). Core's ops (tests/core) and the
// model's fused ops (tests/model) are checked with the same harness.
#pragma once

#include "dancenet/core/ops.hpp"
#include "dancenet/core/safetensors.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace dancenet::test {

inline const core::SafeTensors& torch_reference() {
  static const core::SafeTensors f = core::read_safetensors(DANCENET_TEST_DATA "/core/torch_reference.safetensors");
  return f;
}

// Same shape, and every element within `tol` (relative above 1, absolute below).
inline void expect_close_to_torch(const core::Tensor& a, const core::Tensor& b, double tol, const std::string& what) {
  ASSERT_EQ(a.shape(), b.shape()) << what;
  double worst = 0;
  for (int64_t i = 0; i < a.numel(); ++i)
    worst = std::max(worst, std::abs(double(a.data()[i]) - b.data()[i]) / std::max(1.0, std::abs(double(b.data()[i]))));
  EXPECT_LT(worst, tol) << what;
}

// Runs f on the fixture's inputs of `name`: output within 2e-6, input gradients within 1e-5.
inline void check_against_torch(const std::string& name, int inputs,
                                const std::function<core::Tensor(const std::vector<core::Tensor>&)>& f) {
  const auto& t = torch_reference().tensors;
  std::vector<core::Tensor> in;
  for (int k = 0; k < inputs; ++k)
    in.push_back(t.at("ops." + name + ".in" + std::to_string(k)).clone().requires_grad_());
  const core::Tensor out = f(in);
  expect_close_to_torch(out, t.at("ops." + name + ".out"), 2e-6, name + " out");
  core::sum_all(core::mul(out, t.at("ops." + name + ".probe"))).backward();
  for (int k = 0; k < inputs; ++k)
    expect_close_to_torch(in[k].grad(), t.at("ops." + name + ".grad" + std::to_string(k)), 1e-5,
                          name + " grad " + std::to_string(k));
}

}  // namespace dancenet::test
