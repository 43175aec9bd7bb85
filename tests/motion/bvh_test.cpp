// BVH: round trips, conventions (channel order, replacing vs adding position channels),
// real dance clips (data/mocap, tests/fixtures/mocap), errors and a bounded mutation fuzz.
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/skeleton.hpp"
#include "test_util.hpp"

#include "common/mutation_fuzz.hpp"
#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dancenet::motion {
namespace {

TEST(Bvh, RoundTripsAnSmplMotion) {
  const test::TempDir dir;
  const Motion m = testing::smooth_motion(smpl_skeleton(), 25, 60, 5, 1.4f);
  const std::string p = dir.file("rt.bvh");
  write_bvh(p, m);
  const Motion r = read_motion(p);
  ASSERT_EQ(r.frames(), 25);
  EXPECT_EQ(r.fps, 60.0f);
  EXPECT_EQ(r.skeleton.names, m.skeleton.names);
  EXPECT_EQ(r.skeleton.parents, m.skeleton.parents);
  for (int j = 1; j < 24; ++j) EXPECT_LT((r.skeleton.offsets[j] - m.skeleton.offsets[j]).norm(), 1e-6f);
  for (int t = 0; t < 25; ++t) {
    EXPECT_LT((r.root_positions[t] - m.root_positions[t]).norm(), 1e-6f);
    for (int j = 0; j < 24; ++j) EXPECT_LT(angle_between(r.rotation(t, j), m.rotation(t, j)), 1e-4f) << t << " " << j;
  }
}

TEST(Bvh, JsonToMotionToBvhAndBack) {
  const test::TempDir dir;
  Motion m = testing::smooth_motion(smpl_skeleton(), 15, 30, 6, 1.0f);
  write_motion_json(dir.file("chain.json"), m);
  write_bvh(dir.file("chain.bvh"), read_motion(dir.file("chain.json")));
  write_motion_json(dir.file("chain2.json"), read_motion(dir.file("chain.bvh")));
  const Motion r = read_motion(dir.file("chain2.json"));
  ASSERT_EQ(r.frames(), 15);
  EXPECT_EQ(r.skeleton.names, m.skeleton.names);
  const WorldPose a = forward_kinematics(m), b = forward_kinematics(r);
  for (size_t i = 0; i < a.positions.size(); ++i) {
    EXPECT_LT((a.positions[i] - b.positions[i]).norm(), 1e-5f);
    EXPECT_LT(angle_between(a.rotations[i], b.rotations[i]), 2e-4f);
  }
}

const char* kTwoJoints = R"(HIERARCHY
ROOT hip
{
  OFFSET 0 100 0
  CHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation
  JOINT arm
  {
    OFFSET 10 0 0
    CHANNELS 3 Xrotation Yrotation Zrotation
    End Site
    {
      OFFSET 10 0 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.0333333
)";

TEST(Bvh, ChannelsComposeInTheListedOrder) {
  const test::TempDir dir;
  // X then Z as listed: R = Rx(90)·Rz(90) takes the arm's +x offset to +y then +z... so
  // the child joint (offset +x in the root frame) lands where Rx·Rz puts +x: Rz: x→y, Rx: y→z.
  const std::string p = dir.write("order.bvh", std::string(kTwoJoints) + "0 -2 0 90 0 90 0 0 0\n0 -2 0 0 0 0 0 0 0\n");
  const Motion m = read_bvh(p);
  EXPECT_EQ(m.fps, 30.0f);
  const WorldPose w = forward_kinematics(m);
  EXPECT_LT((w.positions[0] - Eigen::Vector3f(0, 0.98f, 0)).norm(), 1e-5f);  // channels add to OFFSET here
  EXPECT_LT((w.positions[1] - Eigen::Vector3f(0, 0.98f, 0.1f)).norm(), 1e-5f);
  EXPECT_LT((w.positions[3] - Eigen::Vector3f(0.1f, 0.98f, 0)).norm(), 1e-5f);  // frame 1: rest
}

// What real exporters write beside the textbook layout: a UTF-8 byte-order mark, CRLF line
// ends and tabs, joint names with spaces (3ds Max's "Bip01 L Thigh"), a brace on the name's
// line, keywords in other cases, "Frames:2" without a space. It reads as the plain file does.
TEST(Bvh, ReadsTheVariantsExportersWrite) {
  const test::TempDir dir;
  const std::string frames = "0 -2 0 90 0 90 0 0 0\n0 -2 0 10 20 30 0 0 0\n";
  const Motion plain = read_bvh(dir.write("plain.bvh", std::string(kTwoJoints) + frames));
  std::string v = "\xEF\xBB\xBFHIERARCHY\r\nROOT Bip01 Pelvis\r\n{\r\n\tOFFSET 0 100 0\r\n"
                  "\tCHANNELS 6 XPOSITION yposition Zposition Xrotation Yrotation Zrotation\r\n"
                  "\tJoint Bip01 L Thigh {\r\n\t\tOFFSET 10 0 0\r\n\t\tCHANNELS 3 Xrotation Yrotation Zrotation\r\n"
                  "\t\tEnd site\r\n\t\t{\r\n\t\t\tOFFSET 10 0 0\r\n\t\t}\r\n\t}\r\n}\r\n"
                  "Motion\r\nFrames:2\r\nFrame Time:\t0.0333333\r\n";
  for (char c : frames) v += c == '\n' ? std::string("\r\n") : std::string(1, c);
  v += "9 9 9 9 9 9 9 9 9\r\n";  // a whole frame past the declared two (an exporter's off-by-one)
  const Motion m = read_bvh(dir.write("variants.bvh", v));
  ASSERT_EQ(m.skeleton.joints(), 2);
  EXPECT_EQ(m.skeleton.names[0], "Bip01 Pelvis");
  EXPECT_EQ(m.skeleton.names[1], "Bip01 L Thigh");
  ASSERT_EQ(m.frames(), 2);
  EXPECT_EQ(m.fps, 30.0f);
  for (int t = 0; t < 2; ++t) {
    EXPECT_LT((m.root_positions[t] - plain.root_positions[t]).norm(), 1e-7f);
    for (int j = 0; j < 2; ++j) EXPECT_LT(angle_between(m.rotation(t, j), plain.rotation(t, j)), 1e-6f);
  }
}

TEST(Bvh, PositionChannelsReplaceWhenTheyMatchTheOffsets) {
  const test::TempDir dir;
  // The channels repeat the OFFSET (100 cm high): they replace it, so the root is at 1 m.
  const std::string p = dir.write("replace.bvh", std::string(kTwoJoints) + "0 100 0 0 0 0 0 0 0\n5 101 0 0 0 0 0 0 0\n");
  const Motion m = read_bvh(p);
  EXPECT_LT((m.root_positions[0] - Eigen::Vector3f(0, 1.0f, 0)).norm(), 1e-6f);
  EXPECT_LT((m.root_positions[1] - Eigen::Vector3f(0.05f, 1.01f, 0)).norm(), 1e-6f);
}

struct Clip {
  std::string dir;
  const char* file;
  int frames, joints;
  float fps, min_pelvis_cm, max_pelvis_cm;
};

TEST(Bvh, EveryRealDanceClipLoadsAndReexports) {
  const test::TempDir tmp;
  // Frame counts and rates as data/mocap/README.md and tests/fixtures/mocap/README.md give
  // them; joint counts exclude bandai's folded root.
  // Then the BVH files of Debian's assimp-testmodels (tools/setup --tests installs it): two
  // CMU takes in the units of their conversion (pelvis ~20 "cm"), and a 100 fps boxing take
  // whose header declares one frame fewer than it holds.
  const std::string cmu = std::string(DANCENET_SOURCE_DIR) + "/data/mocap/", bandai = DANCENET_TEST_DATA "/mocap/",
                    assimp = "/usr/share/assimp/models/BVH/";
  const Clip clips[] = {{cmu, "cmu_threejs_pirouette.bvh", 592, 43, 120, 60, 100},
                        {cmu, "cmu05_04_iclone.bvh", 600, 100, 60, 80, 125},
                        {cmu, "cmu05_07_iclone.bvh", 596, 100, 60, 80, 125},
                        {cmu, "cmu05_12_iclone.bvh", 677, 100, 60, 80, 125},
                        {bandai, "bandai1_dance-short_normal_001.bvh", 1901, 21, 30, 30, 116},
                        {assimp, "01_01.bvh", 2752, 31, 120, 14, 23},
                        {assimp, "01_03.bvh", 4511, 31, 120, 16, 31},
                        {assimp, "Boxing_Toes.bvh", 3069, 21, 100, 7, 94}};
  for (const Clip& c : clips) {
    SCOPED_TRACE(c.file);
    const std::string path = c.dir + c.file;
    const Motion m = read_motion(path);
    EXPECT_EQ(m.frames(), c.frames);
    EXPECT_EQ(m.skeleton.joints(), c.joints);
    EXPECT_EQ(m.fps, c.fps);
    float lo = 1e9f, hi = -1e9f;
    for (int t = (c.fps == 120 ? 1 : 0); t < m.frames(); ++t) {
      lo = std::min(lo, m.root_positions[t].y() * 100);
      hi = std::max(hi, m.root_positions[t].y() * 100);
    }
    EXPECT_GT(lo, c.min_pelvis_cm);
    EXPECT_LT(hi, c.max_pelvis_cm);
    // The SMPL name map finds the main chain on every rig.
    const auto map = smpl_joint_map(m.skeleton);
    for (const char* n : {"Pelvis", "L_Hip", "R_Knee", "L_Ankle", "Head", "L_Shoulder", "R_Elbow", "L_Wrist"})
      EXPECT_GE(map[smpl_skeleton().index(n)], 0) << n;
    // Re-export (our channel layout) and re-read: the same world positions.
    const std::string out = tmp.file(std::string("re_") + c.file);
    write_bvh(out, m);
    const Motion r = read_bvh(out);
    const WorldPose a = forward_kinematics(m), b = forward_kinematics(r);
    float worst = 0;
    for (size_t i = 0; i < a.positions.size(); ++i) worst = std::max(worst, (a.positions[i] - b.positions[i]).norm());
    EXPECT_LT(worst, 1e-4f);
  }
  // Left is left: Poser's lShldr maps to L_Shoulder and sits at +x of the pelvis in rest.
  const Motion p = read_bvh(cmu + "cmu_threejs_pirouette.bvh");
  EXPECT_EQ(p.skeleton.names[smpl_joint_map(p.skeleton)[16]], "lShldr");
}

// read_motion refuses the file with one line that names it and says `problem`.
::testing::AssertionResult refused(const std::string& path, const std::string& problem) {
  return test::throws_one_clear_line([&] { read_motion(path); }, path, problem);
}

TEST(Bvh, BadFilesGiveOneLineErrorsNamingTheFile) {
  const test::TempDir dir;
  const std::string good = std::string(kTwoJoints) + "0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0\n";
  EXPECT_TRUE(refused(dir.write("trunc.bvh", good.substr(0, good.size() - 8)), "truncated"));
  EXPECT_TRUE(refused(dir.write("nan.bvh", std::string(kTwoJoints) + "0 0 0 nan 0 0 0 0 0\n0 0 0 0 0 0 0 0 0\n"), "number"));
  EXPECT_TRUE(refused(dir.write("extra.bvh", good + "1 2 3\n"), "more frame data"));
  std::string absurd = good;
  absurd.replace(absurd.find("Frames: 2"), 9, "Frames: 999999999");
  EXPECT_TRUE(refused(dir.write("absurd.bvh", absurd), "truncated"));
  std::string chan = good;
  chan.replace(chan.find("Xrotation"), 9, "Wrotation");
  EXPECT_TRUE(refused(dir.write("chan.bvh", chan), "unknown channel"));
  EXPECT_TRUE(refused(dir.write("empty.bvh", ""), "empty"));
  EXPECT_TRUE(refused(dir.write("head.bvh", "HIERARCHY\nROOT a\n{\n"), "truncated"));
}

TEST(Bvh, RandomMutationsNeverCrash) {
  const test::TempDir dir;
  write_bvh(dir.file("seed.bvh"), testing::smooth_motion(smpl_skeleton(), 3, 30, 2));
  test::Mutations m;
  m.seed = 1234;
  m.files = 400;
  m.max_erase = 20;
  m.alphabet = "{}-.e9 \n";  // BVH's punctuation, number parts and separators
  const test::FuzzOutcome outcome =
      test::fuzz_mutations(test::read_bytes(dir.file("seed.bvh")), dir.file("fuzz.bvh"), m,
                           [](const std::string& p) { validate_motion(read_bvh(p), p); });
  EXPECT_GT(outcome.rejected, 0);  // the mutations do reach the error paths
}

}  // namespace
}  // namespace dancenet::motion
