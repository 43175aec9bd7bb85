// FID and diversity on standardised feature vectors (see fid.hpp).
#include "dancenet/eval/fid.hpp"

#include "dancenet/eval/frechet.hpp"

#include <stdexcept>
#include <string>

namespace dancenet::eval {

double mean_pairwise_distance(const Eigen::MatrixXd& rows) {
  const Eigen::Index n = rows.rows();
  if (n < 2) throw std::runtime_error("diversity: needs at least 2 dances, got " + std::to_string(n));
  double sum = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i + 1; j < n; ++j) sum += (rows.row(i) - rows.row(j)).norm();
  return sum / (double(n) * double(n - 1) / 2.0);
}

FeatureScores feature_scores(const Eigen::MatrixXd& generated, const Eigen::MatrixXd& ground_truth, const char* what) {
  if (generated.cols() != ground_truth.cols())
    throw std::runtime_error(std::string(what) + ": feature sizes differ (" + std::to_string(generated.cols()) + " vs " +
                             std::to_string(ground_truth.cols()) + ")");
  if (generated.rows() < 2 || ground_truth.rows() < 2)
    throw std::runtime_error(std::string(what) + ": needs at least 2 generated and 2 ground-truth dances (got " +
                             std::to_string(generated.rows()) + " and " + std::to_string(ground_truth.rows()) + ")");
  const Eigen::RowVectorXd mean = ground_truth.colwise().mean();
  const Eigen::MatrixXd centred = ground_truth.rowwise() - mean;
  const Eigen::RowVectorXd scale =
      ((centred.colwise().squaredNorm() / double(ground_truth.rows())).cwiseSqrt().array() + 1e-10).matrix();
  const Eigen::MatrixXd gt = centred.array().rowwise() / scale.array();
  const Eigen::MatrixXd gen = (generated.rowwise() - mean).array().rowwise() / scale.array();
  FeatureScores out;
  out.fid = frechet_distance(gen, gt, what);
  out.diversity = mean_pairwise_distance(gen);
  out.diversity_ground_truth = mean_pairwise_distance(gt);
  return out;
}

}  // namespace dancenet::eval
