// Gaussian fits, the symmetric matrix square root and the Fréchet distance between two
// Gaussians: the core of PFD, VFD, FID_k and FID_g.
//
//   FD(N(μ1,Σ1), N(μ2,Σ2)) = |μ1 − μ2|² + tr Σ1 + tr Σ2 − 2 tr (Σ1 Σ2)^{1/2}
//
// The FID reference code (and Bailando's calc_fid) takes scipy.linalg.sqrtm of the
// non-symmetric product Σ1Σ2 and retries with 1e-5 on the diagonals when that fails. Here
// the trace term is computed as tr (S Σ2 S)^{1/2} with S = Σ1^{1/2}: S Σ2 S is symmetric
// positive semi-definite and has the same eigenvalues as Σ1Σ2, so a self-adjoint
// eigendecomposition with round-off eigenvalues (|λ| ≲ n·ε·λ_max) set to 0 gives the same value
// and stays finite and real for singular or near-singular covariances (fewer samples than
// dimensions, a joint that never moves).
#pragma once

#include <Eigen/Core>

namespace dancenet::eval {

struct Gaussian {
  Eigen::VectorXd mean;        // D
  Eigen::MatrixXd covariance;  // D × D
};

// Mean and unbiased covariance (divisor N − 1, as numpy.cov) of the rows of `samples` (N × D).
// Throws std::runtime_error when N < 2 or a value is not finite.
Gaussian fit_gaussian(const Eigen::MatrixXd& samples, const char* what = "gaussian fit");

// The symmetric positive semi-definite square root R of a symmetric matrix A (R·R = A, R = Rᵀ),
// from its eigendecomposition; eigenvalues within round-off of zero (≤ 10·n·ε·max|λ|, which
// includes the small negative ones a PSD matrix picks up numerically) count as zero.
// Only the lower triangle of A is read.
Eigen::MatrixXd sqrtm_psd(const Eigen::MatrixXd& a);

// tr (Σ1 Σ2)^{1/2} for covariance matrices Σ1, Σ2 (see the file comment).
double trace_sqrt_product(const Eigen::MatrixXd& sigma1, const Eigen::MatrixXd& sigma2);

// The Fréchet distance above. Throws when the dimensions differ.
double frechet_distance(const Gaussian& a, const Gaussian& b);

// FD between the Gaussian fits of two sample sets (rows are samples, same column count).
double frechet_distance(const Eigen::MatrixXd& samples_a, const Eigen::MatrixXd& samples_b,
                        const char* what = "Frechet distance");

}  // namespace dancenet::eval
