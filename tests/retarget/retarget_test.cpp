// Retargeting onto characters made by the tests themselves (character_util.hpp): a VRM 1.0
// and a VRM 0.x avatar whose bone names say nothing (the humanoid extension maps them), in an
// A-pose; a rig without a chest bone; other proportions. The written file is read back with
// the tests' own glTF reader and compared with the SMPL dance; the rest of the file must be
// as it was.
#include "dancenet/motion/foot_plant.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/retarget/dance_file.hpp"
#include "dancenet/retarget/write_character.hpp"

#include "export/export_test_util.hpp"
#include "retarget/character_util.hpp"

#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

namespace dancenet::retarget {
namespace {

using namespace testing;

// Bone names no rule knows ("b100" ...): only the VRM humanoid can map them. (Appended, not
// "b" + to_string: GCC 12 warns falsely about the latter, bug 105329.)
std::string opaque_name(int j) {
  std::string n = "b";
  n += std::to_string(100 + j);
  return n;
}

CharacterSpec opaque_names(int vrm) {
  CharacterSpec spec;
  for (int j = 0; j < 24; ++j) spec.names[motion::smpl_skeleton().names[j]] = opaque_name(j);
  spec.arm_down_deg = 40;
  spec.size = 0.9f;
  spec.vrm = vrm;
  return spec;
}

std::vector<int> all_frames(int n) {
  std::vector<int> f(n);
  for (int i = 0; i < n; ++i) f[i] = i;
  return f;
}

std::vector<double> times_of(const std::vector<int>& frames, float fps) {
  std::vector<double> t;
  for (int k : frames) t.push_back(k / double(fps));
  return t;
}

// How the dance written to `file` (its animation 1, read back by our reader) follows `dance`,
// at every frame.
Follow follows_at_every_frame(const std::string& file, const motion::Motion& dance, const CharacterSpec& spec) {
  const std::vector<int> frames = all_frames(dance.frames());
  return check_follows(read_view(file, 1, times_of(frames, dance.fps)), dance, frames, bones_of(spec));
}

TEST(Retarget, Vrm1AvatarMapsByItsHumanoidAndFollowsTheDance) {
  const test::TempDir dir;
  const CharacterSpec spec = opaque_names(1);
  const std::string in = write_test_character(dir.file("avatar.vrm"), spec);
  const Character c = load_character(in);
  const BoneMap map = map_bones(c, "");
  EXPECT_EQ(map.source, "VRM 1.0 humanoid");
  for (int j = 0; j < 24; ++j) EXPECT_EQ(c.names[map.node[j]], opaque_name(j));

  const motion::Motion dance = exporter::testing::smooth_motion(60, 30, 7);
  CharacterTarget target = prepare_character(in, "", dir.file("dance.vrm"));
  const CharacterAnimation a = write_dance(target, dance, "smooth");
  EXPECT_NEAR(a.scale, 0.9, 1e-3);
  const Follow f = follows_at_every_frame(dir.file("dance.vrm"), dance, spec);
  EXPECT_LT(f.worst_angle_deg, 5.0) << f.worst_bone;
  EXPECT_LT(f.worst_leg_deg, 5.0) << f.worst_leg;
  EXPECT_LT(f.worst_hand_head, 0.05);
}

TEST(Retarget, Vrm0AvatarMapsByItsHumanoid) {
  const test::TempDir dir;
  const Character c = load_character(write_test_character(dir.file("avatar.vrm"), opaque_names(10)));
  const BoneMap map = map_bones(c, "");
  EXPECT_EQ(map.source, "VRM 0.x humanoid");
  for (int j = 0; j < 24; ++j) EXPECT_EQ(c.names[map.node[j]], opaque_name(j));
}

TEST(Retarget, TheRestOfTheFileIsUntouchedAndTheDanceIsANewAnimation) {
  const test::TempDir dir;
  const std::string in = write_test_character(dir.file("avatar.vrm"), opaque_names(1));
  const motion::Motion dance = exporter::testing::smooth_motion(20, 30, 8);
  CharacterTarget target = prepare_character(in, "", dir.file("out.vrm"));
  target.animation_name = "my dance";
  write_dance(target, dance, "smooth");
  const Glb before = split_glb(test::read_bytes(in)), after = split_glb(test::read_bytes(dir.file("out.vrm")));
  for (const char* key : {"meshes", "materials", "skins", "scenes", "extensions", "extensionsUsed", "asset"})
    EXPECT_EQ(before.json[key], after.json[key]) << key;
  for (size_t i = 0; i < before.json["accessors"].size(); ++i) EXPECT_EQ(before.json["accessors"][i], after.json["accessors"][i]);
  for (size_t i = 0; i < before.json["bufferViews"].size(); ++i)
    EXPECT_EQ(before.json["bufferViews"][i], after.json["bufferViews"][i]);
  EXPECT_EQ(after.bin.substr(0, before.bin.size()), before.bin);  // the old bytes, the keys after them
  ASSERT_EQ(after.json["animations"].size(), 2u);
  EXPECT_EQ(before.json["animations"][0], after.json["animations"][0]);
  EXPECT_EQ(after.json["animations"][1]["name"], "my dance");
  // Asking for the same name again is refused: two animations of one name confuse players.
  CharacterTarget again = prepare_character(dir.file("out.vrm"), "", dir.file("again.vrm"));
  again.animation_name = "my dance";
  EXPECT_THROW(write_dance(again, dance, "smooth"), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir.file("again.vrm")));
}

TEST(Retarget, GltfOutputCarriesTheBinaryBesideIt) {
  const test::TempDir dir;
  CharacterSpec spec;
  spec.names = {{"Pelvis", "mixamorig:Hips"}, {"L_Shoulder", "mixamorig:LeftArm"}};
  const std::string in = write_test_character(dir.file("rig.glb"), spec);
  std::filesystem::create_directories(dir.file("sub"));
  CharacterTarget target = prepare_character(in, "", dir.file("sub/out.gltf"));
  const motion::Motion dance = exporter::testing::smooth_motion(30, 30, 9);
  write_dance(target, dance, "smooth");
  ASSERT_TRUE(std::filesystem::exists(dir.file("sub/out.bin")));
  const Follow f = follows_at_every_frame(dir.file("sub/out.gltf"), dance, spec);
  EXPECT_LT(f.worst_angle_deg, 5.0) << f.worst_bone;
  EXPECT_LT(f.worst_leg_deg, 5.0) << f.worst_leg;
  // Written over itself, the .gltf keeps its old .bin and puts the new keys beside it.
  CharacterTarget again = prepare_character(dir.file("sub/out.gltf"), "", dir.file("sub/out.gltf"));
  again.animation_name = "again";
  write_dance(again, dance, "smooth");
  EXPECT_TRUE(std::filesystem::exists(dir.file("sub/out_dance.bin")));
  EXPECT_EQ(load_character(dir.file("sub/out.gltf")).animations, 3);
  // And back from the .gltf to a .glb.
  CharacterTarget back = prepare_character(dir.file("sub/out.gltf"), "", dir.file("back.glb"));
  back.animation_name = "second";
  write_dance(back, dance, "smooth");
  EXPECT_EQ(load_character(dir.file("back.glb")).animations, 4);
  const Follow g = follows_at_every_frame(dir.file("back.glb"), dance, spec);
  EXPECT_LT(g.worst_angle_deg, 5.0) << g.worst_bone;
}

TEST(Retarget, MissingOptionalJointsAreAbsorbed) {
  const test::TempDir dir;
  CharacterSpec spec;
  spec.dropped = {"Spine2", "Spine3", "L_Collar", "R_Collar", "L_Hand", "R_Hand", "L_Foot", "R_Foot"};
  spec.names = {{"L_Shoulder", "upperarm_l"}, {"R_Shoulder", "upperarm_r"}};  // "shoulder" alone is a collar in most rigs
  spec.size = 1.2f;
  const std::string in = write_test_character(dir.file("rig.glb"), spec);
  CharacterTarget target = prepare_character(in, "", dir.file("out.glb"));
  const motion::Motion dance = exporter::testing::smooth_motion(40, 30, 10);
  const CharacterAnimation a = write_dance(target, dance, "smooth");
  EXPECT_EQ(a.nodes.size(), 16u);
  const Follow f = follows_at_every_frame(dir.file("out.glb"), dance, spec);
  EXPECT_LT(f.worst_angle_deg, 5.0) << f.worst_bone;
  EXPECT_LT(f.worst_leg_deg, 5.0) << f.worst_leg;
  EXPECT_LT(f.worst_hand_head, 0.05);
}

// SMPL turns 90° on its planted left foot. A character with hips 60 % wider swings its wider
// pelvis round the same foot: without the leg IK its foot would slide (~4 cm); with it, the
// foot stays within 1 cm while the other bones keep SMPL's directions.
TEST(Retarget, APlantedFootStaysPlantedWhenTheBodyTurnsOnIt) {
  const test::TempDir dir;
  CharacterSpec spec;
  spec.hip_width = 1.6f;
  const Character c = load_character(write_test_character(dir.file("wide.glb"), spec));
  const BoneMap map = map_bones(c, "");
  motion::Motion turn;
  turn.skeleton = motion::smpl_skeleton();
  std::vector<Eigen::Quaternionf> rest(24, Eigen::Quaternionf::Identity());
  std::vector<Eigen::Vector3f> p(24);
  std::vector<Eigen::Quaternionf> r(24);
  motion::forward_kinematics_frame(turn.skeleton, Eigen::Vector3f::Zero(), rest.data(), p.data(), r.data());
  motion::Motion still;
  still.skeleton = turn.skeleton;
  still.root_positions = {Eigen::Vector3f::Zero()};
  still.local_rotations = rest;
  const Eigen::Vector3f lift(0, -motion::sole_heights(still)[0], 0), ankle = p[7] + lift;
  const int T = 40;
  for (int t = 0; t < T; ++t) {
    const Eigen::Quaternionf yaw(Eigen::AngleAxisf(float(M_PI / 2) * std::min(1.0f, t / 30.0f), Eigen::Vector3f::UnitY()));
    turn.root_positions.push_back(ankle + yaw * (lift - ankle));
    turn.local_rotations.push_back(yaw);
    turn.local_rotations.insert(turn.local_rotations.end(), rest.begin() + 1, rest.end());
  }
  std::vector<int> frames = all_frames(T);
  for (bool ik : {true, false}) {
    RetargetOptions o;
    o.plant_feet = ik;
    write_character(dir.file("turn.glb"), c, retarget_motion(turn, c, map, o), "turn");
    const Follow f = check_follows(read_view(dir.file("turn.glb"), 1, times_of(frames, 30)), turn, frames, bones_of(spec));
    EXPECT_GE(f.plants, 1);
    EXPECT_LT(f.worst_angle_deg, 5.0) << f.worst_bone;
    if (ik)
      EXPECT_LT(f.worst_plant_m, 0.01);
    else
      EXPECT_GT(f.worst_plant_m, 0.02);  // what the IK is for
  }
}

TEST(Retarget, RefusesDancesOffTheSmplSkeletonOrEmpty) {
  const test::TempDir dir;
  const Character c = load_character(write_test_character(dir.file("rig.glb"), {}));
  const BoneMap map = map_bones(c, "");
  motion::Motion empty;
  empty.skeleton = motion::smpl_skeleton();
  EXPECT_THROW(retarget_motion(empty, c, map), std::runtime_error);
  motion::Motion other = exporter::testing::smooth_motion(5, 30, 1);
  other.skeleton.names[3] = "Other";
  EXPECT_THROW(retarget_motion(other, c, map), std::runtime_error);
}

}  // namespace
}  // namespace dancenet::retarget
