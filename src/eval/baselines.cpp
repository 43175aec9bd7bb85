// The mean-pose and random-key-pose baselines (see baselines.hpp).
#include "dancenet/eval/baselines.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace dancenet::eval {
namespace {

// Renormalises each joint's quaternion (columns 7j+3 … 7j+6) of a pose-vector row.
void normalise_quaternions(Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>> row) {
  for (Eigen::Index c = 3; c + 4 <= row.size(); c += 7) {
    auto q = row.segment<4>(c);
    const double n = q.norm();
    if (n > 1e-9) q /= n;
    else q << 0, 0, 0, 1;
  }
}

void check_ground_truth(const std::vector<Sequence>& gt) {
  if (gt.empty()) throw std::runtime_error("baseline: no ground-truth dances");
  for (const auto& s : gt) {
    check_positions(s, 1, "baseline");
    if (s.joints != gt[0].joints || s.parameters.cols() != gt[0].parameters.cols() ||
        (s.parameters.rows() != 0 && s.parameters.rows() != s.frames()))
      throw std::runtime_error("baseline: " + describe(s) + " differs in joints or parameter layout from " +
                               describe(gt[0]));
  }
}

}  // namespace

std::vector<Sequence> mean_pose_baseline(const std::vector<Sequence>& gt) {
  check_ground_truth(gt);
  Eigen::RowVectorXd pos = Eigen::RowVectorXd::Zero(gt[0].positions.cols());
  Eigen::RowVectorXd par = Eigen::RowVectorXd::Zero(gt[0].parameters.cols());
  double frames = 0;
  for (const auto& s : gt) {
    pos += s.positions.colwise().sum();
    if (par.size()) par += s.parameters.colwise().sum();
    frames += s.frames();
  }
  pos /= frames;
  par /= frames;
  if (par.size()) normalise_quaternions(par);
  std::vector<Sequence> out;
  for (const auto& s : gt) {
    Sequence b = s;
    b.positions = pos.replicate(s.frames(), 1);
    if (par.size()) b.parameters = par.replicate(s.frames(), 1);
    out.push_back(std::move(b));
  }
  return out;
}

std::vector<Sequence> random_key_pose_baseline(const std::vector<Sequence>& gt, unsigned seed) {
  check_ground_truth(gt);
  std::mt19937 rng(seed);
  const bool has_params = gt[0].parameters.cols() > 0;
  // A random ground-truth frame as one row of [positions | parameters].
  auto random_pose = [&] {
    const auto& s = gt[std::uniform_int_distribution<size_t>(0, gt.size() - 1)(rng)];
    const int t = std::uniform_int_distribution<int>(0, s.frames() - 1)(rng);
    Eigen::RowVectorXd row(s.positions.cols() + s.parameters.cols());
    row << s.positions.row(t), (has_params ? Eigen::RowVectorXd(s.parameters.row(t)) : Eigen::RowVectorXd());
    return row;
  };
  std::vector<Sequence> out;
  for (const auto& s : gt) {
    const int T = s.frames();
    const Eigen::Index np = s.positions.cols();
    std::vector<int> keys;
    for (double b : s.beats) {
      const double f = std::round(b * s.fps);
      if (std::isfinite(f) && f >= 0 && f <= T - 1) keys.push_back(static_cast<int>(f));
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    if (keys.empty()) keys.push_back(0);
    std::vector<Eigen::RowVectorXd> poses;
    for (size_t k = 0; k < keys.size(); ++k) {
      poses.push_back(random_pose());
      // Hemisphere-align each key with the previous one, so the lerp takes the short way and
      // consecutive frames keep a positive dot product.
      for (Eigen::Index c = np + 3; k > 0 && c + 4 <= poses[k].size(); c += 7)
        if (poses[k].segment<4>(c).dot(poses[k - 1].segment<4>(c)) < 0) poses[k].segment<4>(c) *= -1;
    }
    Eigen::MatrixXd rows(T, poses[0].size());
    for (int t = 0; t < T; ++t) {
      const size_t next = std::upper_bound(keys.begin(), keys.end(), t) - keys.begin();  // first key after t
      if (next == 0 || next == keys.size()) {
        rows.row(t) = poses[next == 0 ? 0 : keys.size() - 1];
        continue;
      }
      const double w = double(t - keys[next - 1]) / double(keys[next] - keys[next - 1]);
      rows.row(t) = (1 - w) * poses[next - 1] + w * poses[next];
      if (has_params) normalise_quaternions(rows.row(t).tail(rows.cols() - np));
    }
    Sequence d = s;
    d.positions = rows.leftCols(np);
    if (has_params) d.parameters = rows.rightCols(rows.cols() - np);
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace dancenet::eval
