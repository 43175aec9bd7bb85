// The trivial baselines: shapes, what they are made of, determinism, and their table rows.
#include "dancenet/eval/baselines.hpp"
#include "dancenet/eval/evaluate.hpp"

#include "eval/test_motions.hpp"

#include <gtest/gtest.h>

#include <random>

namespace dancenet::eval {
namespace {

std::vector<Sequence> truth() {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0, 0.01);
  std::vector<Sequence> out;
  for (int i = 0; i < 3; ++i) {
    Sequence s = testing::speed_dips(60 + 5 * i, 5, 12);
    s.name = "song" + std::to_string(i);
    for (int k = 0; k < s.positions.size(); ++k) s.positions.data()[k] += n(rng);
    for (int t = 0; t < s.frames(); ++t)
      for (int j = 0; j < 24; ++j) {
        Eigen::Vector4d q(std::sin(0.05 * t + j), 0.2, 0.1 * i, 1.0);
        s.parameters.block<1, 4>(t, 7 * j + 3) = q.normalized().transpose();
        s.parameters.block<1, 3>(t, 7 * j) = s.position(t, j).transpose();
      }
    for (int b = 5; b < s.frames(); b += 12) s.beats.push_back(b / 30.0);
    out.push_back(std::move(s));
  }
  return out;
}

TEST(Baselines, MeanPoseIsStaticAndSharedBySongs) {
  const auto gt = truth();
  const auto b = mean_pose_baseline(gt);
  ASSERT_EQ(b.size(), gt.size());
  for (size_t i = 0; i < b.size(); ++i) {
    EXPECT_EQ(b[i].frames(), gt[i].frames());
    EXPECT_EQ(b[i].beats, gt[i].beats);
    EXPECT_NEAR((b[i].positions.row(0) - b[0].positions.row(0)).norm(), 0, 1e-12);
    EXPECT_NEAR((b[i].positions.rowwise() - b[i].positions.row(0)).norm(), 0, 1e-12);
    for (int j = 0; j < 24; ++j) EXPECT_NEAR((b[i].parameters.block<1, 4>(0, 7 * j + 3).norm()), 1, 1e-12);
  }
  double mean_x = 0, frames = 0;
  for (const auto& s : gt) {
    mean_x += s.positions.col(0).sum();
    frames += s.frames();
  }
  EXPECT_NEAR(b[0].positions(0, 0), mean_x / frames, 1e-12);
}

TEST(Baselines, RandomKeyPosesCopyGroundTruthFramesAtTheBeats) {
  const auto gt = truth();
  const auto b = random_key_pose_baseline(gt, 3);
  for (size_t i = 0; i < b.size(); ++i) {
    ASSERT_EQ(b[i].frames(), gt[i].frames());
    for (double beat : gt[i].beats) {
      const int f = static_cast<int>(std::round(beat * 30));
      bool found = false;  // the key pose is some ground-truth frame
      for (const auto& s : gt)
        for (int t = 0; t < s.frames() && !found; ++t) found = (s.positions.row(t) - b[i].positions.row(f)).norm() < 1e-12;
      EXPECT_TRUE(found) << "song " << i << " frame " << f;
    }
    for (int t = 1; t < b[i].frames(); ++t)
      for (int j = 0; j < 24; ++j) {
        EXPECT_NEAR((b[i].parameters.block<1, 4>(t, 7 * j + 3).norm()), 1, 1e-9);
        EXPECT_GE((b[i].parameters.block<1, 4>(t, 7 * j + 3).dot(b[i].parameters.block<1, 4>(t - 1, 7 * j + 3))), 0);
      }
  }
  EXPECT_EQ(random_key_pose_baseline(gt, 3)[1].positions, b[1].positions);  // deterministic
  EXPECT_NE(random_key_pose_baseline(gt, 4)[1].positions, b[1].positions);
}

TEST(Baselines, RowsInTheTable) {
  const auto gt = truth();
  EvalTable t = evaluate(random_key_pose_baseline(gt, 5), gt);
  add_baselines(t, gt, 5);
  ASSERT_EQ(t.baselines.size(), 2u);
  EXPECT_EQ(t.baselines[0].first, "mean pose");
  const EvalRow& mean = t.baselines[0].second;
  EXPECT_EQ(mean.at("BC"), 0.0);   // static: no kinematic beats
  EXPECT_EQ(mean.at("BA"), 0.0);
  EXPECT_NEAR(mean.at("PVar"), 0.0, 1e-12);
  EXPECT_GT(mean.at("PFD"), 0.0);
  for (const auto& m : metric_names())  // the same seed scores the same as evaluating it directly
    EXPECT_EQ(t.baselines[1].second.at(m), t.generated.at(m)) << m;
  const nlohmann::json j = to_json(t);
  EXPECT_TRUE(j["baselines"]["mean pose"]["BC"].is_number());
  EXPECT_NE(format_table(t).find("random key poses"), std::string::npos);
}

}  // namespace
}  // namespace dancenet::eval
