// Skeleton loading, quaternion utilities and forward/inverse kinematics against
// hand-computed poses.
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/quaternion.hpp"
#include "dancenet/motion/skeleton.hpp"
#include "test_util.hpp"

#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dancenet::motion {
namespace {

constexpr float kPi = 3.14159265358979f;

TEST(Skeleton, SmplHas24JointsInTreeOrder) {
  const Skeleton& s = smpl_skeleton();
  ASSERT_EQ(s.joints(), 24);
  EXPECT_EQ(s.names[0], "Pelvis");
  EXPECT_EQ(s.index("L_Wrist"), 20);
  EXPECT_EQ(s.index("nope"), -1);
  EXPECT_EQ(s.parents[s.index("L_Knee")], s.index("L_Hip"));
  EXPECT_GT(s.offsets[s.index("L_Hip")].x(), 0);  // the character's left is +x
}

TEST(Skeleton, BadFilesNameTheFile) {
  const test::TempDir dir;
  const std::string cyc = dir.write("cyc.json", R"({"joints":["a","b"],"parents":[-1,1],"offsets":[[0,0,0],[0,1,0]]})");
  EXPECT_THROW(load_skeleton(cyc), std::runtime_error);
  const std::string len = dir.write("len.json", R"({"joints":["a","b"],"parents":[-1],"offsets":[[0,0,0]]})");
  EXPECT_THROW(load_skeleton(len), std::runtime_error);
  try {
    load_skeleton(dir.write("bad.json", "{not json"));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos);
  }
  EXPECT_THROW(load_skeleton(dir.file("missing.json")), std::runtime_error);
}

TEST(Quaternion, AxisAngleAndMatrixRoundTrip) {
  std::mt19937 rng(3);
  std::normal_distribution<float> n(0, 1);
  for (int i = 0; i < 200; ++i) {
    Eigen::Vector3f aa(n(rng), n(rng), n(rng));
    if (aa.norm() > 3.1f) aa *= 3.1f / aa.norm();
    const Eigen::Quaternionf q = from_axis_angle(aa);
    EXPECT_NEAR(q.norm(), 1.0f, 1e-6f);
    EXPECT_LT((to_axis_angle(q) - aa).norm(), 1e-4f);
    EXPECT_LT(angle_between(from_matrix(to_matrix(q)), q), 1e-3f);
  }
  EXPECT_LT(to_axis_angle(from_axis_angle(Eigen::Vector3f(1e-6f, 0, 0))).x() - 1e-6f, 1e-9f);
  // 90° about z takes x to y.
  const Eigen::Vector3f y = from_axis_angle(Eigen::Vector3f(0, 0, kPi / 2)) * Eigen::Vector3f::UnitX();
  EXPECT_LT((y - Eigen::Vector3f::UnitY()).norm(), 1e-6f);
}

TEST(Quaternion, SlerpTakesTheShortArcAndHemispheresAlign) {
  const Eigen::Quaternionf a = from_axis_angle(Eigen::Vector3f(0, 0.2f, 0));
  const Eigen::Quaternionf b(-from_axis_angle(Eigen::Vector3f(0, 0.6f, 0)).coeffs());  // same rotation, other sign
  const Eigen::Quaternionf mid = qslerp(a, b, 0.5f);
  EXPECT_NEAR(angle_between(mid, from_axis_angle(Eigen::Vector3f(0, 0.4f, 0))), 0.0f, 1e-4f);
  std::vector<Eigen::Quaternionf> seq = {a, b, a};
  align_hemispheres(seq, 1);
  EXPECT_GT(seq[0].dot(seq[1]), 0);
  EXPECT_GT(seq[1].dot(seq[2]), 0);
  EXPECT_EQ(qmul(a, qconj(a)).w(), 1.0f);
  EXPECT_TRUE(qnormalise(Eigen::Quaternionf(0, 0, 0, 0)).isApprox(Eigen::Quaternionf::Identity()));
}

// A 3-joint chain: root → a (offset 1 along x) → b (offset 1 along x).
Skeleton chain() {
  Skeleton s;
  s.names = {"root", "a", "b"};
  s.parents = {-1, 0, 1};
  s.offsets = {Eigen::Vector3f::Zero(), Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(1, 0, 0)};
  return s;
}

TEST(Kinematics, MatchesHandComputedChain) {
  Motion m;
  m.skeleton = chain();
  m.root_positions = {Eigen::Vector3f(0, 1, 0)};
  // Root turns 90° about z (x → y), joint a turns a further 90° about z.
  m.local_rotations = {from_axis_angle(Eigen::Vector3f(0, 0, kPi / 2)), from_axis_angle(Eigen::Vector3f(0, 0, kPi / 2)),
                       Eigen::Quaternionf::Identity()};
  const WorldPose w = forward_kinematics(m);
  EXPECT_LT((w.positions[0] - Eigen::Vector3f(0, 1, 0)).norm(), 1e-6f);
  EXPECT_LT((w.positions[1] - Eigen::Vector3f(0, 2, 0)).norm(), 1e-6f);   // root x-axis now points up
  EXPECT_LT((w.positions[2] - Eigen::Vector3f(-1, 2, 0)).norm(), 1e-6f);  // a's x-axis points −x
  EXPECT_NEAR(angle_between(w.rotations[2], from_axis_angle(Eigen::Vector3f(0, 0, kPi))), 0, 1e-3f);
}

TEST(Kinematics, SmplRestPoseIsTheSumOfOffsets) {
  Motion m;
  m.skeleton = smpl_skeleton();
  m.root_positions = {Eigen::Vector3f(0.1f, 0.9f, -0.2f)};
  m.local_rotations.assign(24, Eigen::Quaternionf::Identity());
  const WorldPose w = forward_kinematics(m);
  const int hand = m.skeleton.index("L_Hand");
  Eigen::Vector3f expect = m.root_positions[0];
  for (int j = hand; j > 0; j = m.skeleton.parents[j]) expect += m.skeleton.offsets[j];
  EXPECT_LT((w.positions[hand] - expect).norm(), 1e-6f);
}

TEST(Kinematics, WorldToLocalInvertsForward) {
  const Motion m = testing::smooth_motion(smpl_skeleton(), 20, 30, 7);
  const WorldPose w = forward_kinematics(m);
  const auto local = world_to_local(m.skeleton, w.rotations);
  for (size_t i = 0; i < local.size(); ++i) EXPECT_LT(angle_between(local[i], m.local_rotations[i]), 1e-3f);
}

}  // namespace
}  // namespace dancenet::motion
