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

}  // namespace dancenet::model::kernels
