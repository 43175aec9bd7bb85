// Autograd engine: accumulation, shared subgraphs, NoGradGuard, freeing, deep graphs, errors.
#include "dancenet/core/autograd.hpp"
#include "dancenet/core/ops.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dancenet::core {
namespace {

TEST(Autograd, ChainRuleAndAccumulation) {
  Tensor x = Tensor::from_vector({1, 2, 3}, {3}).requires_grad_();
  Tensor y = sum_all(mul(x, x));  // d/dx = 2x
  EXPECT_STREQ(y.op(), "sum_all");
  y.backward();
  EXPECT_EQ(x.grad().to_vector(), (std::vector<float>{2, 4, 6}));
  sum_all(x).backward();  // accumulates
  EXPECT_EQ(x.grad().to_vector(), (std::vector<float>{3, 5, 7}));
  x.zero_grad();
  EXPECT_FALSE(x.grad().defined());
}

TEST(Autograd, DiamondGraphVisitsEachNodeOnce) {
  Tensor x = Tensor::from_vector({2}, {1}).requires_grad_();
  Tensor a = mul_scalar(x, 3.0f);
  Tensor y = sum_all(add(mul(a, a), a));  // 9x² + 3x → 18x + 3
  y.backward();
  EXPECT_FLOAT_EQ(x.grad().item(), 39.0f);
}

TEST(Autograd, NoGradGuardRecordsNothing) {
  Tensor x = Tensor::ones({2}).requires_grad_();
  {
    NoGradGuard g;
    EXPECT_FALSE(grad_enabled());
    Tensor y = mul(x, x);
    EXPECT_FALSE(y.requires_grad());
    EXPECT_STREQ(y.op(), "leaf");
  }
  EXPECT_TRUE(grad_enabled());
  EXPECT_TRUE(mul(x, x).requires_grad());
  EXPECT_FALSE(mul(Tensor::ones({2}), Tensor::ones({2})).requires_grad());
}

TEST(Autograd, GraphIsFreedAfterBackward) {
  Tensor x = Tensor::ones({4}).requires_grad_();
  std::weak_ptr<TensorImpl> mid;
  Tensor y;
  {
    Tensor m = exp(x);
    mid = m.impl_ptr();
    y = sum_all(m);
  }
  EXPECT_FALSE(mid.expired());  // kept alive by y's node
  y.backward();
  EXPECT_TRUE(mid.expired());  // freed with the graph
  EXPECT_THROW(y.backward(), std::logic_error);
  EXPECT_FLOAT_EQ(x.grad().data()[0], std::exp(1.0f));
}

TEST(Autograd, BackwardNeedsAScalar) {
  Tensor x = Tensor::ones({2, 3}).requires_grad_();
  try {
    mul_scalar(x, 2.0f).backward();
    FAIL();
  } catch (const ShapeError& e) {
    EXPECT_NE(std::string(e.what()).find("[2, 3]"), std::string::npos);
  }
  EXPECT_THROW(sum_all(Tensor::ones({2})).backward(), std::logic_error);
}

TEST(Autograd, LongChainsNeitherRecurseNorLeak) {
  Tensor x = Tensor::from_vector({1}, {1}).requires_grad_();
  Tensor y = x;
  for (int i = 0; i < 100000; ++i) y = add_scalar(y, 1e-6f);
  sum_all(y).backward();
  EXPECT_FLOAT_EQ(x.grad().item(), 1.0f);
  // And one that is dropped without backward: destroying it must not recurse either.
  Tensor z = x;
  for (int i = 0; i < 100000; ++i) z = add_scalar(z, 1e-6f);
  z = Tensor();
}

TEST(Autograd, RecordRejectsMisuse) {
  Tensor x = Tensor::ones({2}).requires_grad_();
  Tensor y = mul(x, x);
  EXPECT_THROW(record(y, "again", {x}, [](const Tensor&, std::vector<Tensor>&) {}), std::logic_error);
  EXPECT_THROW(record(x, "self", {x}, [](const Tensor&, std::vector<Tensor>&) {}), std::logic_error);
  EXPECT_THROW(y.requires_grad_(false), std::logic_error);
}

// A custom op recorded from outside core, the way model code writes fused ops.
Tensor square_custom(const Tensor& a) {
  Tensor out = Tensor::empty(a.shape());
  for (int64_t i = 0; i < a.numel(); ++i) out.data()[i] = a.data()[i] * a.data()[i];
  return record(out, "square_custom", {a}, [a](const Tensor& g, std::vector<Tensor>& grads) {
    for (int64_t i = 0; i < g.numel(); ++i) grads[0].data()[i] += 2.0f * a.data()[i] * g.data()[i];
  });
}

TEST(Autograd, CustomOpsRecordThemselves) {
  Tensor x = Tensor::from_vector({3, -1}, {2}).requires_grad_();
  Tensor y = square_custom(x);
  EXPECT_STREQ(y.op(), "square_custom");
  sum_all(y).backward();
  EXPECT_EQ(x.grad().to_vector(), (std::vector<float>{6, -2}));
}

// y = 2x, recorded with FirstGrad::take_fresh; with `touch` false its backward leaves the
// input's gradient alone.
Tensor doubled(const Tensor& x, bool touch) {
  Tensor y = mul_scalar(x.detach(), 2.0f);
  return record(y, "doubled", {x}, [touch](const Tensor& g, std::vector<Tensor>& grads) {
    if (!touch) return;
    const bool fresh = take_fresh(grads[0]);
    float* gx = grads[0].data();
    for (int64_t i = 0; i < g.numel(); ++i) gx[i] = (fresh ? 0.0f : gx[i]) + 2.0f * g.data()[i];
  }, FirstGrad::take_fresh);
}

TEST(Autograd, FreshGradientsAreWrittenOnceThenAccumulated) {
  Tensor x = Tensor::from_vector({1, -2}, {2}).requires_grad_();
  sum_all(add(doubled(x, true), doubled(x, true))).backward();  // the second one adds
  EXPECT_EQ(x.grad().to_vector(), (std::vector<float>{4, 4}));
  x.zero_grad();
  sum_all(add(x, x)).backward();  // one buffer, taken fresh by the first operand only
  EXPECT_EQ(x.grad().to_vector(), (std::vector<float>{2, 2}));
  x.zero_grad();
  sum_all(doubled(x, false)).backward();  // left untaken: zero-filled, not garbage
  EXPECT_EQ(x.grad().to_vector(), (std::vector<float>{0, 0}));
}

}  // namespace
}  // namespace dancenet::core
