// Bone mapping: the name rules of the common rigs (shared with the BVH import through
// motion::smpl_joint_map), a --bone-map file over them, and the one-line errors for a rig
// that is not humanoid enough or a file that is not a rigged character.
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/skeleton.hpp"
#include "dancenet/retarget/bone_map.hpp"

#include "export/export_test_util.hpp"
#include "retarget/character_util.hpp"

#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

namespace dancenet::retarget {
namespace {

using namespace testing;

// smpl_joint_map on a bare list of names: SMPL joint name → the name it picked ("" if none).
std::map<std::string, std::string> by_names(const std::vector<std::string>& names) {
  motion::Skeleton s;
  s.names = names;
  s.parents.assign(names.size(), -1);
  const std::vector<int> m = motion::smpl_joint_map(s);
  std::map<std::string, std::string> out;
  for (int j = 0; j < 24; ++j) out[motion::smpl_skeleton().names[j]] = m[j] >= 0 ? names[m[j]] : "";
  return out;
}

TEST(BoneNames, RigifyMetarigAndDeformBones) {
  const auto meta = by_names({"spine", "spine.001", "spine.002", "spine.003", "spine.004", "spine.005", "spine.006", "pelvis.L",
                              "thigh.L", "shin.L", "foot.L", "toe.L", "shoulder.L", "upper_arm.L", "forearm.L", "hand.L",
                              "thigh.R", "upper_arm.R", "heel.02.L", "breast.L"});
  EXPECT_EQ(meta.at("Pelvis"), "spine");
  EXPECT_EQ(meta.at("Spine1"), "spine.001");
  EXPECT_EQ(meta.at("Spine2"), "spine.002");
  EXPECT_EQ(meta.at("Spine3"), "spine.003");
  EXPECT_EQ(meta.at("Neck"), "spine.004");
  EXPECT_EQ(meta.at("Head"), "spine.006");
  EXPECT_EQ(meta.at("L_Hip"), "thigh.L");
  EXPECT_EQ(meta.at("L_Knee"), "shin.L");
  EXPECT_EQ(meta.at("L_Ankle"), "foot.L");
  EXPECT_EQ(meta.at("L_Foot"), "toe.L");
  EXPECT_EQ(meta.at("L_Collar"), "shoulder.L");
  EXPECT_EQ(meta.at("L_Shoulder"), "upper_arm.L");
  EXPECT_EQ(meta.at("L_Elbow"), "forearm.L");
  EXPECT_EQ(meta.at("L_Wrist"), "hand.L");
  EXPECT_EQ(meta.at("R_Shoulder"), "upper_arm.R");
  // A generated rig has ORG- and DEF- copies of each bone: the deforming one wins.
  const auto rig = by_names({"ORG-spine", "DEF-spine", "ORG-spine.001", "DEF-spine.001", "ORG-thigh.L", "DEF-thigh.L",
                             "DEF-thigh.L.001", "MCH-upper_arm.L", "DEF-upper_arm.L"});
  EXPECT_EQ(rig.at("Pelvis"), "DEF-spine");
  EXPECT_EQ(rig.at("Spine1"), "DEF-spine.001");
  EXPECT_EQ(rig.at("L_Hip"), "DEF-thigh.L");
  EXPECT_EQ(rig.at("L_Shoulder"), "DEF-upper_arm.L");
}

TEST(BoneNames, MixamoReadyPlayerMeUnrealVroidBlender) {
  const auto mixamo = by_names({"mixamorig:Hips", "mixamorig:Spine", "mixamorig:Spine1", "mixamorig:Spine2", "mixamorig:Neck",
                                "mixamorig:Head", "mixamorig:LeftShoulder", "mixamorig:LeftArm", "mixamorig:LeftForeArm",
                                "mixamorig:LeftHand", "mixamorig:LeftUpLeg", "mixamorig:LeftLeg", "mixamorig:LeftFoot",
                                "mixamorig:LeftToeBase"});
  EXPECT_EQ(mixamo.at("Spine1"), "mixamorig:Spine");
  EXPECT_EQ(mixamo.at("Spine2"), "mixamorig:Spine1");
  EXPECT_EQ(mixamo.at("Spine3"), "mixamorig:Spine2");
  EXPECT_EQ(mixamo.at("L_Shoulder"), "mixamorig:LeftArm");
  EXPECT_EQ(mixamo.at("L_Knee"), "mixamorig:LeftLeg");
  const auto rpm = by_names({"Hips", "Spine", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "LeftArm", "LeftForeArm"});
  EXPECT_EQ(rpm.at("Pelvis"), "Hips");
  EXPECT_EQ(rpm.at("L_Elbow"), "LeftForeArm");
  const auto unreal = by_names({"root", "pelvis", "spine_01", "spine_02", "spine_03", "neck_01", "head", "clavicle_l",
                                "upperarm_l", "lowerarm_l", "hand_l", "thigh_l", "calf_l", "foot_l", "ball_l"});
  EXPECT_EQ(unreal.at("Pelvis"), "pelvis");
  EXPECT_EQ(unreal.at("Spine1"), "spine_01");
  EXPECT_EQ(unreal.at("Spine2"), "spine_02");
  EXPECT_EQ(unreal.at("Spine3"), "spine_03");
  EXPECT_EQ(unreal.at("Neck"), "neck_01");
  EXPECT_EQ(unreal.at("L_Collar"), "clavicle_l");
  EXPECT_EQ(unreal.at("L_Shoulder"), "upperarm_l");
  EXPECT_EQ(unreal.at("L_Elbow"), "lowerarm_l");
  EXPECT_EQ(unreal.at("L_Knee"), "calf_l");
  EXPECT_EQ(unreal.at("L_Foot"), "ball_l");
  const auto vroid = by_names({"J_Bip_C_Hips", "J_Bip_C_Spine", "J_Bip_C_Chest", "J_Bip_C_UpperChest", "J_Bip_C_Neck",
                               "J_Bip_C_Head", "J_Bip_L_UpperLeg", "J_Bip_L_LowerLeg", "J_Bip_R_UpperArm", "J_Bip_R_Hand"});
  EXPECT_EQ(vroid.at("Pelvis"), "J_Bip_C_Hips");
  EXPECT_EQ(vroid.at("Spine2"), "J_Bip_C_Chest");
  EXPECT_EQ(vroid.at("Spine3"), "J_Bip_C_UpperChest");
  EXPECT_EQ(vroid.at("L_Knee"), "J_Bip_L_LowerLeg");
  EXPECT_EQ(vroid.at("R_Shoulder"), "J_Bip_R_UpperArm");
  EXPECT_EQ(vroid.at("R_Wrist"), "J_Bip_R_Hand");
  const auto blender = by_names({"hips", "UpperArm_L", "forearm.R", "Thigh.L", "shin_R"});
  EXPECT_EQ(blender.at("L_Shoulder"), "UpperArm_L");
  EXPECT_EQ(blender.at("R_Elbow"), "forearm.R");
  EXPECT_EQ(blender.at("L_Hip"), "Thigh.L");
  EXPECT_EQ(blender.at("R_Knee"), "shin_R");
}

// A rig whose head and left hand bear names no rule knows.
CharacterSpec odd_rig() {
  CharacterSpec spec;
  spec.names = {{"Head", "noggin"}, {"L_Wrist", "paw_sinister"}, {"L_Hand", "claw_sinister"}};
  return spec;
}

TEST(BoneMap, MissingEssentialJointsAreOneLineNamingThemAndTheFix) {
  const test::TempDir dir;
  const Character c = load_character(write_test_character(dir.file("odd.glb"), odd_rig()));
  const std::string message = test::error_message([&] { map_bones(c, ""); });
  EXPECT_TRUE(test::is_one_clear_line(message, dir.file("odd.glb"), "Head, L_Wrist")) << message;
  EXPECT_NE(message.find("--bone-map"), std::string::npos) << message;
}

TEST(BoneMap, AFileNamesTheBonesTheRulesMiss) {
  const test::TempDir dir;
  const Character c = load_character(write_test_character(dir.file("odd.glb"), odd_rig()));
  const std::string file = dir.write("map.json", R"({"Head": "noggin", "leftHand": "paw_sinister", "L_Hand": null})");
  const BoneMap map = map_bones(c, file);
  EXPECT_EQ(c.names[map.node[15]], "noggin");
  EXPECT_EQ(c.names[map.node[20]], "paw_sinister");
  EXPECT_EQ(map.node[22], -1);
  EXPECT_EQ(map.source, "bone names and " + file);

  EXPECT_TRUE(test::throws_one_clear_line([&] { map_bones(c, dir.write("a.json", R"({"Elbow": "x"})")); }, dir.file("a.json"), "unknown joint 'Elbow'"));
  EXPECT_TRUE(test::throws_one_clear_line([&] { map_bones(c, dir.write("b.json", R"({"Head": "hat"})")); }, dir.file("b.json"), "no bone named 'hat'"));
  EXPECT_TRUE(test::throws_one_clear_line([&] { map_bones(c, dir.write("c.json", R"(["Head"])")); }, dir.file("c.json")));
  EXPECT_TRUE(test::throws_one_clear_line([&] { map_bones(c, dir.write("d.json", "{")); }, dir.file("d.json")));
  EXPECT_TRUE(test::throws_one_clear_line([&] { map_bones(c, dir.file("none.json")); }, dir.file("none.json")));
  // A map that turns the body upside down is not a humanoid.
  EXPECT_TRUE(test::throws_one_clear_line([&] { map_bones(c, dir.write("e.json", R"({"Head": "L_Knee", "L_Knee": "noggin", "L_Wrist": "paw_sinister"})")); },
                                          dir.file("odd.glb"), "does not hang below"));
}

TEST(BoneMap, NoSkinOrNoFileIsOneLine) {
  const test::TempDir dir;
  const std::string unrigged = dir.write("static.gltf", R"({"asset": {"version": "2.0"}, "nodes": [{"name": "box"}], "scenes": [{"nodes": [0]}]})");
  EXPECT_TRUE(test::throws_one_clear_line([&] { load_character(unrigged); }, unrigged, "has no skin"));
  EXPECT_TRUE(test::throws_one_clear_line([&] { load_character(dir.file("missing.glb")); }, dir.file("missing.glb")));
  EXPECT_TRUE(test::throws_one_clear_line([&] { load_character(dir.write("empty.glb", "")); }, dir.file("empty.glb"), "empty"));
  const std::string cut = test::read_bytes(write_test_character(dir.file("rig.glb"), {}));
  EXPECT_TRUE(test::throws_one_clear_line([&] { load_character(dir.write("cut.glb", cut.substr(0, cut.size() / 2))); }, dir.file("cut.glb")));
}

TEST(BoneMap, CommandLineErrorsAreOneLineAndWriteNothing) {
  const test::TempDir dir;
  const std::string odd = write_test_character(dir.file("odd.glb"), odd_rig());
  const motion::Motion dance = exporter::testing::smooth_motion(10, 30, 3);
  motion::write_motion_json(dir.file("dance.json"), dance);
  const std::string out = dir.file("out.glb");
  auto run = [&](const std::string& args) { return test::run_dancenet("retarget '" + dir.file("dance.json") + "' " + args); };
  EXPECT_TRUE(test::fails_with_one_clear_line(run("--character '" + odd + "' --out '" + out + "'"), odd, "--bone-map"));
  EXPECT_TRUE(test::fails_with_one_clear_line(run("--character '" + dir.file("no.glb") + "' --out '" + out + "'"), dir.file("no.glb")));
  EXPECT_TRUE(test::fails_with_one_clear_line(run("--character '" + odd + "' --out '" + dir.file("out.fbx") + "'"), dir.file("out.fbx"), ".glb, .gltf or .vrm"));
  EXPECT_FALSE(std::filesystem::exists(out));
  const std::string map = dir.write("map.json", R"({"Head": "noggin", "L_Wrist": "paw_sinister"})");
  const test::CommandResult ok = run("--character '" + odd + "' --out '" + out + "' --bone-map '" + map + "'");
  EXPECT_EQ(ok.status, 0) << ok;
  EXPECT_TRUE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace dancenet::retarget
