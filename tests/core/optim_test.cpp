// Adam against its closed form and against torch.optim.Adam (committed fixture), StepLR,
// and the parameter registry.
#include "dancenet/core/nn.hpp"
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
    mse_loss(linear(x, w, b), y).backward();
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
  Linear fc(store, "s1.encoder.in_proj", 4, 3, rng);
  JointLinear jl(store, "s1.decoder.mem_proj", 24, 8, 5, rng);
  LayerNorm ln(store, "s1.decoder.norm", 5, 1e-5f, 24);
  ASSERT_EQ(store.size(), 6u);
  EXPECT_EQ(store.items()[0].first, "s1.encoder.in_proj.weight");
  EXPECT_EQ(store.items()[5].first, "s1.decoder.norm.bias");
  EXPECT_EQ(store.at("s1.decoder.mem_proj.weight").shape(), (Shape{24, 5, 8}));
  EXPECT_EQ(store.numel(), 12 + 3 + 24 * 40 + 24 * 5 + 2 * 24 * 5);
  EXPECT_THROW(store.add("s1.decoder.norm.bias", Tensor::ones({1})), std::invalid_argument);
  EXPECT_THROW(store.at("nope"), std::out_of_range);
  // Init bounds as PyTorch: U(±1/sqrt(fan_in)).
  for (float v : fc.weight.to_vector()) EXPECT_LE(std::abs(v), 0.5f);
  for (float v : jl.weight.to_vector()) EXPECT_LE(std::abs(v), 1.0f / std::sqrt(8.0f));
  // load() writes in place: the layer's handle sees the new values.
  auto values = store.to_map();
  values["s1.encoder.in_proj.weight"] = Tensor::full({3, 4}, 0.25f);
  store.load(values);
  EXPECT_EQ(fc.weight.data()[0], 0.25f);
  values["s1.encoder.in_proj.weight"] = Tensor::full({4, 3}, 0.25f);
  try {
    store.load(values);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("[3, 4]"), std::string::npos) << e.what();
  }
  EXPECT_EQ(fc.weight.data()[0], 0.25f);
  // Layers compute what their ops do.
  Tensor x = rng.normal({24, 2, 8});
  Tensor y = jl.forward(x);
  EXPECT_EQ(y.shape(), (Shape{24, 2, 5}));
  EXPECT_EQ(ln.forward(y).shape(), (Shape{24, 2, 5}));
  EXPECT_EQ(fc.forward(rng.normal({7, 4})).shape(), (Shape{7, 3}));
}

}  // namespace
}  // namespace dancenet::core
