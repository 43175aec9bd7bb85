// The evaluation on real dance motion capture (data/mocap, CMU 05_xx iClone BVH):
// real dances against the trivial baselines, so the metrics are seen to rank what they should.
#include "dancenet/eval/baselines.hpp"
#include "dancenet/eval/evaluate.hpp"
#include "dancenet/eval/from_motion.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/pose.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dancenet::eval {
namespace {

// Three clips at 30 fps, 290 frames each (frame 0, the converter's T-pose, dropped), with
// beats every 0.5 s (the clips carry no music).
std::vector<Sequence> real_dances() {
  std::vector<Sequence> out;
  for (const char* clip : {"cmu05_04_iclone", "cmu05_07_iclone", "cmu05_12_iclone"}) {
    motion::Motion m = motion::read_motion(std::string(DANCENET_SOURCE_DIR) + "/data/mocap/" + clip + ".bvh");
    m = motion::slice_frames(motion::resample(motion::slice_frames(m, 1, m.frames() - 1), 30), 0, 290);
    for (double b = 0.3; b < 9.5; b += 0.5) m.beats.push_back(b);
    out.push_back(sequence_from_motion(m, clip));
  }
  return out;
}

TEST(RealMocap, MetricsRankRealDancesAgainstBaselines) {
  const std::vector<Sequence> gt = real_dances();
  EvalTable t = evaluate(random_key_pose_baseline(gt, 9), gt);
  add_baselines(t, gt);
  const EvalRow& mean = t.baselines[0].second;
  const EvalRow& keys = t.baselines[1].second;
  for (const EvalRow* row : std::vector<const EvalRow*>{&t.generated, &t.ground_truth, &mean, &keys})
    for (const auto& [name, v] : row->values) EXPECT_TRUE(std::isfinite(v)) << name;
  for (const char* m : {"NPSS", "PFD", "VFD", "FID_k", "FID_g"}) EXPECT_NEAR(t.ground_truth.at(m), 0, 1e-4) << m;
  for (const char* m : {"BC", "BA"}) {
    EXPECT_GE(t.ground_truth.at(m), 0) << m;
    EXPECT_LE(t.ground_truth.at(m), 1) << m;
    EXPECT_EQ(mean.at(m), 0) << m;  // a static pose has no kinematic beats
  }
  // Captured feet stay planted: PFC of the real dances is far below that of poses
  // interpolated between random key frames (measured 0.33 against 3.4).
  EXPECT_LT(5 * t.ground_truth.at("PFC"), keys.at("PFC"));
  // Real dances differ from each other; the mean pose is the same for every song.
  EXPECT_GT(t.ground_truth.at("PVar"), 0.1);
  EXPECT_NEAR(mean.at("PVar"), 0, 1e-12);
  EXPECT_GT(mean.at("PFD"), 0);
}

}  // namespace
}  // namespace dancenet::eval
