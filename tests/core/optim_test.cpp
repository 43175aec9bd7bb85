// Adam against its closed form and against torch.optim.Adam (committed fixture), StepLR,
// and the parameter registry.
#include "dancenet/core/parameter_store.hpp"
#include "dancenet/core/ops.hpp"
#include "dancenet/core/optim.hpp"
#include "dancenet/core/rng.hpp"
#include "dancenet/core/safetensors.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dancenet::core {
namespace {

TEST(Adam, MatchesTheClosedForm) {
  // With a constant gradient g, m_t = (1-β1^t) g and v_t = (1-β2^t) g², so every step moves
  // the parameter by lr · g / (|g| + eps·...) ≈ lr · sign(g); computed here in double.
  Tensor p = Tensor::from_vector({1.0f, -2.0f, 0.5f}, {3}).requires_grad_();
  const std::vector<double> g = {0.3, -1.5, 2e-3};
  AdamOptions o{0.01, 0.5, 0.999, 1e-8};
  Adam adam({{"p", p}}, o);
  std::vector<double> ref = {1.0, -2.0, 0.5}, m(3, 0), v(3, 0);
  for (int t = 1; t <= 5; ++t) {
    p.zero_grad();
    sum_all(mul(p, Tensor::from_vector({0.3f, -1.5f, 2e-3f}, {3}))).backward();
    adam.step();
    for (int i = 0; i < 3; ++i) {
      m[i] = o.beta1 * m[i] + (1 - o.beta1) * g[i];
      v[i] = o.beta2 * v[i] + (1 - o.beta2) * g[i] * g[i];
      const double mhat = m[i] / (1 - std::pow(o.beta1, t)), vhat = v[i] / (1 - std::pow(o.beta2, t));
      ref[i] -= o.lr * mhat / (std::sqrt(vhat) + o.eps);
      EXPECT_NEAR(p.data()[i], ref[i], 1e-6) << "step " << t << " element " << i;
    }
  }
  EXPECT_EQ(adam.steps(), 5);
}

TEST(Adam, SkipsParametersWithoutGradient) {
  Tensor a = Tensor::ones({2}).requires_grad_(), b = Tensor::ones({2}).requires_grad_();
  Adam adam({{"a", a}, {"b", b}}, {});
  sum_all(a).backward();
  adam.step();
  EXPECT_NE(a.data()[0], 1.0f);
  EXPECT_EQ(b.data()[0], 1.0f);
}

TEST(Adam, ClipsTheGlobalGradientNorm) {
  // Gradients (3, 4) and (12): global norm 13. Clipping to 6.5 halves both; a larger
  // limit leaves them alone; either way the norm before clipping is returned.
  Tensor a = Tensor::zeros({2}).requires_grad_(), b = Tensor::zeros({1}).requires_grad_();
  Adam adam({{"a", a}, {"b", b}}, {});
  auto backward = [&] {
    adam.zero_grad();
    add(sum_all(mul(a, Tensor::from_vector({3, 4}, {2}))), sum_all(mul(b, Tensor::from_vector({12}, {1}))))
        .backward();
  };
  backward();
  EXPECT_NEAR(adam.clip_grad_norm(20.0), 13.0, 1e-9);
  EXPECT_FLOAT_EQ(b.grad().data()[0], 12.0f);
  EXPECT_NEAR(adam.clip_grad_norm(6.5), 13.0, 1e-9);
  EXPECT_NEAR(a.grad().data()[0], 1.5, 1e-5);
  EXPECT_NEAR(a.grad().data()[1], 2.0, 1e-5);
  EXPECT_NEAR(b.grad().data()[0], 6.0, 1e-5);
}

TEST(Adam, MatchesPyTorchOnTheFixture) {
  SafeTensors f = read_safetensors(DANCENET_TEST_DATA "/core/torch_reference.safetensors");
  ParameterStore store;
  Tensor w = store.add("w", f.tensors.at("adam.w.init").clone());
  Tensor b = store.add("b", f.tensors.at("adam.b.init").clone());
  const Tensor& x = f.tensors.at("adam.x");
  const Tensor& y = f.tensors.at("adam.y");
  Adam adam(store, {0.05, 0.5, 0.999, 1e-8});
  StepLR sched{0.05, 0.5, {3, 6}};
  for (int k = 1; k <= 8; ++k) {
    adam.set_lr(sched.lr_at(k - 1));
    adam.zero_grad();
    mse_loss(add(matmul(x, w, /*transpose_b=*/true), b), y).backward();  // F.linear(x, w, b)
    adam.step();
    const Tensor& tw = f.tensors.at("adam.w.step" + std::to_string(k));
    const Tensor& tb = f.tensors.at("adam.b.step" + std::to_string(k));
    for (int64_t i = 0; i < tw.numel(); ++i) EXPECT_NEAR(w.data()[i], tw.data()[i], 2e-6) << "w step " << k;
    for (int64_t i = 0; i < tb.numel(); ++i) EXPECT_NEAR(b.data()[i], tb.data()[i], 2e-6) << "b step " << k;
  }
}

TEST(Adam, StateRoundTrips) {
  Tensor p = Tensor::ones({3}).requires_grad_();
  Adam a({{"p", p}}, {});
  sum_all(mul(p, p)).backward();
  a.step();
  Tensor q = Tensor::ones({3}).requires_grad_();
  Adam b({{"p", q}}, {});
  b.load_state(a.state(), a.steps());
  EXPECT_EQ(b.steps(), 1);
  EXPECT_EQ(b.state()[0].second.to_vector(), a.state()[0].second.to_vector());
  EXPECT_EQ(b.state()[1].second.to_vector(), a.state()[1].second.to_vector());
  EXPECT_THROW(b.load_state({}, 1), std::runtime_error);
}

TEST(StepLR, MultipliesByGammaAtMilestones) {
  StepLR s{2e-4, 0.1, {100000, 200000}};
  EXPECT_DOUBLE_EQ(s.lr_at(0), 2e-4);
  EXPECT_DOUBLE_EQ(s.lr_at(99999), 2e-4);
  EXPECT_NEAR(s.lr_at(100000), 2e-5, 1e-18);
  EXPECT_NEAR(s.lr_at(250000), 2e-6, 1e-18);
}

TEST(ParameterStore, RegistersByDottedNameInOrder) {
  ParameterStore store;
  Rng rng(3);
  // A linear layer 4 → 3, a per-joint linear layer 8 → 5 over 24 joints and a per-joint
  // layer norm over 5 (the model's params.hpp layers register these), with PyTorch's init:
  // U(±1/sqrt(fan_in)) for weights and biases, γ = 1, β = 0.
  const float fc_bound = 0.5f, jl_bound = 1.0f / std::sqrt(8.0f);
  Tensor fc_weight = store.add("s1.encoder.in_proj.weight", rng.uniform({3, 4}, -fc_bound, fc_bound));
  store.add("s1.encoder.in_proj.bias", rng.uniform({3}, -fc_bound, fc_bound));
  Tensor jl_weight = store.add("s1.decoder.mem_proj.weight", rng.uniform({24, 5, 8}, -jl_bound, jl_bound));
  Tensor jl_bias = store.add("s1.decoder.mem_proj.bias", rng.uniform({24, 5}, -jl_bound, jl_bound));
  Tensor ln_weight = store.add("s1.decoder.norm.weight", Tensor::ones({24, 5}));
  Tensor ln_bias = store.add("s1.decoder.norm.bias", Tensor::zeros({24, 5}));
  ASSERT_EQ(store.size(), 6u);
  EXPECT_EQ(store.items()[0].first, "s1.encoder.in_proj.weight");
  EXPECT_EQ(store.items()[5].first, "s1.decoder.norm.bias");
  EXPECT_EQ(store.at("s1.decoder.mem_proj.weight").shape(), (Shape{24, 5, 8}));
  EXPECT_EQ(store.numel(), 12 + 3 + 24 * 40 + 24 * 5 + 2 * 24 * 5);
  EXPECT_TRUE(store.at("s1.encoder.in_proj.weight").requires_grad());
  EXPECT_THROW(store.add("s1.decoder.norm.bias", Tensor::ones({1})), std::invalid_argument);
  EXPECT_THROW(store.add("", Tensor::ones({1})), std::invalid_argument);
  EXPECT_THROW(store.at("nope"), std::out_of_range);
  for (float v : fc_weight.to_vector()) EXPECT_LE(std::abs(v), fc_bound);
  for (float v : jl_weight.to_vector()) EXPECT_LE(std::abs(v), jl_bound);
  // load() writes in place: the handle add() returned sees the new values.
  auto values = store.to_map();
  values["s1.encoder.in_proj.weight"] = Tensor::full({3, 4}, 0.25f);
  store.load(values);
  EXPECT_EQ(fc_weight.data()[0], 0.25f);
  values["s1.encoder.in_proj.weight"] = Tensor::full({4, 3}, 0.25f);
  try {
    store.load(values);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("[3, 4]"), std::string::npos) << e.what();
  }
  EXPECT_EQ(fc_weight.data()[0], 0.25f);
  // The handles are the parameters the ops see: gradients land in the store's entries.
  Tensor x = rng.normal({24, 2, 8});
  Tensor y = add(bmm(x, jl_weight, /*transpose_b=*/true), jl_bias.reshape({24, 1, 5}));
  EXPECT_EQ(y.shape(), (Shape{24, 2, 5}));
  sum_all(add(mul(y, ln_weight.reshape({24, 1, 5})), ln_bias.reshape({24, 1, 5}))).backward();
  EXPECT_EQ(store.at("s1.decoder.mem_proj.weight").grad().shape(), (Shape{24, 5, 8}));
  EXPECT_EQ(store.at("s1.decoder.norm.bias").grad().to_vector(), std::vector<float>(24 * 5, 2.0f));
  store.zero_grad();
  EXPECT_FALSE(store.at("s1.decoder.norm.bias").grad().defined());
}

}  // namespace
}  // namespace dancenet::core
