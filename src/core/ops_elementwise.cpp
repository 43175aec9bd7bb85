// Element-wise ops: binary with broadcasting, scalar, and unary activations. Each op's
// forward and backward sit side by side; backward accumulates into grads (autograd.hpp).
#include "dancenet/core/autograd.hpp"
#include "dancenet/core/ops.hpp"

#include "broadcast.hpp"
#include "kernels.hpp"

#include <cmath>

namespace dancenet::core {
namespace {

// ---- binary ----------------------------------------------------------------------------
// out[i] = v(i) for i in [s, e) when overwriting a fresh gradient, else out[i] += v(i).
template <class V>
void put_range(float* out, int64_t s, int64_t e, bool overwrite, V v) {
  if (overwrite)
    for (int64_t i = s; i < e; ++i) out[i] = v(i);
  else
    for (int64_t i = s; i < e; ++i) out[i] += v(i);
}

// F(a, b) → value; DA(a, b, y) and DB(a, b, y) → the partial derivatives.
template <class F, class DA, class DB>
Tensor binary(const Tensor& a, const Tensor& b, const char* name, F f, DA da, DB db) {
  const Broadcast bc = broadcast_shapes(a.shape(), b.shape(), name);
  Tensor out = Tensor::empty(bc.out);
  const float* pa = a.data();
  const float* pb = b.data();
  float* po = out.data();
  if (bc.same) {
    parallel_chunks(bc.numel, [&](int64_t s, int64_t e) {
      for (int64_t i = s; i < e; ++i) po[i] = f(pa[i], pb[i]);
    });
  } else if (const int64_t p = bc.b_period) {
    parallel_for(bc.numel / p, p, [&](int64_t r) {
      for (int64_t i = 0, o = r * p; i < p; ++i, ++o) po[o] = f(pa[o], pb[i]);
    });
  } else if (const int64_t p = bc.a_period) {
    parallel_for(bc.numel / p, p, [&](int64_t r) {
      for (int64_t i = 0, o = r * p; i < p; ++i, ++o) po[o] = f(pa[i], pb[o]);
    });
  } else {
    for_each_broadcast(bc, [&](int64_t o, int64_t ia, int64_t ib) { po[o] = f(pa[ia], pb[ib]); });
  }
  if (!needs_grad({&a, &b})) return out;
  return record(out, name, {a, b}, [a, b, y = out.detach(), bc, da, db](const Tensor& g, std::vector<Tensor>& grads) {
    const float* pa = a.data();
    const float* pb = b.data();
    const float* py = y.data();
    const float* pg = g.data();
    float* ga = grads[0].defined() ? grads[0].data() : nullptr;
    float* gb = grads[1].defined() ? grads[1].data() : nullptr;
    // Fresh gradients (FirstGrad::take_fresh) are written directly on the equal-shape path,
    // the residual adds of the networks; the broadcasting paths accumulate into zeros.
    if (bc.same) {
      const bool fa = take_fresh(grads[0]), fb = take_fresh(grads[1]);
      parallel_chunks(bc.numel, [&](int64_t s, int64_t e) {
        if (ga) put_range(ga, s, e, fa, [&](int64_t i) { return pg[i] * da(pa[i], pb[i], py[i]); });
        if (gb) put_range(gb, s, e, fb, [&](int64_t i) { return pg[i] * db(pa[i], pb[i], py[i]); });
      });
      return;
    }
    zero_if_fresh(grads[0]);
    zero_if_fresh(grads[1]);
    if (bc.a_period || bc.b_period) {
      // The full-shape operand's gradient in parallel; the periodic one's summed over rows
      // serially (fixed order).
      const bool b_periodic = bc.b_period != 0;
      const int64_t p = b_periodic ? bc.b_period : bc.a_period;
      const int64_t rows = bc.numel / p;
      float* gfull = b_periodic ? ga : gb;
      float* gpart = b_periodic ? gb : ga;
      auto d_at = [&](bool wrt_a, int64_t o, int64_t i) {
        const float x = b_periodic ? pa[o] : pa[i], z = b_periodic ? pb[i] : pb[o];
        return wrt_a ? da(x, z, py[o]) : db(x, z, py[o]);
      };
      if (gfull)
        parallel_for(rows, p, [&](int64_t r) {
          for (int64_t i = 0, o = r * p; i < p; ++i, ++o) gfull[o] += pg[o] * d_at(b_periodic, o, i);
        });
      if (gpart)
        for (int64_t r = 0; r < rows; ++r)
          for (int64_t i = 0, o = r * p; i < p; ++i, ++o) gpart[i] += pg[o] * d_at(!b_periodic, o, i);
    } else {  // serial: broadcast operands sum many outputs into one gradient element
      for_each_broadcast(bc, [&](int64_t o, int64_t ia, int64_t ib) {
        if (ga) ga[ia] += pg[o] * da(pa[ia], pb[ib], py[o]);
        if (gb) gb[ib] += pg[o] * db(pa[ia], pb[ib], py[o]);
      });
    }
  }, FirstGrad::take_fresh);
}

// ---- unary -----------------------------------------------------------------------------
// F(x, y, n) writes y[i] = f(x[i]) for a chunk; D(x, y) → dy/dx per element.
template <class F, class D>
Tensor unary(const Tensor& a, const char* name, F f, D d) {
  Tensor out = Tensor::empty(a.shape());
  const float* pa = a.data();
  float* po = out.data();
  parallel_chunks(a.numel(), [&](int64_t s, int64_t e) { f(pa + s, po + s, e - s); });
  if (!needs_grad({&a})) return out;
  return record(out, name, {a}, [a, y = out.detach(), d](const Tensor& g, std::vector<Tensor>& grads) {
    const float* px = a.data();
    const float* py = y.data();
    const float* pg = g.data();
    float* gx = grads[0].data();
    parallel_chunks(g.numel(), [&](int64_t s, int64_t e) {
      for (int64_t i = s; i < e; ++i) gx[i] += pg[i] * d(px[i], py[i]);
    });
  });
}

// A chunk kernel from a scalar function (the compiler vectorises the simple ones).
template <class S>
auto each(S fn) {
  return [fn](const float* x, float* y, int64_t n) {
    for (int64_t i = 0; i < n; ++i) y[i] = fn(x[i]);
  };
}
using ArrMap = Eigen::Map<Eigen::ArrayXf>;
using CArrMap = Eigen::Map<const Eigen::ArrayXf>;

constexpr float kInvSqrt2 = 0.70710678118654752f;
constexpr float kInvSqrt2Pi = 0.39894228040143268f;

}  // namespace

// a + b, a - b, a * b, a / b: broadcast(a, b) → out.
Tensor add(const Tensor& a, const Tensor& b) {
  return binary(
      a, b, "add", [](float x, float y) { return x + y; }, [](float, float, float) { return 1.0f; },
      [](float, float, float) { return 1.0f; });
}
Tensor sub(const Tensor& a, const Tensor& b) {
  return binary(
      a, b, "sub", [](float x, float y) { return x - y; }, [](float, float, float) { return 1.0f; },
      [](float, float, float) { return -1.0f; });
}
Tensor mul(const Tensor& a, const Tensor& b) {
  return binary(
      a, b, "mul", [](float x, float y) { return x * y; }, [](float, float y, float) { return y; },
      [](float x, float, float) { return x; });
}
Tensor div(const Tensor& a, const Tensor& b) {
  return binary(
      a, b, "div", [](float x, float y) { return x / y; }, [](float, float y, float) { return 1.0f / y; },
      [](float, float y, float q) { return -q / y; });
}

// Scalar ops: x → x + s, x * s, x ^ p (same shape).
Tensor add_scalar(const Tensor& a, float s) {
  return unary(a, "add_scalar", each([s](float x) { return x + s; }), [](float, float) { return 1.0f; });
}
Tensor mul_scalar(const Tensor& a, float s) {
  return unary(a, "mul_scalar", each([s](float x) { return x * s; }), [s](float, float) { return s; });
}
Tensor pow_scalar(const Tensor& a, float p) {
  return unary(a, "pow_scalar", each([p](float x) { return std::pow(x, p); }),
               [p](float x, float) { return p * std::pow(x, p - 1.0f); });
}

// Activations (same shape).
Tensor exp(const Tensor& a) {
  return unary(
      a, "exp", [](const float* x, float* y, int64_t n) { ArrMap(y, n) = CArrMap(x, n).exp(); },
      [](float, float y) { return y; });
}
Tensor log(const Tensor& a) {
  return unary(
      a, "log", [](const float* x, float* y, int64_t n) { ArrMap(y, n) = CArrMap(x, n).log(); },
      [](float x, float) { return 1.0f / x; });
}
Tensor tanh(const Tensor& a) {
  return unary(
      a, "tanh", [](const float* x, float* y, int64_t n) { ArrMap(y, n) = CArrMap(x, n).tanh(); },
      [](float, float y) { return 1.0f - y * y; });
}
Tensor sigmoid(const Tensor& a) {
  return unary(
      a, "sigmoid", [](const float* x, float* y, int64_t n) { ArrMap(y, n) = CArrMap(x, n).logistic(); },
      [](float, float y) { return y * (1.0f - y); });
}
Tensor relu(const Tensor& a) {
  return unary(a, "relu", each([](float x) { return x > 0.0f ? x : 0.0f; }),
               [](float x, float) { return x > 0.0f ? 1.0f : 0.0f; });
}
Tensor leaky_relu(const Tensor& a, float slope) {
  return unary(a, "leaky_relu", each([slope](float x) { return x > 0.0f ? x : slope * x; }),
               [slope](float x, float) { return x > 0.0f ? 1.0f : slope; });
}
// gelu(x) = x Φ(x); d/dx = Φ(x) + x φ(x).
Tensor gelu(const Tensor& a) {
  return unary(a, "gelu", each([](float x) { return 0.5f * x * (1.0f + std::erf(x * kInvSqrt2)); }),
               [](float x, float) {
                 return 0.5f * (1.0f + std::erf(x * kInvSqrt2)) + x * kInvSqrt2Pi * std::exp(-0.5f * x * x);
               });
}

}  // namespace dancenet::core
