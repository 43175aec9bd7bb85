// Every op of DANCENET_CORE_OPS against central finite differences (gradcheck), one table
// row per op with its inputs and tolerance. A test also checks that the table covers the
// whole op list, so a new op cannot land without a gradient test.
#include "dancenet/core/autograd.hpp"
#include "dancenet/core/gradcheck.hpp"
#include "dancenet/core/ops.hpp"
#include "dancenet/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>
#include <string>

namespace dancenet::core {
namespace {

using Fn = std::function<Tensor(const std::vector<Tensor>&)>;

struct Case {
  std::string op;       // the op's graph name (DANCENET_CORE_OPS)
  std::string variant;  // what this row exercises
  std::function<std::vector<Tensor>(Rng&)> inputs;
  std::function<Tensor(const std::vector<Tensor>&)> f;  // → op output (any shape)
  double tol;                                           // max relative error (gradcheck.hpp's definition)
  float eps = 1e-3f;
};

// Random inputs in [lo, hi).
std::function<std::vector<Tensor>(Rng&)> uniform_inputs(std::vector<Shape> shapes, float lo = -1.5f, float hi = 1.5f) {
  return [=](Rng& rng) {
    std::vector<Tensor> v;
    for (const Shape& s : shapes) v.push_back(rng.uniform(s, lo, hi));
    return v;
  };
}

// Values away from the kinks (|x| >= 0.1), so finite differences do not straddle them.
std::function<std::vector<Tensor>(Rng&)> away_from_zero(Shape s) {
  return [=](Rng& rng) {
    Tensor t = rng.uniform(s, 0.1f, 1.5f);
    Tensor sign = rng.uniform(s, 0.0f, 1.0f);
    for (int64_t i = 0; i < t.numel(); ++i)
      if (sign.data()[i] < 0.5f) t.data()[i] = -t.data()[i];
    return std::vector<Tensor>{t};
  };
}

// [n, n] additive mask: 0 on and below the diagonal, -inf above.
Tensor causal_mask(int64_t n) {
  Tensor m = Tensor::zeros({n, n});
  for (int64_t i = 0; i < n; ++i)
    for (int64_t j = i + 1; j < n; ++j) m.data()[i * n + j] = -INFINITY;
  return m;
}

std::vector<Case> cases() {
  using V = const std::vector<Tensor>&;
  return {
      {"reshape", "", uniform_inputs({{2, 3, 4}}),
       [](V x) {
         return x[0].reshape({4, -1});
       },
       1e-3},
      {"slice", "", uniform_inputs({{5, 3}}), [](V x) { return x[0].slice(1, 4); }, 1e-3},
      {"add", "same shape", uniform_inputs({{3, 4}, {3, 4}}), [](V x) { return add(x[0], x[1]); }, 1e-3},
      {"add", "trailing broadcast", uniform_inputs({{2, 3, 4}, {4}}), [](V x) { return add(x[0], x[1]); }, 1e-3},
      {"add", "size-1 dims", uniform_inputs({{2, 1, 4}, {3, 1}}), [](V x) { return add(x[0], x[1]); }, 1e-3},
      {"sub", "", uniform_inputs({{3}, {2, 3}}), [](V x) { return sub(x[0], x[1]); }, 1e-3},
      {"mul", "", uniform_inputs({{2, 3, 4}, {3, 4}}), [](V x) { return mul(x[0], x[1]); }, 1e-3},
      {"div", "",
       [](Rng& r) {
         return std::vector<Tensor>{r.uniform({2, 3}, -1, 1), r.uniform({3}, 0.5f, 2)};
       },
       [](V x) { return div(x[0], x[1]); }, 2e-3},
      {"div", "periodic numerator",
       [](Rng& r) {
         return std::vector<Tensor>{r.uniform({1, 4}, -1, 1), r.uniform({3, 4}, 0.5f, 2)};
       },
       [](V x) { return div(x[0], x[1]); }, 2e-3},
      {"add_scalar", "", uniform_inputs({{3, 2}}), [](V x) { return add_scalar(x[0], 0.7f); }, 1e-3},
      {"mul_scalar", "", uniform_inputs({{3, 2}}), [](V x) { return mul_scalar(x[0], -1.3f); }, 1e-3},
      {"pow_scalar", "", uniform_inputs({{3, 2}}, 0.3f, 2.0f), [](V x) { return pow_scalar(x[0], 2.5f); }, 2e-3},
      {"exp", "", uniform_inputs({{3, 4}}), [](V x) { return exp(x[0]); }, 2e-3},
      {"log", "", uniform_inputs({{3, 4}}, 0.3f, 3.0f), [](V x) { return log(x[0]); }, 2e-3},
      {"tanh", "", uniform_inputs({{3, 4}}), [](V x) { return tanh(x[0]); }, 1e-3},
      {"sigmoid", "", uniform_inputs({{3, 4}}), [](V x) { return sigmoid(x[0]); }, 1e-3},
      {"relu", "", away_from_zero({3, 4}), [](V x) { return relu(x[0]); }, 1e-3},
      {"leaky_relu", "", away_from_zero({3, 4}), [](V x) { return leaky_relu(x[0], 0.2f); }, 1e-3},
      {"gelu", "", uniform_inputs({{3, 4}}, -3, 3), [](V x) { return gelu(x[0]); }, 1e-3},
      {"matmul", "2d", uniform_inputs({{3, 4}, {4, 5}}), [](V x) { return matmul(x[0], x[1]); }, 2e-3},
      {"matmul", "3d × transposed", uniform_inputs({{2, 3, 4}, {5, 4}}), [](V x) { return matmul(x[0], x[1], true); },
       2e-3},
      {"bmm", "", uniform_inputs({{2, 3, 4}, {2, 4, 5}}), [](V x) { return bmm(x[0], x[1]); }, 2e-3},
      {"bmm", "transposed", uniform_inputs({{2, 3, 4}, {2, 5, 4}}), [](V x) { return bmm(x[0], x[1], true); }, 2e-3},
      {"transpose", "last two", uniform_inputs({{2, 3, 4}}), [](V x) { return transpose(x[0], 1, 2); }, 1e-3},
      {"transpose", "outer of 4d", uniform_inputs({{2, 3, 2, 2}}), [](V x) { return transpose(x[0], 0, -2); }, 1e-3},
      {"concat", "", uniform_inputs({{2, 3, 2}, {2, 1, 2}, {2, 2, 2}}),
       [](V x) {
         return concat({x[0], x[1], x[2]}, 1);
       },
       1e-3},
      {"narrow", "", uniform_inputs({{3, 5}}), [](V x) { return narrow(x[0], 1, 1, 3); }, 1e-3},
      {"narrow", "split", uniform_inputs({{4, 3}}),
       [](V x) {
         return split(x[0], {1, 3}, 0)[1];
       },
       2e-3},
      {"index_select", "repeats", uniform_inputs({{4, 3}}),
       [](V x) {
         return index_select(x[0], 0, {3, 0, 3, 1});
       },
       1e-3},
      {"index_select", "last axis", uniform_inputs({{2, 2, 4}}),
       [](V x) {
         return index_select(x[0], -1, {2, 2, 0});
       },
       1e-3},
      {"softmax", "", uniform_inputs({{2, 3, 5}}, -2, 2), [](V x) { return softmax(x[0]); }, 2e-3},
      {"softmax", "causal mask", uniform_inputs({{2, 4, 4}}, -2, 2), [](V x) { return softmax(x[0], causal_mask(4)); },
       2e-3},
      {"log_softmax", "", uniform_inputs({{3, 5}}, -2, 2), [](V x) { return log_softmax(x[0]); }, 2e-3},
      {"log_softmax", "finite mask", uniform_inputs({{4, 4}}, -2, 2),
       [](V x) {
         return log_softmax(x[0], Tensor::from_vector({0, -3, 1, 0}, {4}));
       },
       2e-3},
      {"dropout", "", uniform_inputs({{4, 8}}),
       [](V x) {
         Rng r(7);
         return dropout(x[0], 0.3f, r);
       },
       1e-3},
      {"mse_loss", "", uniform_inputs({{3, 4}, {3, 4}}), [](V x) { return mse_loss(x[0], x[1]); }, 1e-3},
      {"sum", "middle axis", uniform_inputs({{2, 3, 4}}), [](V x) { return sum(x[0], 1); }, 1e-3},
      {"sum", "last axis keepdim", uniform_inputs({{2, 3, 4}}), [](V x) { return sum(x[0], -1, true); }, 1e-3},
      {"mean", "", uniform_inputs({{2, 3, 4}}), [](V x) { return mean(x[0], 0); }, 1e-3},
      {"sum_all", "", uniform_inputs({{2, 3, 4}}), [](V x) { return sum_all(x[0]); }, 1e-3},
      {"mean_all", "", uniform_inputs({{2, 3, 4}}), [](V x) { return mean_all(x[0]); }, 1e-3},
  };
}

TEST(GradcheckOps, TableCoversEveryOp) {
  std::set<std::string> covered;
  for (const Case& c : cases()) covered.insert(c.op);
#define DANCENET_CHECK_COVERED(fn, name, file) EXPECT_TRUE(covered.count(name)) << "no gradcheck case for op " << name;
  DANCENET_CORE_OPS(DANCENET_CHECK_COVERED)
#undef DANCENET_CHECK_COVERED
}

TEST(GradcheckOps, EveryOpMatchesFiniteDifferences) {
  Rng rng(1234);
  for (const Case& c : cases()) {
    std::vector<Tensor> in = c.inputs(rng);
    // Project the output on fixed random weights so every output element matters.
    Tensor probe;
    {
      NoGradGuard ng;
      std::vector<Tensor> copies;
      for (const Tensor& t : in) copies.push_back(t.clone());
      probe = rng.uniform(c.f(copies).shape(), -1.0f, 1.0f);
    }
    Fn loss = [&](const std::vector<Tensor>& x) {
      Tensor y = c.f(x);
      return sum_all(mul(y, probe));
    };
    GradCheckResult r = gradcheck(loss, in, c.eps);
    EXPECT_LT(r.max_rel_error, c.tol) << c.op << " (" << c.variant << "): " << r.worst;
    // The graph records the op under its own name.
    std::vector<Tensor> leaves;
    for (const Tensor& t : in) leaves.push_back(t.clone().requires_grad_());
    EXPECT_STREQ(c.f(leaves).op(), c.op.c_str()) << c.variant;
  }
}

}  // namespace
}  // namespace dancenet::core

namespace dancenet::core {
namespace {

// The harness itself: a deliberately wrong backward (factor 1.1) must be caught.
TEST(Gradcheck, CatchesAWrongGradient) {
  auto wrong_square = [](const std::vector<Tensor>& x) {
    const Tensor& a = x[0];
    Tensor out = Tensor::empty(a.shape());
    for (int64_t i = 0; i < a.numel(); ++i) out.data()[i] = a.data()[i] * a.data()[i];
    out = record(out, "wrong_square", {a}, [a](const Tensor& g, std::vector<Tensor>& grads) {
      for (int64_t i = 0; i < g.numel(); ++i) grads[0].data()[i] += 2.2f * a.data()[i] * g.data()[i];
    });
    return sum_all(out);
  };
  GradCheckResult r = gradcheck(wrong_square, {Tensor::from_vector({1.0f, -2.0f, 3.0f}, {3})});
  EXPECT_GT(r.max_rel_error, 0.05);
  EXPECT_NE(r.worst.find("input 0 element"), std::string::npos) << r.worst;
  Tensor x = Tensor::from_vector({1.0f, -2.0f, 3.0f}, {3});
  GradCheckResult ok = gradcheck([](const std::vector<Tensor>& v) { return sum_all(mul(v[0], v[0])); }, {x});
  EXPECT_LT(ok.max_rel_error, 1e-3) << ok.worst;
  EXPECT_EQ(x.to_vector(), (std::vector<float>{1.0f, -2.0f, 3.0f}));  // inputs untouched
}

}  // namespace
}  // namespace dancenet::core
