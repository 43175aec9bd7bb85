// Gaussian fits and the Fréchet distance, computed through a symmetric square root so that
// singular covariances stay well defined (see frechet.hpp).
#include "dancenet/eval/frechet.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dancenet::eval {
namespace {

// Square roots of eigenvalues, with those within the decomposition's round-off of zero
// (λ ≤ 10·n·ε·max|λ|, negative ones included) set to zero: their roots (≈ 1e-8·√λ_max each)
// would otherwise add up over the null space of a rank-deficient covariance.
Eigen::VectorXd robust_roots(const Eigen::VectorXd& lambda) {
  const double cutoff = 10.0 * lambda.size() * std::numeric_limits<double>::epsilon() * lambda.cwiseAbs().maxCoeff();
  return lambda.unaryExpr([cutoff](double l) { return l > cutoff ? std::sqrt(l) : 0.0; });
}

}  // namespace

Gaussian fit_gaussian(const Eigen::MatrixXd& samples, const char* what) {
  if (samples.rows() < 2)
    throw std::runtime_error(std::string(what) + ": " + std::to_string(samples.rows()) +
                             " samples, need at least 2 for a covariance");
  if (samples.cols() < 1) throw std::runtime_error(std::string(what) + ": samples have no dimensions");
  if (!samples.allFinite()) throw std::runtime_error(std::string(what) + ": samples contain NaN or infinity");
  Gaussian g;
  g.mean = samples.colwise().mean().transpose();
  const Eigen::MatrixXd centred = samples.rowwise() - g.mean.transpose();
  g.covariance = (centred.transpose() * centred) / double(samples.rows() - 1);
  return g;
}

Eigen::MatrixXd sqrtm_psd(const Eigen::MatrixXd& a) {
  if (a.rows() != a.cols()) throw std::runtime_error("sqrtm_psd: matrix is not square");
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(a);
  if (eig.info() != Eigen::Success) throw std::runtime_error("sqrtm_psd: eigendecomposition failed");
  const Eigen::VectorXd root = robust_roots(eig.eigenvalues());
  return eig.eigenvectors() * root.asDiagonal() * eig.eigenvectors().transpose();
}

double trace_sqrt_product(const Eigen::MatrixXd& sigma1, const Eigen::MatrixXd& sigma2) {
  const Eigen::MatrixXd s = sqrtm_psd(sigma1);
  const Eigen::MatrixXd m = s * sigma2 * s;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (m + m.transpose()), Eigen::EigenvaluesOnly);
  if (eig.info() != Eigen::Success) throw std::runtime_error("Frechet distance: eigendecomposition failed");
  return robust_roots(eig.eigenvalues()).sum();
}

double frechet_distance(const Gaussian& a, const Gaussian& b) {
  if (a.mean.size() != b.mean.size() || a.covariance.rows() != b.covariance.rows())
    throw std::runtime_error("Frechet distance: the two distributions have different dimensions (" +
                             std::to_string(a.mean.size()) + " vs " + std::to_string(b.mean.size()) + ")");
  const double d2 = (a.mean - b.mean).squaredNorm();
  return d2 + a.covariance.trace() + b.covariance.trace() -
         2.0 * trace_sqrt_product(a.covariance, b.covariance);
}

double frechet_distance(const Eigen::MatrixXd& samples_a, const Eigen::MatrixXd& samples_b, const char* what) {
  if (samples_a.cols() != samples_b.cols())
    throw std::runtime_error(std::string(what) + ": sample dimensions differ (" +
                             std::to_string(samples_a.cols()) + " vs " + std::to_string(samples_b.cols()) + ")");
  return frechet_distance(fit_gaussian(samples_a, what), fit_gaussian(samples_b, what));
}

}  // namespace dancenet::eval
