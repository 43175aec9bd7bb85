// Adam against its closed form and against torch.optim.Adam (committed fixture), its update
// of one part of the parameters, StepLR, and the parameter registry and its packing.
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

// Three parameters whose gradients are known: a [2, 3] ← 1..6, b [4] ← −1..−4, c [2] (none).
// Packed, they start at 0, 16 and 32 (multiples of 16 floats) in 48 values.
struct ThreeParameters {
  ParameterStore store;
  Tensor a = store.add("a", Tensor::from_vector({0.5f, -1, 2, 0, 1, 3}, {2, 3}));
  Tensor b = store.add("b", Tensor::from_vector({1, 2, 3, 4}, {4}));
  Tensor c = store.add("c", Tensor::from_vector({7, 8}, {2}));
  void backward() {
    add(sum_all(mul(a, Tensor::from_vector({1, 2, 3, 4, 5, 6}, {2, 3}))),
        sum_all(mul(b, Tensor::from_vector({-1, -2, -3, -4}, {4}))))
        .backward();
  }
  // The gradients in the packed layout (zero in the gaps and for c).
  static std::vector<float> packed_grads() {
    std::vector<float> g(48, 0.0f);
    for (int i = 0; i < 6; ++i) g[size_t(i)] = float(i + 1);
    for (int i = 0; i < 4; ++i) g[size_t(16 + i)] = -float(i + 1);
    return g;
  }
};

TEST(ParameterStore, PackedLayoutAlignsEveryStartTo16Floats) {
  const PackedLayout l = packed_layout({6, 4, 2, 16, 1});
  EXPECT_EQ(l.starts, (std::vector<int64_t>{0, 16, 32, 48, 64}));
  EXPECT_EQ(l.size, 80);  // a multiple of 16 too
  EXPECT_EQ(packed_layout(std::vector<int64_t>{}).size, 0);
  ThreeParameters t;
  EXPECT_EQ(t.store.packed_size(), 48);
  EXPECT_EQ(Adam(t.store, {}).packed_size(), 48);
}

TEST(Adam, StepOverPartsOfTheValuesIsTheWholeStepThere) {
  const AdamOptions o{0.1, 0.9, 0.999, 1e-8};
  const std::vector<float> grads = ThreeParameters::packed_grads();
  ThreeParameters whole, parts;
  Adam full(whole.store, o), part(parts.store, o);
  for (int t = 0; t < 3; ++t) {
    whole.store.zero_grad(), parts.store.zero_grad();
    whole.backward(), parts.backward();
    full.step();
    part.step(4, std::span<const float>(grads).subspan(4, 14));  // [4, 18): the end of a, a gap, the start of b
  }
  const std::vector<float> a0 = {0.5f, -1, 2, 0, 1, 3}, b0 = {1, 2, 3, 4};
  for (int i = 0; i < 6; ++i) EXPECT_FLOAT_EQ(parts.a.data()[i], i < 4 ? a0[i] : whole.a.data()[i]) << i;
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(parts.b.data()[i], i < 2 ? whole.b.data()[i] : b0[i]) << i;
  const auto mp = part.exp_avg_values(), mf = full.exp_avg_values();
  const auto vp = part.exp_avg_sq_values(), vf = full.exp_avg_sq_values();
  for (int i = 0; i < 48; ++i) {
    const bool in = (i >= 4 && i < 6) || (i >= 16 && i < 18);
    EXPECT_FLOAT_EQ(mp[i], in ? mf[i] : 0.0f) << i;
    EXPECT_FLOAT_EQ(vp[i], in ? vf[i] : 0.0f) << i;
  }
  // The moments are the named state's storage, at the packed places.
  EXPECT_EQ(full.state()[0].second.data(), mf.data());
  EXPECT_EQ(full.state()[2].second.data(), mf.data() + 16);
  // The whole range is step(); c, without a gradient, is skipped.
  ThreeParameters again;
  Adam split(again.store, o);
  for (int t = 0; t < 3; ++t) {
    again.store.zero_grad();
    again.backward();
    split.step(0, grads);
  }
  for (int i = 0; i < 6; ++i) EXPECT_EQ(again.a.data()[i], whole.a.data()[i]) << i;
  for (int i = 0; i < 4; ++i) EXPECT_EQ(again.b.data()[i], whole.b.data()[i]) << i;
  EXPECT_EQ(again.c.to_vector(), (std::vector<float>{7, 8}));
  EXPECT_EQ(split.steps(), 3);
  EXPECT_THROW(split.step(44, std::span<const float>(grads).subspan(0, 8)), std::out_of_range);
}

TEST(Adam, ClipScaleIsTorchs) {
  EXPECT_EQ(Adam::clip_scale(3.0, 5.0), 1.0);
  EXPECT_EQ(Adam::clip_scale(5.0, 5.0), 1.0);
  EXPECT_DOUBLE_EQ(Adam::clip_scale(10.0, 5.0), 5.0 / (10.0 + 1e-6));
}

TEST(ParameterStore, PackingKeepsTheValuesAndHandlesAndLaysThemOutInOrder) {
  ThreeParameters t;
  Tensor handle = t.a;  // as a layer holds it
  t.backward();         // gradients before packing move into their slices
  t.store.pack();
  ASSERT_TRUE(t.store.packed());
  ASSERT_EQ(t.store.packed_values().size(), 48u);
  EXPECT_EQ(handle.data(), t.store.packed_values().data());
  EXPECT_EQ(t.b.data(), t.store.packed_values().data() + 16);
  EXPECT_EQ(t.c.data(), t.store.packed_values().data() + 32);
  EXPECT_EQ(t.a.to_vector(), (std::vector<float>{0.5f, -1, 2, 0, 1, 3}));
  EXPECT_EQ(t.b.to_vector(), (std::vector<float>{1, 2, 3, 4}));
  EXPECT_EQ(t.c.to_vector(), (std::vector<float>{7, 8}));
  const auto grads = [&] { return std::vector<float>(t.store.packed_grads().begin(), t.store.packed_grads().end()); };
  EXPECT_EQ(grads(), ThreeParameters::packed_grads());
  EXPECT_EQ(t.b.grad().data(), t.store.packed_grads().data() + 16);
  EXPECT_FALSE(t.c.grad().defined());
  // Writes through the handle are writes to the block (an optimiser's step, a load).
  handle.data()[1] = 9;
  EXPECT_EQ(t.store.packed_values()[1], 9);
  // zero_grad arms the slices: a backward overwrites them (not accumulates) ...
  for (int k = 0; k < 2; ++k) {
    t.store.zero_grad();
    t.backward();
    t.store.settle_grads();
    EXPECT_EQ(grads(), ThreeParameters::packed_grads());
    EXPECT_EQ(t.a.grad().data(), t.store.packed_grads().data());
  }
  // ... and the slices no backward reached are zeroed, their grad() undefined.
  t.store.zero_grad();
  sum_all(mul_scalar(t.c, 2.0f)).backward();
  t.store.settle_grads();
  std::vector<float> only_c(48, 0.0f);
  only_c[32] = only_c[33] = 2;
  EXPECT_EQ(grads(), only_c);
  EXPECT_FALSE(t.a.grad().defined());
  // A gradient held elsewhere (Tensor::zero_grad dropped the slice) is copied in.
  t.b.zero_grad();
  sum_all(mul_scalar(t.b, 3.0f)).backward();
  t.store.settle_grads();
  EXPECT_EQ(t.store.packed_grads()[16], 3.0f);
  EXPECT_EQ(t.b.grad().data(), t.store.packed_grads().data() + 16);
  t.store.pack();  // a no-op
  EXPECT_EQ(handle.data(), t.store.packed_values().data());
  // Memory the caller owns must have the packed size.
  ThreeParameters u;
  std::vector<float> small(47), values(48), g(48, 1.0f);
  EXPECT_THROW(u.store.pack(small, g, true), std::logic_error);
  EXPECT_FALSE(u.store.packed());
  u.store.pack(values, g, true);
  EXPECT_EQ(u.b.data(), values.data() + 16);
  EXPECT_EQ(values[17], 2.0f);
  EXPECT_EQ(g[10], 0.0f);  // the gaps' gradients are zero
}

TEST(Adam, RefusesAnArmedGradientNoBackwardWrote) {
  ThreeParameters t;
  t.store.pack();
  Adam adam(t.store, {});
  t.store.zero_grad();
  sum_all(t.b).backward();  // a's slice stays armed: stale numbers until settle_grads
  EXPECT_THROW(adam.step(), std::logic_error);
  EXPECT_THROW(adam.clip_grad_norm(1.0), std::logic_error);
  t.store.settle_grads();
  adam.step();
  EXPECT_EQ(t.a.data()[0], 0.5f);  // no gradient: skipped
  EXPECT_NE(t.b.data()[0], 1.0f);
}

TEST(ParameterStore, PackingRefusesParametersWithViews) {
  ParameterStore store;
  Tensor w = store.add("w", Tensor::ones({2, 3}));
  const Tensor view = w.reshape({3, 2});
  try {
    store.pack();
    FAIL();
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("'w'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(store.packed());
}

}  // namespace
}  // namespace dancenet::core
