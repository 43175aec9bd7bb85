// Per-joint linear layers, one small_gemm per joint (bias and activation in its epilogue),
// or Eigen for a handful of rows.
#include "dancenet/model/kernels.hpp"

#include "eigen_maps.hpp"
#include "leaky_relu.hpp"
#include "small_gemm.hpp"

namespace dancenet::model::kernels {

namespace {

// Below this many rows (generation runs one step: B rows per joint) transposing a joint's
// weight for small_gemm would cost as much as the product; Eigen multiplies by Wᵀ in place.
constexpr int kMinRowsForKernel = 16;

void forward_few_rows(const JointLinearShape& s, const float* x, const float* w, const float* b, float* y,
                      std::optional<float> slope) {
  const long xs = s.shared_input ? 0 : long(s.rows) * s.in;
  for (int j = 0; j < s.joints; ++j) {
    MatMap Y(y + long(j) * s.rows * s.out, s.rows, s.out);
    if (b)
      Y.rowwise() = CVecMap(b + long(j) * s.out, s.out);
    else
      Y.setZero();
    Y.noalias() += CMatMap(x + j * xs, s.rows, s.in) * CMatMap(w + long(j) * s.out * s.in, s.out, s.in).transpose();
  }
  if (slope) leaky_relu_inplace(y, long(s.joints) * s.rows * s.out, *slope);
}

}  // namespace

void joint_linear_forward(const JointLinearShape& s, const float* x, const float* w,
                          const float* b, float* y, std::optional<float> slope) {
  if (s.rows < kMinRowsForKernel) return forward_few_rows(s, x, w, b, y, slope);
  const long xs = s.shared_input ? 0 : long(s.rows) * s.in;
  // small_gemm streams the rows of B = Wᵀ: one joint's weight transposed at a time.
  RowMat wt(s.in, s.out);
  for (int j = 0; j < s.joints; ++j) {
    wt = CMatMap(w + long(j) * s.out * s.in, s.out, s.in).transpose();
    small_gemm({.m = s.rows, .k = s.in, .n = s.out, .a = x + j * xs, .a_row = s.in, .a_col = 1, .b = wt.data(),
                .ldb = s.out, .c = y + long(j) * s.rows * s.out, .ldc = s.out, .accumulate = false,
                .bias = b ? b + long(j) * s.out : nullptr, .slope = slope ? &*slope : nullptr});
  }
}

void joint_linear_backward(const JointLinearShape& s, const float* x, const float* w,
                           const float* gy, float* gx, float* gw, float* gb, Overwrite overwrite) {
  const long xs = s.shared_input ? 0 : long(s.rows) * s.in;
  for (int j = 0; j < s.joints; ++j) {
    const float* gyj = gy + long(j) * s.rows * s.out;
    if (gx)  // a shared input's gradient is overwritten by joint 0 only, then summed into
      small_gemm({.m = s.rows, .k = s.out, .n = s.in, .a = gyj, .a_row = s.out, .a_col = 1,
                  .b = w + long(j) * s.out * s.in, .ldb = s.in, .c = gx + j * xs, .ldc = s.in,
                  .accumulate = !(overwrite.x && (j == 0 || !s.shared_input))});
    if (gw)  // gyᵀ·x: A = gyᵀ is gy read with swapped strides
      small_gemm({.m = s.out, .k = s.rows, .n = s.in, .a = gyj, .a_row = 1, .a_col = s.out, .b = x + j * xs,
                  .ldb = s.in, .c = gw + long(j) * s.out * s.in, .ldc = s.in, .accumulate = !overwrite.w});
    if (gb) store(VecMap(gb + long(j) * s.out, s.out), CMatMap(gyj, s.rows, s.out).colwise().sum(), overwrite.b);
  }
}

}  // namespace dancenet::model::kernels
