// Eigen views of raw row-major float buffers, shared by the model's kernels.
#pragma once

#include <Eigen/Core>

namespace dancenet::model::kernels {

using RowMat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using MatMap = Eigen::Map<RowMat>;
using CMatMap = Eigen::Map<const RowMat>;
using VecMap = Eigen::Map<Eigen::RowVectorXf>;
using CVecMap = Eigen::Map<const Eigen::RowVectorXf>;
// A column block of a row-major matrix (e.g. one attention head of a [L, d] buffer).
using StridedMap = Eigen::Map<RowMat, 0, Eigen::OuterStride<>>;
using CStridedMap = Eigen::Map<const RowMat, 0, Eigen::OuterStride<>>;

// dst = src or dst += src (a backward kernel's first or later contribution), without a
// temporary for products.
template <class Dst, class Src>
void store(Dst&& dst, const Src& src, bool overwrite) {
  if (overwrite)
    dst.noalias() = src;
  else
    dst.noalias() += src;
}

}  // namespace dancenet::model::kernels
