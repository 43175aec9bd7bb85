// Per-joint linear layers as one GEMM per joint (Eigen), bias folded into the output.
#include "dancenet/model/kernels.hpp"

#include "eigen_maps.hpp"

namespace dancenet::model::kernels {

void joint_linear_forward(const JointLinearShape& s, const float* x, const float* w,
                          const float* b, float* y) {
  const long xs = s.shared_input ? 0 : long(s.rows) * s.in;
  for (int j = 0; j < s.joints; ++j) {
    CMatMap X(x + j * xs, s.rows, s.in);
    CMatMap W(w + long(j) * s.out * s.in, s.out, s.in);
    MatMap Y(y + long(j) * s.rows * s.out, s.rows, s.out);
    if (b) {
      Y.rowwise() = CVecMap(b + long(j) * s.out, s.out);
      Y.noalias() += X * W.transpose();
    } else {
      Y.noalias() = X * W.transpose();
    }
  }
}

void joint_linear_backward(const JointLinearShape& s, const float* x, const float* w,
                           const float* gy, float* gx, float* gw, float* gb, Overwrite overwrite) {
  const long xs = s.shared_input ? 0 : long(s.rows) * s.in;
  for (int j = 0; j < s.joints; ++j) {
    CMatMap GY(gy + long(j) * s.rows * s.out, s.rows, s.out);
    if (gx)  // a shared input's gradient is overwritten by joint 0 only, then summed into
      store(MatMap(gx + j * xs, s.rows, s.in), GY * CMatMap(w + long(j) * s.out * s.in, s.out, s.in),
            overwrite.x && (j == 0 || !s.shared_input));
    if (gw)
      store(MatMap(gw + long(j) * s.out * s.in, s.out, s.in), GY.transpose() * CMatMap(x + j * xs, s.rows, s.in),
            overwrite.w);
    if (gb) store(VecMap(gb + long(j) * s.out, s.out), GY.colwise().sum(), overwrite.b);
  }
}

}  // namespace dancenet::model::kernels
