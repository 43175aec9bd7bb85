// PFD, VFD and PVar (see distribution.hpp).
#include "dancenet/eval/distribution.hpp"

#include "dancenet/eval/frechet.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace dancenet::eval {
namespace {

int common_joints(const std::vector<Sequence>& dances, int min_frames, const char* what) {
  if (dances.empty()) throw std::runtime_error(std::string(what) + ": no dances");
  for (const auto& d : dances) {
    check_positions(d, min_frames, what);
    if (d.joints != dances[0].joints)
      throw std::runtime_error(std::string(what) + ": " + describe(d) + " has " + std::to_string(d.joints) +
                               " joints, " + describe(dances[0]) + " has " + std::to_string(dances[0].joints));
  }
  return dances[0].joints;
}

}  // namespace

Eigen::MatrixXd position_samples(const std::vector<Sequence>& dances) {
  const int j = common_joints(dances, 1, "PFD");
  Eigen::Index rows = 0;
  for (const auto& d : dances) rows += d.frames();
  Eigen::MatrixXd out(rows, 3 * j);
  Eigen::Index r = 0;
  for (const auto& d : dances) {
    out.middleRows(r, d.frames()) = d.positions;
    r += d.frames();
  }
  return out;
}

Eigen::MatrixXd velocity_samples(const std::vector<Sequence>& dances) {
  const int j = common_joints(dances, 2, "VFD");
  Eigen::Index rows = 0;
  for (const auto& d : dances) rows += d.frames() - 1;
  Eigen::MatrixXd out(rows, 3 * j);
  Eigen::Index r = 0;
  for (const auto& d : dances) {
    const int n = d.frames() - 1;
    out.middleRows(r, n) = (d.positions.bottomRows(n) - d.positions.topRows(n)) * d.fps;
    r += n;
  }
  return out;
}

double position_frechet_distance(const std::vector<Sequence>& generated, const std::vector<Sequence>& ground_truth) {
  return frechet_distance(position_samples(generated), position_samples(ground_truth), "PFD");
}

double velocity_frechet_distance(const std::vector<Sequence>& generated, const std::vector<Sequence>& ground_truth) {
  return frechet_distance(velocity_samples(generated), velocity_samples(ground_truth), "VFD");
}

double position_variance(const std::vector<Sequence>& dances) {
  const int j = common_joints(dances, 1, "PVar");
  if (dances.size() < 2) throw std::runtime_error("PVar: needs at least 2 dances, got " + std::to_string(dances.size()));
  int frames = dances[0].frames();
  for (const auto& d : dances) frames = std::min(frames, d.frames());
  Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(frames, 3 * j);
  for (const auto& d : dances) mean += d.positions.topRows(frames);
  mean /= double(dances.size());
  double sum = 0;
  for (const auto& d : dances) sum += (d.positions.topRows(frames) - mean).squaredNorm();
  // squaredNorm sums the 3 coordinates of all T·J joints over all K dances.
  return sum / (double(dances.size()) * frames * j);
}

}  // namespace dancenet::eval
