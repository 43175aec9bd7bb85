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
                           const float* gy, float* gx, float* gw, float* gb) {
  const long xs = s.shared_input ? 0 : long(s.rows) * s.in;
  for (int j = 0; j < s.joints; ++j) {
    CMatMap GY(gy + long(j) * s.rows * s.out, s.rows, s.out);
    if (gx) {
      MatMap GX(gx + j * xs, s.rows, s.in);
      GX.noalias() += GY * CMatMap(w + long(j) * s.out * s.in, s.out, s.in);
    }
    if (gw) {
      MatMap GW(gw + long(j) * s.out * s.in, s.out, s.in);
      GW.noalias() += GY.transpose() * CMatMap(x + j * xs, s.rows, s.in);
    }
    if (gb) VecMap(gb + long(j) * s.out, s.out) += GY.colwise().sum();
  }
}

}  // namespace dancenet::model::kernels
