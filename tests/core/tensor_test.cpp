// Tensor handle: construction, shapes, views sharing storage, and clear errors.
#include "dancenet/core/ops.hpp"
#include "dancenet/core/tensor.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace dancenet::core {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Tensor, ConstructionAndAccessors) {
  Tensor u;
  EXPECT_FALSE(u.defined());
  Tensor z = Tensor::zeros({2, 3});
  EXPECT_EQ(z.ndim(), 2);
  EXPECT_EQ(z.numel(), 6);
  EXPECT_EQ(z.dim(-1), 3);
  EXPECT_EQ(z.dim(0), 2);
  for (float v : z.to_vector()) EXPECT_EQ(v, 0.0f);
  Tensor f = Tensor::full({4}, 2.5f);
  for (float v : f.to_vector()) EXPECT_EQ(v, 2.5f);
  Tensor s = Tensor::scalar(3.0f);
  EXPECT_EQ(s.ndim(), 0);
  EXPECT_EQ(s.item(), 3.0f);
  Tensor v = Tensor::from_vector({1, 2, 3, 4, 5, 6}, {3, 2});
  EXPECT_EQ(v.data()[3], 4.0f);
  EXPECT_STREQ(v.op(), "leaf");
  EXPECT_EQ(reinterpret_cast<uintptr_t>(v.data()) % 64, 0u);
}

TEST(Tensor, ViewsShareStorage) {
  Tensor t = Tensor::from_vector({0, 1, 2, 3, 4, 5}, {3, 2});
  Tensor r = t.reshape({2, -1});
  EXPECT_EQ(r.shape(), (Shape{2, 3}));
  Tensor s = t.slice(1, 3);
  EXPECT_EQ(s.shape(), (Shape{2, 2}));
  EXPECT_EQ(s.data()[0], 2.0f);
  t.data()[2] = 42.0f;
  EXPECT_EQ(r.data()[2], 42.0f);
  EXPECT_EQ(s.data()[0], 42.0f);
  Tensor c = t.clone();
  t.data()[0] = -1.0f;
  EXPECT_EQ(c.data()[0], 0.0f);
  Tensor d = t.detach();
  EXPECT_EQ(d.data(), t.data());
}

TEST(Tensor, ErrorsNameShapes) {
  EXPECT_NE(error_of([] { Tensor::from_vector({1, 2, 3}, {2, 2}); }).find("[2, 2]"), std::string::npos);
  EXPECT_NE(error_of([] { Tensor::zeros({1, 2, 3, 4, 5}); }).find("more than 4 dims"), std::string::npos);
  Tensor t = Tensor::zeros({2, 3});
  EXPECT_NE(error_of([&] { t.dim(2); }).find("axis 2 out of range for shape [2, 3]"), std::string::npos);
  EXPECT_NE(error_of([&] { t.reshape({4, 2}); }).find("[2, 3]"), std::string::npos);
  EXPECT_NE(error_of([&] { t.slice(1, 3); }).find("out of range"), std::string::npos);
  EXPECT_NE(error_of([&] { t.item(); }).find("not a single value"), std::string::npos);
  EXPECT_NE(error_of([&] { add(t, Tensor::zeros({4})); }).find("[2, 3] and [4] do not broadcast"), std::string::npos);
  EXPECT_NE(error_of([&] {
              matmul(t, Tensor::zeros({2, 3}));
            }).find("cannot multiply [2, 3] by [2, 3]"),
            std::string::npos);
  EXPECT_NE(error_of([&] { sum(t, -3); }).find("axis -3 out of range"), std::string::npos);
  EXPECT_THROW(Tensor().shape(), std::logic_error);
}

TEST(Tensor, ForwardValues) {
  Tensor a = Tensor::from_vector({1, 2, 3, 4, 5, 6}, {2, 3});
  Tensor b = Tensor::from_vector({10, 20, 30}, {3});
  EXPECT_EQ(add(a, b).to_vector(), (std::vector<float>{11, 22, 33, 14, 25, 36}));
  EXPECT_EQ(mul(a, Tensor::from_vector({2, 3}, {2, 1})).to_vector(), (std::vector<float>{2, 4, 6, 12, 15, 18}));
  Tensor m = matmul(a, Tensor::from_vector({1, 0, 0, 1, 1, 1}, {3, 2}));
  EXPECT_EQ(m.to_vector(), (std::vector<float>{4, 5, 10, 11}));
  EXPECT_EQ(sum(a, 0).to_vector(), (std::vector<float>{5, 7, 9}));
  EXPECT_EQ(mean(a, 1).to_vector(), (std::vector<float>{2, 5}));
  EXPECT_EQ(sum_all(a).item(), 21.0f);
}

}  // namespace
}  // namespace dancenet::core

#include "core/allocator.hpp"

namespace dancenet::core {
namespace {

TEST(Storage, SizeClassesBoundTheSlackAndAlign) {
  for (size_t bytes : {size_t(0), size_t(4), size_t(100), size_t(4096), size_t(4097), size_t(3 << 20),
                       size_t(786432 * 4), size_t(1) << 30}) {
    const size_t cap = storage_capacity(bytes);
    EXPECT_GE(cap, bytes);
    EXPECT_EQ(cap % 64, 0u) << bytes;
    EXPECT_LE(cap, bytes + bytes / 8 + 64) << bytes;
    void* p = storage_alloc(bytes);
    EXPECT_EQ(reinterpret_cast<uintptr_t>(p) % 64, 0u);
    storage_free(p, bytes);
  }
}

TEST(Tensor, EmptyTensorsFlowThroughOps) {
  Tensor e = Tensor::zeros({0, 4}).requires_grad_();
  Tensor w = Tensor::ones({3, 4}).requires_grad_();
  Tensor y = matmul(e, w, /*transpose_b=*/true);
  EXPECT_EQ(y.shape(), (Shape{0, 3}));
  sum_all(relu(y)).backward();
  EXPECT_EQ(w.grad().to_vector(), std::vector<float>(12, 0.0f));
  EXPECT_EQ(softmax(Tensor::zeros({0, 5})).numel(), 0);
  EXPECT_EQ(concat({e, e}, 0).shape(), (Shape{0, 4}));
}

}  // namespace
}  // namespace dancenet::core
