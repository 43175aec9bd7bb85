// Forward values and edge cases of ops beyond what gradcheck sees: masks, numerical
// stability, dropout statistics, and the index maps of the shape ops.
#include "dancenet/core/ops.hpp"
#include "dancenet/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dancenet::core {
namespace {

TEST(OpsValues, SoftmaxMaskedRows) {
  Tensor x = Tensor::from_vector({1, 2, 3, 4, 5, 6}, {2, 3});
  const float inf = INFINITY;
  Tensor mask = Tensor::from_vector({0, -inf, 0, -inf, -inf, -inf}, {2, 3});
  Tensor y = softmax(x, mask);
  const float e = std::exp(2.0f);
  EXPECT_NEAR(y.data()[0], 1 / (1 + e), 1e-6);
  EXPECT_EQ(y.data()[1], 0.0f);
  for (int i = 3; i < 6; ++i) EXPECT_EQ(y.data()[i], 0.0f);  // fully masked row: zeros, not NaN
  Tensor ly = log_softmax(x, mask);
  EXPECT_TRUE(std::isinf(ly.data()[1]) && ly.data()[1] < 0);
  EXPECT_NEAR(ly.data()[2], std::log(e / (1 + e)), 1e-6);
  // A [L, L] mask broadcasts over leading dims.
  Rng rng(1);
  Tensor s = rng.normal({2, 3, 4, 4});
  Tensor m = Tensor::zeros({4, 4});
  m.data()[1] = -inf;
  Tensor p = softmax(s, m);
  for (int r = 0; r < 2 * 3 * 4; ++r) {
    float total = 0;
    for (int c = 0; c < 4; ++c) total += p.data()[r * 4 + c];
    EXPECT_NEAR(total, 1.0f, 1e-6);
    if (r % 4 == 0) EXPECT_EQ(p.data()[r * 4 + 1], 0.0f);
  }
  EXPECT_THROW(softmax(s, Tensor::zeros({4, 3})), ShapeError);
  // Large logits do not overflow.
  Tensor big = softmax(Tensor::from_vector({1000, 1000}, {2}));
  EXPECT_FLOAT_EQ(big.data()[0], 0.5f);
}

TEST(OpsValues, MseLossIsAScalarMean) {
  const Tensor l = mse_loss(Tensor::from_vector({1, 2}, {2}), Tensor::from_vector({0, 0}, {2}));
  EXPECT_EQ(l.shape(), Shape{});
  EXPECT_NEAR(l.item(), 2.5f, 1e-6);
  EXPECT_THROW(mse_loss(Tensor::ones({2}), Tensor::ones({3})), ShapeError);
}

TEST(OpsValues, DropoutIsSeededAndScaled) {
  Tensor x = Tensor::ones({100000});
  Rng a(5), b(5);
  Tensor ya = dropout(x, 0.25f, a), yb = dropout(x, 0.25f, b);
  EXPECT_EQ(ya.to_vector(), yb.to_vector());
  int64_t kept = 0;
  for (float v : ya.to_vector()) {
    ASSERT_TRUE(v == 0.0f || std::abs(v - 1.0f / 0.75f) < 1e-6f);
    kept += v != 0.0f;
  }
  EXPECT_NEAR(kept / 100000.0, 0.75, 0.01);
  EXPECT_EQ(dropout(x, 0.5f, a, false).data(), x.data());  // identity outside training
  EXPECT_THROW(dropout(x, 1.0f, a), std::invalid_argument);
}

TEST(OpsValues, ShapeOpsMoveTheRightValues) {
  Tensor x = Tensor::from_vector({0, 1, 2, 3, 4, 5}, {2, 3});
  EXPECT_EQ(transpose(x, 0, 1).to_vector(), (std::vector<float>{0, 3, 1, 4, 2, 5}));
  EXPECT_EQ(transpose(x, 0, 1).shape(), (Shape{3, 2}));
  Tensor c = concat({x, Tensor::full({2, 1}, 9)}, 1);
  EXPECT_EQ(c.to_vector(), (std::vector<float>{0, 1, 2, 9, 3, 4, 5, 9}));
  EXPECT_EQ(narrow(x, 1, 1, 2).to_vector(), (std::vector<float>{1, 2, 4, 5}));
  auto parts = split(x, {2, 1}, 1);
  EXPECT_EQ(parts[1].to_vector(), (std::vector<float>{2, 5}));
  EXPECT_EQ(index_select(x, 0, {1, 1, 0}).to_vector(), (std::vector<float>{3, 4, 5, 3, 4, 5, 0, 1, 2}));
  EXPECT_THROW(index_select(x, 0, {2}), ShapeError);
  EXPECT_THROW(concat({x, Tensor::zeros({3, 3})}, 1), ShapeError);
  EXPECT_THROW(split(x, {2, 2}, 1), ShapeError);
  // 4-d transpose of the middle axes.
  Rng rng(2);
  Tensor t = rng.normal({2, 3, 4, 5});
  Tensor u = transpose(t, 1, 2);
  EXPECT_EQ(u.shape(), (Shape{2, 4, 3, 5}));
  EXPECT_EQ(u.data()[((1 * 4 + 2) * 3 + 1) * 5 + 3], t.data()[((1 * 3 + 1) * 4 + 2) * 5 + 3]);
}

}  // namespace
}  // namespace dancenet::core
