// Every differentiable op of the model through core's gradcheck harness (central
// differences in double of float32 evaluations), on random inputs.
#include "dancenet/model/ops.hpp"

#include "dancenet/core/gradcheck.hpp"
#include "dancenet/core/ops.hpp"
#include "dancenet/core/rng.hpp"

#include <gtest/gtest.h>

namespace dancenet::model::ops {
namespace {

using Fn = std::function<Tensor(const std::vector<Tensor>&)>;

// Checks op(inputs) reduced to Σ r ⊙ op(inputs) with a fixed random r.
void check(const char* what, const Fn& op, std::vector<Tensor> inputs, double tol = 5e-3) {
  core::Rng rng(99);
  const Tensor probe = op(inputs);
  const Tensor r = rng.normal(probe.shape());
  const auto res = core::gradcheck([&](const std::vector<Tensor>& in) { return core::sum_all(core::mul(op(in), r)); },
                                   inputs);
  EXPECT_LT(res.max_rel_error, tol) << what << ": " << res.worst;
}

Tensor randn(core::Rng& rng, const core::Shape& s, float scale = 1.0f) { return rng.normal(s, 0.0f, scale); }

TEST(ModelOps, LinearLayers) {
  core::Rng rng(1);
  check("joint_linear", [](const auto& in) { return ops::joint_linear(in[0], in[1], in[2]); },
        {randn(rng, {3, 5, 4}), randn(rng, {3, 6, 4}), randn(rng, {3, 6})});
  check("joint_linear shared", [](const auto& in) { return ops::joint_linear(in[0], in[1], in[2]); },
        {randn(rng, {5, 4}), randn(rng, {3, 6, 4}), randn(rng, {3, 6})});
  check("linear", [](const auto& in) { return ops::linear(in[0], in[1], in[2]); },
        {randn(rng, {2, 3, 4}), randn(rng, {5, 4}), randn(rng, {5})});
}

TEST(ModelOps, LayerNorms) {
  core::Rng rng(2);
  check("layer_norm per joint", [](const auto& in) { return ops::layer_norm(in[0], in[1], in[2], 1e-5f); },
        {randn(rng, {3, 4, 6}, 2.0f), randn(rng, {3, 6}), randn(rng, {3, 6})});
  check("layer_norm", [](const auto& in) { return ops::layer_norm(in[0], in[1], in[2], 1e-5f); },
        {randn(rng, {2, 4, 6}, 2.0f), randn(rng, {6}), randn(rng, {6})});
}

TEST(ModelOps, LlaCausalCrossAndPadded) {
  core::Rng rng(3);
  for (bool causal : {true, false})
    for (std::vector<int> lens : {std::vector<int>{}, std::vector<int>{19, 7}})
      check(causal ? "lla causal" : "lla cross",
            [&](const auto& in) { return ops::lla(in[0], in[1], in[2], in[3], 2, causal, lens); },
            {randn(rng, {2, 38, 3}), randn(rng, {2, 38, 3}), randn(rng, {2, 38, 3}), randn(rng, {2, 17})});
}

TEST(ModelOps, FkIkBlock) {
  core::Rng rng(4);
  const auto tree = kernels::KinematicTree::from_parents({-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19, 20, 21});
  check("fkik_block", [&](const auto& in) { return ops::fkik_block(in[0], in[1], in[2], in[3], in[4], tree, 0.2f); },
        {randn(rng, {24, 2, 3}), randn(rng, {24, 3, 3}, 0.5f), randn(rng, {24, 3}), randn(rng, {24, 3, 3}, 0.5f),
         randn(rng, {24, 3})},
        2e-2);  // LeakyReLU kinks make central differences approximate
}

TEST(ModelOps, MultiHeadAttention) {
  core::Rng rng(5);
  check("mha", [](const auto& in) { return ops::mha(in[0], in[1], in[2], 2, {5, 3}); },
        {randn(rng, {2, 5, 4}), randn(rng, {2, 5, 4}), randn(rng, {2, 5, 4})});
}

TEST(ModelOps, ShapesReductionsAndLosses) {
  core::Rng rng(6);
  check("to_joint_major", [](const auto& in) { return ops::to_joint_major(in[0]); }, {randn(rng, {2, 3, 4, 2})});
  check("from_joint_major", [](const auto& in) { return ops::from_joint_major(in[0], 2); }, {randn(rng, {4, 6, 2})});
  check("time_mean", [](const auto& in) { return ops::time_mean(in[0], {3, 1}); }, {randn(rng, {2, 3, 4})});
  check("concat_columns", [](const auto& in) { return ops::concat_columns(in[0], in[1]); },
        {randn(rng, {2, 3}), randn(rng, {2, 5})});
  check("concat_rows", [](const auto& in) { return ops::concat_rows(in[0], in[1]); },
        {randn(rng, {2, 3}), randn(rng, {1, 3})});
  check("bce real", [](const auto& in) { return ops::bce_with_logits(in[0], true); }, {randn(rng, {5}, 3.0f)});
  check("bce fake", [](const auto& in) { return ops::bce_with_logits(in[0], false); }, {randn(rng, {5}, 3.0f)});
  check("mse padded", [](const auto& in) { return ops::mse(in[0], in[1], {2, 3}); }, {randn(rng, {2, 3, 2}), randn(rng, {2, 3, 2})});
  check("add_scaled", [](const auto& in) { return ops::add_scaled(in[0], in[1], 10.0f); },
        {randn(rng, {1}), randn(rng, {1})});
}

TEST(ModelOps, BadShapesGiveClearErrors) {
  const Tensor x = Tensor::zeros({3, 4, 5});
  EXPECT_THROW(ops::joint_linear(x, Tensor::zeros({3, 6, 4}), Tensor::zeros({3, 6})), std::runtime_error);
  EXPECT_THROW(ops::lla(x, x, x, Tensor::zeros({3, 16}), 2, true), std::runtime_error);
  EXPECT_THROW(ops::lla(x, x, x, Tensor::zeros({3, 17}), 3, true), std::runtime_error);
  EXPECT_THROW(ops::lla(x, x, x, Tensor::zeros({3, 17}), 2, true, {2, 9}), std::runtime_error);
  EXPECT_THROW(ops::mse(x, Tensor::zeros({3, 4, 6})), std::runtime_error);
  EXPECT_THROW(ops::time_mean(x, {4, 0, 1}), std::runtime_error);
  try {
    ops::layer_norm(x, Tensor::ones({3, 6}), Tensor::zeros({3, 6}), 1e-5f);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("layer_norm"), std::string::npos);
  }
}

}  // namespace
}  // namespace dancenet::model::ops
