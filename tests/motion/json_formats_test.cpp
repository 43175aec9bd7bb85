// PhantomDance JSON (Unity convention) and our JSON format: round trips, the handedness
// proof, the bone list under either of PhantomDance's keys, and clear errors for bad files.
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/hermite.hpp"
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/pose.hpp"
#include "dancenet/motion/skeleton.hpp"
#include "test_util.hpp"

#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <utility>
#include <fstream>

namespace dancenet::motion {
namespace {

using nlohmann::json;

void expect_same_motion(const Motion& a, const Motion& b, float rot_tol_rad, float pos_tol_m) {
  ASSERT_EQ(a.frames(), b.frames());
  ASSERT_EQ(a.skeleton.names, b.skeleton.names);
  ASSERT_EQ(a.skeleton.parents, b.skeleton.parents);
  for (int t = 0; t < a.frames(); ++t) {
    EXPECT_LT((a.root_positions[t] - b.root_positions[t]).norm(), pos_tol_m);
    for (int j = 0; j < a.skeleton.joints(); ++j)
      EXPECT_LT(angle_between(a.rotation(t, j), b.rotation(t, j)), rot_tol_rad) << "t=" << t << " j=" << j;
  }
}

// A Unity-frame PhantomDance file of one frame where the left arm is raised: the character
// faces +z, so in Unity (x right) its left side is −x, and the L_Shoulder's world rotation
// takes −x to +y (−90° about z).
json raised_left_arm_unity() {
  const Skeleton& s = smpl_skeleton();
  json rots = json::array();
  const float h = std::sqrt(0.5f);
  for (int j = 0; j < 24; ++j) {
    // The arm chain below L_Shoulder inherits its world rotation.
    bool on_arm = false;
    for (int k = j; k > 0; k = s.parents[k])
      if (k == s.index("L_Shoulder")) on_arm = true;
    rots.push_back(on_arm ? json::array({0, 0, -h, h}) : json::array({0, 0, 0, 1}));
  }
  return {{"bone_name", s.names}, {"root_positions", json::array({json::array({0.0, 0.9, 0.0})})},
          {"rotations", json::array({rots})}};
}

TEST(PhantomDance, LeftHandStaysOnTheCharactersLeft) {
  const test::TempDir dir;
  const std::string p = dir.write("pd_left.json", raised_left_arm_unity().dump());
  const Motion m = read_phantomdance(p);
  EXPECT_EQ(m.fps, 30.0f);
  const WorldPose w = forward_kinematics(m);
  const Skeleton& s = m.skeleton;
  const Eigen::Vector3f hand = w.positions[s.index("L_Hand")], shoulder = w.positions[s.index("L_Shoulder")];
  const Eigen::Vector3f pelvis = w.positions[0], rhand = w.positions[s.index("R_Hand")];
  EXPECT_GT(hand.x(), pelvis.x() + 0.1f);  // left is +x in our (SMPL) frame
  EXPECT_GT(hand.y(), shoulder.y() + 0.4f);  // and the arm points up
  EXPECT_LT(rhand.x(), pelvis.x() - 0.3f);  // the right arm hangs out on the right, in rest pose
  EXPECT_LT(std::abs(rhand.y() - w.positions[s.index("R_Shoulder")].y()), 0.1f);
}

TEST(PhantomDance, RoundTripsThroughUnityFrame) {
  const test::TempDir dir;
  Motion m = testing::smooth_motion(smpl_skeleton(), 12, 30, 11);
  const std::string p = dir.file("pd_rt.json");
  write_phantomdance(p, m);
  // The file is in Unity's frame: x mirrored.
  const json j = json::parse(std::ifstream(p));
  EXPECT_NEAR(j["root_positions"][3][0].get<float>(), -m.root_positions[3].x(), 1e-6f);
  expect_same_motion(m, read_phantomdance(p), 1e-3f, 1e-6f);
  EXPECT_EQ(read_motion(p).frames(), 12);
}

TEST(MotionJson, RoundTripsEveryField) {
  const test::TempDir dir;
  Motion m = testing::smooth_motion(smpl_skeleton(), 9, 60, 12);
  m.beats = {0.0, 0.5, 1.0};
  const std::string p = dir.file("ours.json");
  write_motion_json(p, m);
  const Motion r = read_motion(p);
  EXPECT_EQ(r.fps, 60.0f);
  EXPECT_EQ(r.beats, m.beats);
  expect_same_motion(m, r, 1e-4f, 1e-6f);
  const json j = json::parse(std::ifstream(p));
  const WorldPose w = forward_kinematics(m);
  EXPECT_NEAR(j["joint_positions"][4][20][1].get<float>(), w.positions[4 * 24 + 20].y(), 1e-6f);
  // Without local_rotations, the world rotations give the same motion.
  json k = j;
  k.erase("local_rotations");
  expect_same_motion(m, read_motion_json(dir.write("world_only.json", k.dump())), 1e-3f, 1e-6f);
}

TEST(MotionJson, CarriesTheCurvesTheSongAndItsBarsWhenGiven) {
  const test::TempDir dir;
  const Motion src = testing::smooth_motion(smpl_skeleton(), 31, 30, 4);
  const CurveFit fit = fit_curves(to_pose_vectors(src), 30, {0, 15, 30}, FitMethod::kThirds);
  const Motion m = curves_to_motion(fit, src.skeleton, 30);
  const std::string p = dir.file("curves.json");
  write_motion_json(p, m, &fit, "song.wav");
  const json j = json::parse(std::ifstream(p));
  EXPECT_EQ(j["song"], "song.wav");
  ASSERT_EQ(j["curves"]["intervals"].size(), 2u);
  const json& second = j["curves"]["intervals"][1];
  EXPECT_DOUBLE_EQ(second["begin_s"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(second["end_s"].get<double>(), 1.0);
  ASSERT_EQ(second["s3"].size(), size_t(7 * 24));
  for (size_t c = 0; c < 7 * 24; c += 17) {
    EXPECT_EQ(second["u2"][c].get<float>(), fit.intervals[1].curves[c].u2);
    EXPECT_EQ(second["p4"][c].get<float>(), fit.intervals[1].curves[c].p4);
    EXPECT_EQ(second["s3"][c].get<float>(), fit.intervals[1].curves[c].s3);
  }
  expect_same_motion(m, read_motion(p), 1e-4f, 1e-6f);  // the reader ignores the additions
  write_motion_json(dir.file("plain.json"), m);           // and without them, none are written
  const json plain = json::parse(std::ifstream(dir.file("plain.json")));
  EXPECT_FALSE(plain.contains("curves") || plain.contains("song") || plain.contains("bars") || plain.contains("phrases"));
  // The song's bars and phrases, as given, and ignored by the reader too.
  const std::string barred = dir.file("bars.json");
  write_motion_json(barred, m, nullptr, "", {{0.0, 0.5}, {0.0}});
  const json b = json::parse(std::ifstream(barred));
  EXPECT_EQ(b["bars"], json::array({0.0, 0.5}));
  EXPECT_EQ(b["phrases"], json::array({0.0}));
  expect_same_motion(m, read_motion(barred), 1e-4f, 1e-6f);
  // Curves of another skeleton are refused before anything is written.
  CurveFit wrong = fit;
  for (auto& iv : wrong.intervals) iv.curves.pop_back();
  EXPECT_TRUE(test::throws_one_clear_line([&] { write_motion_json(dir.file("wrong.json"), m, &wrong); },
                                          dir.file("wrong.json"), "the curves have 167 parameters"));
  EXPECT_FALSE(std::filesystem::exists(dir.file("wrong.json")));
}

// read_motion refuses the file with one line that names it and says `problem`.
::testing::AssertionResult refused(const std::string& path, const std::string& problem) {
  return test::throws_one_clear_line([&] { read_motion(path); }, path, problem);
}

TEST(PhantomDance, TakesTheBoneListFromNameOrBoneName) {
  const test::TempDir dir;
  // Bones listed out of SMPL order (the shoulders swapped, with their rotations), so a
  // reader that ignored the list would put the raised arm on the wrong side.
  json unity = raised_left_arm_unity();
  const int l = smpl_skeleton().index("L_Shoulder"), r = smpl_skeleton().index("R_Shoulder");
  std::swap(unity["bone_name"][l], unity["bone_name"][r]);
  std::swap(unity["rotations"][0][l], unity["rotations"][0][r]);
  const Motion reference = read_phantomdance(dir.write("pd_bone_name.json", unity.dump()));

  json older = unity;  // the older toolkit release: the list under `name`
  older["name"] = older["bone_name"];
  older.erase("bone_name");
  expect_same_motion(reference, read_phantomdance(dir.write("pd_name.json", older.dump())), 1e-6f, 1e-7f);
  json both = unity;  // both keys, the same list
  both["name"] = both["bone_name"];
  expect_same_motion(reference, read_phantomdance(dir.write("pd_both.json", both.dump())), 1e-6f, 1e-7f);
  json titled = unity;  // beside `bone_name`, a `name` that is not a list is a title
  titled["name"] = "take 3";
  expect_same_motion(reference, read_phantomdance(dir.write("pd_titled.json", titled.dump())), 1e-6f, 1e-7f);

  json neither = unity;
  neither.erase("bone_name");
  EXPECT_TRUE(refused(dir.write("pd_neither.json", neither.dump()), "missing field 'bone_name' (or 'name')"));
  json disagree = both;
  std::swap(disagree["name"][l], disagree["name"][r]);
  EXPECT_TRUE(refused(dir.write("pd_disagree.json", disagree.dump()), "'bone_name' and 'name' list different bones"));
  json bad_name = older;
  bad_name["name"] = "take 3";
  EXPECT_TRUE(refused(dir.write("pd_bad_name.json", bad_name.dump()), "'name' is not a non-empty array"));
}

TEST(MotionJson, BadFilesGiveOneLineErrorsNamingTheFile) {
  const test::TempDir dir;
  json good = raised_left_arm_unity();
  json a = good;
  a["rotations"][0][3] = json::array({0, 0, 0, 2});
  EXPECT_TRUE(refused(dir.write("nonunit.json", a.dump()), "unit quaternion"));
  json b = good;
  b["bone_name"][5] = "Tail";
  EXPECT_TRUE(refused(dir.write("unknown.json", b.dump()), "unknown joint 'Tail'"));
  json c = good;
  c["root_positions"].push_back(json::array({0, 0, 0}));
  EXPECT_TRUE(refused(dir.write("frames.json", c.dump()), "frames"));
  json d = good;
  d["root_positions"][0][1] = nullptr;
  EXPECT_TRUE(refused(dir.write("nan.json", d.dump()), "non-number"));
  json e = good;
  e["rotations"][0].erase(2);
  EXPECT_TRUE(refused(dir.write("joints.json", e.dump()), "joints"));
  std::string text = good.dump();
  EXPECT_TRUE(refused(dir.write("trunc.json", text.substr(0, text.size() / 2)), "not valid JSON"));
  EXPECT_TRUE(refused(dir.write("empty.json", ""), "empty"));
  EXPECT_TRUE(refused(dir.file("absent.json"), "cannot open"));
  EXPECT_TRUE(refused(dir.write("x.unknown", "abc"), "unknown motion format"));
}

}  // namespace
}  // namespace dancenet::motion
