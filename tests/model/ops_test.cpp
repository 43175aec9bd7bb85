// Every op of DANCENET_MODEL_OPS against central finite differences (core's gradcheck
// harness, double differences of float32 evaluations) in one table, with a test that the
// table covers the list and one that no op is also in core's list; and clear errors for bad
// shapes.
#include "dancenet/model/ops.hpp"

#include "dancenet/core/gradcheck.hpp"
#include "dancenet/core/ops.hpp"
#include "dancenet/core/rng.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <string>

namespace dancenet::model::ops {
namespace {

using Fn = std::function<Tensor(const std::vector<Tensor>&)>;

Tensor randn(core::Rng& rng, const core::Shape& s, float scale = 1.0f) { return rng.normal(s, 0.0f, scale); }

// One finite-difference case: `op` is the graph name (DANCENET_MODEL_OPS) the output's node
// must carry, so a case cannot claim an op it does not exercise.
struct Case {
  std::string op, label;
  Fn fn;
  std::vector<Tensor> inputs;
  double tol = 5e-3;
};

std::vector<Case> cases() {
  core::Rng rng(1);
  const auto tree = std::make_shared<kernels::KinematicTree>(kernels::KinematicTree::from_parents(
      {-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19, 20, 21}));
  std::vector<Case> c = {
      {"joint_linear", "per joint", [](const auto& in) { return ops::joint_linear(in[0], in[1], in[2]); },
       {randn(rng, {3, 5, 4}), randn(rng, {3, 6, 4}), randn(rng, {3, 6})}},
      {"joint_linear", "shared input", [](const auto& in) { return ops::joint_linear(in[0], in[1], in[2]); },
       {randn(rng, {5, 4}), randn(rng, {3, 6, 4}), randn(rng, {3, 6})}},
      {"linear", "", [](const auto& in) { return ops::linear(in[0], in[1], in[2]); },
       {randn(rng, {2, 3, 4}), randn(rng, {5, 4}), randn(rng, {5})}},
      {"linear_act", "leaky relu", [](const auto& in) { return ops::linear(in[0], in[1], in[2], 0.2f); },
       {randn(rng, {2, 3, 4}), randn(rng, {5, 4}), randn(rng, {5})}, 2e-2},
      {"linear_act", "relu", [](const auto& in) { return ops::linear(in[0], in[1], in[2], 0.0f); },
       {randn(rng, {2, 3, 4}), randn(rng, {5, 4}), randn(rng, {5})}, 2e-2},
      {"layer_norm", "per joint", [](const auto& in) { return ops::layer_norm(in[0], in[1], in[2], 1e-5f); },
       {randn(rng, {3, 4, 6}, 2.0f), randn(rng, {3, 6}), randn(rng, {3, 6})}},
      {"layer_norm", "shared", [](const auto& in) { return ops::layer_norm(in[0], in[1], in[2], 1e-5f); },
       {randn(rng, {2, 4, 6}, 2.0f), randn(rng, {6}), randn(rng, {6})}},
      {"fkik_block", "", [tree](const auto& in) { return ops::fkik_block(in[0], in[1], in[2], in[3], in[4], *tree, 0.2f); },
       {randn(rng, {24, 2, 3}), randn(rng, {24, 3, 3}, 0.5f), randn(rng, {24, 3}), randn(rng, {24, 3, 3}, 0.5f),
        randn(rng, {24, 3})},
       2e-2},  // LeakyReLU kinks make central differences approximate
      {"mha", "padded", [](const auto& in) { return ops::mha(in[0], in[1], in[2], 2, {5, 3}); },
       {randn(rng, {2, 5, 4}), randn(rng, {2, 5, 4}), randn(rng, {2, 5, 4})}},
      {"to_joint_major", "", [](const auto& in) { return ops::to_joint_major(in[0]); }, {randn(rng, {2, 3, 4, 2})}},
      {"from_joint_major", "", [](const auto& in) { return ops::from_joint_major(in[0], 2); }, {randn(rng, {4, 6, 2})}},
      {"time_mean", "padded", [](const auto& in) { return ops::time_mean(in[0], {3, 1}); }, {randn(rng, {2, 3, 4})}},
      {"concat_columns", "", [](const auto& in) { return ops::concat_columns(in[0], in[1]); },
       {randn(rng, {2, 3}), randn(rng, {2, 5})}},
      {"concat_rows", "", [](const auto& in) { return ops::concat_rows(in[0], in[1]); },
       {randn(rng, {2, 3}), randn(rng, {1, 3})}},
      {"bce_with_logits", "real", [](const auto& in) { return ops::bce_with_logits(in[0], true); }, {randn(rng, {5}, 3.0f)}},
      {"bce_with_logits", "fake", [](const auto& in) { return ops::bce_with_logits(in[0], false); }, {randn(rng, {5}, 3.0f)}},
      {"mse", "padded", [](const auto& in) { return ops::mse(in[0], in[1], {2, 3}); },
       {randn(rng, {2, 3, 2}), randn(rng, {2, 3, 2})}},
      {"add_scaled", "", [](const auto& in) { return ops::add_scaled(in[0], in[1], 10.0f); },
       {randn(rng, {}), randn(rng, {})}},
  };
  for (bool causal : {true, false})
    for (std::vector<int> lens : {std::vector<int>{}, std::vector<int>{19, 7}})
      c.push_back({"lla", std::string(causal ? "causal" : "cross") + (lens.empty() ? "" : " padded"),
                   [causal, lens](const auto& in) { return ops::lla(in[0], in[1], in[2], in[3], 2, causal, lens); },
                   {randn(rng, {2, 38, 3}), randn(rng, {2, 38, 3}), randn(rng, {2, 38, 3}), randn(rng, {2, 17})}});
  return c;
}

TEST(ModelOps, TableCoversEveryOp) {
  std::set<std::string> covered;
  for (const Case& c : cases()) covered.insert(c.op);
#define DANCENET_CHECK_COVERED(fn, name, file) EXPECT_TRUE(covered.count(name)) << "no finite-difference case for op " << name;
  DANCENET_MODEL_OPS(DANCENET_CHECK_COVERED)
#undef DANCENET_CHECK_COVERED
}

// One op layer: no graph name is both a core op and a model op (the network's linear,
// joint_linear, layer_norm and bce_with_logits are the model's only).
TEST(ModelOps, NoNameIsAlsoACoreOp) {
  std::set<std::string> core_ops;
#define DANCENET_LIST_CORE(fn, name, file) core_ops.insert(name);
  DANCENET_CORE_OPS(DANCENET_LIST_CORE)
#undef DANCENET_LIST_CORE
#define DANCENET_CHECK_UNIQUE(fn, name, file) EXPECT_FALSE(core_ops.count(name)) << name << " is in both op lists";
  DANCENET_MODEL_OPS(DANCENET_CHECK_UNIQUE)
#undef DANCENET_CHECK_UNIQUE
  EXPECT_GT(core_ops.size(), 20u);
}

TEST(ModelOps, EveryOpMatchesFiniteDifferences) {
  // Each case reduced to Σ r ⊙ op(inputs) with a fixed random r, through core's harness.
  for (const Case& c : cases()) {
    const std::string what = c.op + (c.label.empty() ? "" : " (" + c.label + ")");
    std::vector<Tensor> tracked;
    for (const Tensor& t : c.inputs) tracked.push_back(t.clone().requires_grad_(true));
    const Tensor probe = c.fn(tracked);
    EXPECT_EQ(std::string(probe.op()), c.op) << what;
    core::Rng rng(99);
    const Tensor r = rng.normal(probe.shape());
    const auto res = core::gradcheck([&](const std::vector<Tensor>& in) { return core::sum_all(core::mul(c.fn(in), r)); },
                                     c.inputs);
    EXPECT_LT(res.max_rel_error, c.tol) << what << ": " << res.worst;
  }
}

TEST(ModelOps, BadShapesGiveClearErrors) {
  const Tensor x = Tensor::zeros({3, 4, 5});
  // One exception type for shapes, whichever layer the op is from.
  EXPECT_THROW(ops::joint_linear(x, Tensor::zeros({3, 6, 4}), Tensor::zeros({3, 6})), core::ShapeError);
  EXPECT_THROW(core::matmul(x, Tensor::zeros({6, 4})), core::ShapeError);
  EXPECT_THROW(ops::mse(x, Tensor::zeros({3, 4, 6})), core::ShapeError);
  EXPECT_THROW(core::mse_loss(x, Tensor::zeros({3, 4, 6})), core::ShapeError);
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
