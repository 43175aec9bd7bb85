// FID and diversity on per-dance feature vectors (FID_k/Div_k on kinetic features, FID_g/Div_g
// on geometric ones), as Bailando's utils/metrics_new.py reports them.
//
// Normalisation (Bailando's `normalize`): both sets are standardised with the GROUND-TRUTH
// per-dimension mean and population standard deviation, f' = (f − μ_gt) / (σ_gt + 1e-10).
// FID = Fréchet distance (frechet.hpp) between Gaussian fits of the normalised sets
// (unbiased covariance, as numpy.cov). Div = mean Euclidean distance over all unordered pairs
// of normalised feature vectors of one set (calculate_avg_distance):
//   Div = Σ_{i<j} |f'_i − f'_j| / (n(n−1)/2).
#pragma once

#include <Eigen/Core>

namespace dancenet::eval {

struct FeatureScores {
  double fid = 0;               // generated against ground truth
  double diversity = 0;         // of the generated set
  double diversity_ground_truth = 0;
};

// Rows are dances (generated: N × D, ground truth: M × D, N, M ≥ 2).
FeatureScores feature_scores(const Eigen::MatrixXd& generated, const Eigen::MatrixXd& ground_truth,
                             const char* what = "FID");

// Mean pairwise Euclidean distance of the rows (n ≥ 2).
double mean_pairwise_distance(const Eigen::MatrixXd& rows);

}  // namespace dancenet::eval
