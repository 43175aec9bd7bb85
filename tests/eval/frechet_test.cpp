// Matrix square root and Fréchet distance: closed-form 2×2 cases, identical and singular
// distributions, bad input.
#include "dancenet/eval/frechet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace dancenet::eval {
namespace {

void expect_matrix_near(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double tol) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  for (int i = 0; i < a.rows(); ++i)
    for (int j = 0; j < a.cols(); ++j) EXPECT_NEAR(a(i, j), b(i, j), tol) << "at " << i << "," << j;
}

TEST(SqrtmPsd, Diagonal) {
  Eigen::Matrix2d a;
  a << 4, 0, 0, 9;
  Eigen::Matrix2d r;
  r << 2, 0, 0, 3;
  expect_matrix_near(sqrtm_psd(a), r, 1e-12);
}

TEST(SqrtmPsd, KnownSymmetric2x2) {
  Eigen::Matrix2d a;
  a << 5, 4, 4, 5;  // = [[2,1],[1,2]]²
  Eigen::Matrix2d r;
  r << 2, 1, 1, 2;
  expect_matrix_near(sqrtm_psd(a), r, 1e-12);

  a << 2, 1, 1, 2;  // eigenvalues 3 and 1: sqrt = [[(√3+1)/2, (√3−1)/2], …]
  r << (std::sqrt(3.0) + 1) / 2, (std::sqrt(3.0) - 1) / 2, (std::sqrt(3.0) - 1) / 2, (std::sqrt(3.0) + 1) / 2;
  expect_matrix_near(sqrtm_psd(a), r, 1e-12);
}

TEST(SqrtmPsd, SingularAndRoundOffNegative) {
  Eigen::Matrix2d a;
  a << 1, 1, 1, 1;  // rank 1: sqrt = a/√2
  expect_matrix_near(sqrtm_psd(a), a / std::sqrt(2.0), 1e-12);
  a << 1, 1, 1, 1 - 1e-15;  // a round-off negative eigenvalue is clamped, not NaN
  EXPECT_TRUE(sqrtm_psd(a).allFinite());
}

TEST(Frechet, ClosedFormDiagonalGaussians) {
  // FD = |Δμ|² + Σ (√a_i − √b_i)² for commuting diagonal covariances.
  Gaussian a{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 4).asDiagonal()};
  Gaussian b{Eigen::Vector2d(1, 2), Eigen::Vector2d(9, 16).asDiagonal()};
  EXPECT_NEAR(frechet_distance(a, b), 5 + 4 + 4, 1e-12);
  EXPECT_NEAR(frechet_distance(a, a), 0, 1e-12);
}

TEST(Frechet, NonCommuting2x2MatchesDirectTrace) {
  // tr sqrt(Σ1Σ2) for Σ1 = I: tr sqrt(Σ2) = (√3+1) for Σ2 = [[2,1],[1,2]].
  Gaussian a{Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity()};
  Eigen::Matrix2d s2;
  s2 << 2, 1, 1, 2;
  Gaussian b{Eigen::Vector2d::Zero(), s2};
  EXPECT_NEAR(frechet_distance(a, b), 2 + 4 - 2 * (std::sqrt(3.0) + 1), 1e-12);
}

TEST(Frechet, IdenticalSampleSetsGiveZero) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, 1);
  Eigen::MatrixXd x(200, 6);
  for (int i = 0; i < x.size(); ++i) x.data()[i] = n(rng);
  EXPECT_NEAR(frechet_distance(x, x), 0, 1e-9);
  // Shifting every sample by c adds exactly |c|².
  Eigen::RowVectorXd c = Eigen::RowVectorXd::Constant(6, 0.5);
  EXPECT_NEAR(frechet_distance(x, x.rowwise() + c), 6 * 0.25, 1e-9);
}

TEST(Frechet, SingularCovariancesStayFinite) {
  // Fewer samples than dimensions and a column that never changes: rank-deficient Σ.
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0, 1);
  Eigen::MatrixXd a(4, 10), b(5, 10);
  for (int i = 0; i < a.size(); ++i) a.data()[i] = n(rng);
  for (int i = 0; i < b.size(); ++i) b.data()[i] = n(rng);
  a.col(3).setConstant(1.0);
  b.col(3).setConstant(1.0);
  const double fd = frechet_distance(a, b);
  EXPECT_TRUE(std::isfinite(fd));
  EXPECT_GT(fd, 0);
  EXPECT_NEAR(frechet_distance(a, a), 0, 1e-9);
}

TEST(Frechet, BadInputThrows) {
  Eigen::MatrixXd one(1, 3);
  one.setZero();
  EXPECT_THROW(fit_gaussian(one), std::runtime_error);
  Eigen::MatrixXd nan = Eigen::MatrixXd::Zero(4, 3);
  nan(2, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(fit_gaussian(nan), std::runtime_error);
  EXPECT_THROW(frechet_distance(Eigen::MatrixXd::Zero(4, 3), Eigen::MatrixXd::Zero(4, 2)), std::runtime_error);
}

}  // namespace
}  // namespace dancenet::eval
