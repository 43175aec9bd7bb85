// Matrix products through Eigen's GEMM on maps of the raw buffers: matmul (leading dims
// flattened into rows, optional transposed right operand, as Linear needs) and bmm.
#include "dancenet/core/autograd.hpp"
#include "dancenet/core/ops.hpp"

#include "kernels.hpp"

#include <stdexcept>

namespace dancenet::core {
namespace {

[[noreturn]] void shape_error(const char* op, const Tensor& a, const Tensor& b, bool tb) {
  throw ShapeError(std::string(op) + ": cannot multiply " + shape_str(a.shape()) + " by " +
                              shape_str(b.shape()) + (tb ? " (transposed)" : ""));
}

// C (+)= A × op(B) for row-major A [M, K], B [K, N] or [N, K] (tb).
inline void gemm(const float* a, const float* b, float* c, int64_t m, int64_t k, int64_t n, bool tb, bool accumulate) {
  CMatMap A(a, m, k);
  MatMap C(c, m, n);
  if (tb) {
    CMatMap B(b, n, k);
    if (accumulate)
      C.noalias() += A * B.transpose();
    else
      C.noalias() = A * B.transpose();
  } else {
    CMatMap B(b, k, n);
    if (accumulate)
      C.noalias() += A * B;
    else
      C.noalias() = A * B;
  }
}

// Gradients of C = A × op(B) given dC: dA += dC × op(B)ᵀ; dB += Aᵀ dC (or dCᵀ A when tb).
inline void gemm_backward(const float* a, const float* b, const float* gc, float* ga, float* gb, int64_t m, int64_t k,
                          int64_t n, bool tb) {
  CMatMap A(a, m, k);
  CMatMap G(gc, m, n);
  if (ga) {
    MatMap GA(ga, m, k);
    if (tb)
      GA.noalias() += G * CMatMap(b, n, k);
    else
      GA.noalias() += G * CMatMap(b, k, n).transpose();
  }
  if (gb) {
    if (tb)
      MatMap(gb, n, k).noalias() += G.transpose() * A;
    else
      MatMap(gb, k, n).noalias() += A.transpose() * G;
  }
}

}  // namespace

// [..., M, K] × [K, N] (or [N, K] with transpose_b) → [..., M, N]
Tensor matmul(const Tensor& a, const Tensor& b, bool transpose_b) {
  if (a.ndim() < 1 || b.ndim() != 2) shape_error("matmul", a, b, transpose_b);
  const int64_t k = a.dim(-1);
  const int64_t n = transpose_b ? b.dim(0) : b.dim(1);
  if ((transpose_b ? b.dim(1) : b.dim(0)) != k) shape_error("matmul", a, b, transpose_b);
  const int64_t m = k ? a.numel() / k : 0;
  Shape shape = a.shape();
  shape.back() = n;
  Tensor out = Tensor::empty(shape);
  gemm(a.data(), b.data(), out.data(), m, k, n, transpose_b, false);
  if (!needs_grad({&a, &b})) return out;
  return record(out, "matmul", {a, b}, [a, b, m, k, n, transpose_b](const Tensor& g, std::vector<Tensor>& grads) {
    gemm_backward(a.data(), b.data(), g.data(), grads[0].defined() ? grads[0].data() : nullptr,
                  grads[1].defined() ? grads[1].data() : nullptr, m, k, n, transpose_b);
  });
}

// [B, M, K] × [B, K, N] (or [B, N, K]) → [B, M, N]; one GEMM per batch, batches in parallel.
Tensor bmm(const Tensor& a, const Tensor& b, bool transpose_b) {
  if (a.ndim() != 3 || b.ndim() != 3 || a.dim(0) != b.dim(0)) shape_error("bmm", a, b, transpose_b);
  const int64_t batch = a.dim(0), m = a.dim(1), k = a.dim(2);
  const int64_t n = transpose_b ? b.dim(1) : b.dim(2);
  if ((transpose_b ? b.dim(2) : b.dim(1)) != k) shape_error("bmm", a, b, transpose_b);
  Tensor out = Tensor::empty({batch, m, n});
  const float* pa = a.data();
  const float* pb = b.data();
  float* po = out.data();
  parallel_for(batch, m * k * n,
               [&](int64_t i) { gemm(pa + i * m * k, pb + i * k * n, po + i * m * n, m, k, n, transpose_b, false); });
  if (!needs_grad({&a, &b})) return out;
  return record(out, "bmm", {a, b}, [a, b, batch, m, k, n, transpose_b](const Tensor& g, std::vector<Tensor>& grads) {
    float* ga = grads[0].defined() ? grads[0].data() : nullptr;
    float* gb = grads[1].defined() ? grads[1].data() : nullptr;
    const float* pa = a.data();
    const float* pb = b.data();
    const float* pg = g.data();
    parallel_for(batch, m * k * n, [&](int64_t i) {
      gemm_backward(pa + i * m * k, pb + i * k * n, pg + i * m * n, ga ? ga + i * m * k : nullptr,
                    gb ? gb + i * k * n : nullptr, m, k, n, transpose_b);
    });
  });
}

}  // namespace dancenet::core
