// Forward values of the model's layer ops beyond what the finite-difference table sees:
// the per-joint and shared linear layers against plain products, BCE's stability at large
// logits, and the scalar convention of the losses (shape {}, as core's and PyTorch's).
#include "dancenet/model/ops.hpp"

#include "dancenet/core/ops.hpp"
#include "dancenet/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dancenet::model::ops {
namespace {

TEST(ModelOpsValues, LinearLayersMatchPlainMatmul) {
  core::Rng rng(4);
  const Tensor x = rng.normal({3, 5, 4}), w = rng.normal({3, 2, 4}), b = rng.normal({3, 2});
  const Tensor y = ops::joint_linear(x, w, b);
  ASSERT_EQ(y.shape(), (core::Shape{3, 5, 2}));
  for (int j = 0; j < 3; ++j) {
    const Tensor xj = x.slice(j, j + 1).reshape({5, 4}), wj = w.slice(j, j + 1).reshape({2, 4});
    const Tensor bj = b.slice(j, j + 1).reshape({2});
    const Tensor ref = ops::linear(xj, wj, bj);
    const Tensor plain = core::add(core::matmul(xj, wj, /*transpose_b=*/true), bj);
    for (int i = 0; i < 10; ++i) {
      EXPECT_NEAR(y.data()[j * 10 + i], ref.data()[i], 1e-5);
      EXPECT_NEAR(ref.data()[i], plain.data()[i], 1e-5);
    }
  }
  // The shared-input form (the memory projection) is every joint reading the same rows.
  const Tensor shared = ops::joint_linear(x.slice(0, 1).reshape({5, 4}), w, b);
  const Tensor x0 = core::concat({x.slice(0, 1), x.slice(0, 1), x.slice(0, 1)}, 0);
  EXPECT_EQ(shared.to_vector(), ops::joint_linear(x0, w, b).to_vector());
  // Fused activation: LeakyReLU of the affine output.
  const Tensor act = ops::linear(x, w.slice(0, 1).reshape({2, 4}), b.slice(0, 1).reshape({2}), 0.2f);
  const Tensor lin = ops::linear(x, w.slice(0, 1).reshape({2, 4}), b.slice(0, 1).reshape({2}));
  for (int64_t i = 0; i < act.numel(); ++i)
    EXPECT_FLOAT_EQ(act.data()[i], lin.data()[i] > 0 ? lin.data()[i] : 0.2f * lin.data()[i]);
  EXPECT_THROW(ops::joint_linear(x, rng.normal({2, 2, 4}), rng.normal({2, 2})), core::ShapeError);
  EXPECT_THROW(ops::linear(x, w, b), core::ShapeError);
}

TEST(ModelOpsValues, BceWithLogitsIsStable) {
  // softplus(∓z) for real / fake, finite for |z| = 100.
  const Tensor z = Tensor::from_vector({100, -100, 0}, {3});
  EXPECT_NEAR(ops::bce_with_logits(z, true).item(), (100.0 + std::log(2.0)) / 3, 1e-4);
  EXPECT_NEAR(ops::bce_with_logits(z, false).item(), (100.0 + std::log(2.0)) / 3, 1e-4);
  EXPECT_NEAR(ops::bce_with_logits(Tensor::from_vector({100}, {1}), true).item(), 0.0, 1e-6);
  EXPECT_NEAR(ops::bce_with_logits(Tensor::from_vector({-100}, {1}), true).item(), 100.0, 1e-4);
  for (bool real : {true, false}) {
    const Tensor zg = Tensor::from_vector({-100, 100}, {2}).requires_grad_();
    ops::bce_with_logits(zg, real).backward();
    // d/dz mean softplus(s·z) = s·σ(s·z) / n with s = −1 (real) or +1 (fake).
    EXPECT_NEAR(zg.grad().data()[0], real ? -0.5f : 0.0f, 1e-6);
    EXPECT_NEAR(zg.grad().data()[1], real ? 0.0f : 0.5f, 1e-6);
    EXPECT_TRUE(std::isfinite(zg.grad().data()[0]) && std::isfinite(zg.grad().data()[1]));
  }
  EXPECT_THROW(ops::bce_with_logits(Tensor::zeros({2, 3}), true), core::ShapeError);
}

TEST(ModelOpsValues, LossesAreScalarsOfShapeEmpty) {
  core::Rng rng(5);
  const Tensor a = rng.normal({2, 3, 4}), b = rng.normal({2, 3, 4});
  const Tensor bce = ops::bce_with_logits(rng.normal({4}), false);
  const Tensor mse = ops::mse(a, b, {3, 1});
  const Tensor sum = ops::add_scaled(bce, mse, 10.0f);
  for (const Tensor* t : {&bce, &mse, &sum}) EXPECT_EQ(t->shape(), core::Shape{});
  EXPECT_FLOAT_EQ(sum.item(), bce.item() + 10.0f * mse.item());
  // The same convention as core's reductions, so the two mix without reshapes.
  EXPECT_EQ(core::add(mse, core::mse_loss(a, b)).shape(), core::Shape{});
  EXPECT_THROW(ops::add_scaled(a, mse, 1.0f), core::ShapeError);
}

}  // namespace
}  // namespace dancenet::model::ops
