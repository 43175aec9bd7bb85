// Motion → Sequence bridge and the `dancenet eval --motions --reference` command on motion
// files written with the motion module's JSON writer.
#include "dancenet/eval/from_motion.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/skeleton.hpp"

#include "common/command.hpp"
#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <random>

namespace dancenet::eval {
namespace {

using test::run_dancenet;

// A smooth motion on the SMPL skeleton: joints swing about random axes, the root bobs.
motion::Motion dance(unsigned seed, int frames, float amplitude, float fps = 30) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0, 1);
  motion::Motion m;
  m.skeleton = motion::smpl_skeleton();
  m.fps = fps;
  std::vector<Eigen::Vector3f> axes(24);
  for (auto& a : axes) a = Eigen::Vector3f(n(rng), n(rng), n(rng)).normalized();
  for (int t = 0; t < frames; ++t) {
    m.root_positions.emplace_back(0.3f * std::sin(t / 20.0f), 0.9f + 0.04f * std::cos(t / 2.4f), 0.1f * t / frames);
    for (int j = 0; j < 24; ++j)
      m.local_rotations.emplace_back(Eigen::AngleAxisf(amplitude * std::sin(t / (6.0f + j % 5) + j), axes[j]));
  }
  for (int b = 5; b < frames; b += 15) m.beats.push_back(b / 30.0);
  return m;
}

TEST(FromMotion, PositionsAreForwardKinematicsAndParametersThePoseVector) {
  motion::Motion m = dance(1, 20, 0.7f);
  m.rotation(5, 3).coeffs() *= -1;  // same rotation, other hemisphere
  const Sequence s = sequence_from_motion(m, "x");
  const motion::WorldPose w = motion::forward_kinematics(m);
  ASSERT_EQ(s.frames(), 20);
  ASSERT_EQ(s.parameters.cols(), 168);
  for (int t = 0; t < 20; ++t)
    for (int j = 0; j < 24; ++j) {
      EXPECT_NEAR((s.position(t, j) - w.positions[t * 24 + j].cast<double>()).norm(), 0, 1e-6);
      const Eigen::Vector3d p = s.parameters.block<1, 3>(t, 7 * j).transpose();
      const Eigen::Vector3d expected = j == 0 ? s.position(t, 0) : Eigen::Vector3d(s.position(t, j) - s.position(t, 0));
      EXPECT_NEAR((p - expected).norm(), 0, 1e-6);
      if (t > 0) {
        const double dot = s.parameters.block<1, 4>(t, 7 * j + 3).dot(s.parameters.block<1, 4>(t - 1, 7 * j + 3));
        EXPECT_GE(dot, 0) << "frame " << t << " joint " << j;
      }
    }
  EXPECT_EQ(s.beats, m.beats);
}

TEST(FromMotion, RejectsSkeletonsWithoutSmplJoints) {
  motion::Motion m = dance(1, 5, 0.5f);
  m.skeleton.names[20] = "Tail";
  EXPECT_THROW(sequence_from_motion(m, "x"), std::runtime_error);
}

TEST(EvalCommand, ScoresAFolderAgainstItsReference) {
  const test::TempDir gen, ref;
  for (int i = 0; i < 3; ++i) {
    // song0's dance is made at 60 fps: the command resamples it to its ground truth's 30.
    motion::Motion truth = dance(10 + i, 90, 0.6f), made = i == 0 ? dance(20, 180, 0.3f, 60) : dance(20 + i, 90, 0.3f);
    made.beats.clear();  // beats come from the ground truth
    motion::write_motion_json(ref.file("song" + std::to_string(i) + ".json"), truth);
    motion::write_motion_json(gen.file("song" + std::to_string(i) + ".json"), made);
  }
  const test::CommandResult r = run_dancenet("eval --motions " + gen.path() + " --reference " + ref.path() + " --json");
  ASSERT_EQ(r.status, 0) << r;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["songs"], 3);
  for (const char* m : {"NPSS", "PFD", "VFD", "PVar", "BC", "BA", "FID_k", "FID_g", "Div_k", "Div_g", "PFC"})
    EXPECT_TRUE(j["metrics"][m].is_number()) << m;
  EXPECT_GT(j["metrics"]["PFD"].get<double>(), 0);
  EXPECT_NEAR(j["ground_truth"]["PFD"].get<double>(), 0, 1e-6);

  const test::CommandResult text =
      run_dancenet("eval --motions " + gen.path() + " --reference " + ref.path() + " --ba bailando --baselines");
  EXPECT_EQ(text.status, 0) << text;
  EXPECT_NE(text.out.find("ground truth"), std::string::npos) << text;
  EXPECT_NE(text.out.find("mean pose"), std::string::npos) << text;
  EXPECT_NE(text.out.find("random key poses"), std::string::npos) << text;
}

TEST(EvalCommand, MissingGroundTruthAndBeatsAreOneLineErrors) {
  const test::TempDir gen, ref;
  for (int i = 0; i < 2; ++i) {
    motion::Motion m = dance(30 + i, 40, 0.5f);
    m.beats.clear();
    motion::write_motion_json(ref.file("s" + std::to_string(i) + ".json"), m);
    motion::write_motion_json(gen.file("s" + std::to_string(i) + ".json"), m);
  }
  const std::string scored = "eval --motions " + gen.path() + " --reference " + ref.path();
  EXPECT_TRUE(test::fails_with_one_clear_line(run_dancenet(scored), ref.file("s0.json"), "no music beats"));

  motion::write_motion_json(gen.file("extra.json"), dance(3, 40, 0.5f));
  EXPECT_TRUE(test::fails_with_one_clear_line(run_dancenet(scored), ref.path(), "no ground-truth file 'extra.*'"));

  EXPECT_TRUE(test::fails_with_one_clear_line(run_dancenet("eval --motions /nonexistent --reference " + ref.path()),
                                              "/nonexistent", "not a directory"));
}

}  // namespace
}  // namespace dancenet::eval
