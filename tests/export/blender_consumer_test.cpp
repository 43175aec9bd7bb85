// Our files imported by the consumer animators use: Blender (Debian's `blender` 3.4.1 with its
// bundled glTF 2.0 importer io_scene_gltf2 3.4.50 and BVH importer io_anim_bvh 1.0.1;
// tools/setup installs it). tools/consumers/blender_sample.py imports each file headless,
// sets the scene frame for each time asked, evaluates the depsgraph and prints every pose
// bone's world head position and (glTF) skinned vertices after the armature modifier, in
// our Y-up frame. These tests compare them with our forward kinematics. Blender's glTF
// importer re-orients bones (its bone heuristic), so joint positions are compared, not bone
// rotations; the skinned vertices check the rest of the chain. One Blender start per test
// (~3 s of CPU), several files each. docs/export.md lists the tolerances and what Blender
// does differently from the spec (nlerp between frames, its own Bézier handles for
// CUBICSPLINE).
#include "dancenet/data/retarget.hpp"
#include "dancenet/export/body_mesh.hpp"
#include "dancenet/export/gltf.hpp"
#include "dancenet/motion/formats.hpp"

#include "export/blender_util.hpp"
#include "export/consumer_util.hpp"
#include "export/gltf_eval.hpp"

#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>

namespace dancenet::exporter {
namespace {

using namespace testing;

// 150 frames (5 s at 30 fps) of a real dance: Bandai's dance-short mocap, retargeted onto SMPL.
motion::Motion mocap_dance() {
  motion::Motion src = motion::read_bvh(DANCENET_TEST_DATA "/mocap/bandai1_dance-short_normal_001.bvh");
  motion::Motion m = data::retarget_to_smpl(src, "bandai1_dance-short_normal_001");
  const int first = 600, count = 150, J = m.skeleton.joints();
  m.root_positions = {m.root_positions.begin() + first, m.root_positions.begin() + first + count};
  m.local_rotations = {m.local_rotations.begin() + size_t(first) * J, m.local_rotations.begin() + size_t(first + count) * J};
  m.beats.clear();
  return m;
}

TEST(BlenderConsumer, MocapGlbGltfAndBvhPlayTheMotion) {
  const motion::Motion m = mocap_dance();
  const auto& s = m.skeleton;
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  // Frames first, then times between frames: there Blender's LINEAR F-curves lerp each
  // quaternion component and the pose normalises (nlerp), not the spec's slerp.
  std::vector<double> times = frame_times(m, 3);
  const size_t frames = times.size();
  for (int k = 1; k + 1 < m.frames(); k += 7) times.push_back((k + 0.37) / m.fps);
  std::vector<Pose> want, slerped;
  for (size_t i = 0; i < times.size(); ++i) {
    want.push_back(motion_pose(m, times[i], Between::nlerp));
    slerped.push_back(motion_pose(m, times[i], Between::slerp));
  }
  write_gltf(dir + "/dance.glb", m);
  write_gltf(dir + "/dance.gltf", m);
  motion::write_bvh(dir + "/dance.bvh", m);
  const auto views = blender({{dir + "/dance.glb", times, 7}, {dir + "/dance.gltf", times, 7}, {dir + "/dance.bvh", times}}, dir);
  const Eigen::Vector3f bind_root = make_body_mesh(s).bind_root;
  for (int f = 0; f < 2; ++f) {
    const BlenderView& v = views[f];
    const std::string what = file_name(v.json["file"]);
    expect_armature(v, s, rest_heads(s, bind_root), m.duration(), "LINEAR");
    const double at_frames = position_error(v, s, want, 0, frames), between = position_error(v, s, want, frames, times.size());
    const double skin = skin_error(v, s, want, 0, times.size());
    std::printf("[blender] %s: joints within %.2e m at frames, %.2e m between (nlerp; %.2e m from slerp); skinned vertices within %.2e m\n",
                what.c_str(), at_frames, between, position_error(v, s, slerped, frames, times.size()), skin);
    EXPECT_LT(at_frames, 1e-5) << what;
    EXPECT_LT(between, 1e-5) << what;
    EXPECT_LT(skin, 1e-5) << what;
  }
  // BVH: Blender keys each frame's Euler angles (in the file's channel order, relative to
  // its bone's rest orientation) and lerps the angles between frames, which is no
  // quaternion reading; so only frames are compared.
  const BlenderView& bvh = views[2];
  expect_armature(bvh, s, rest_heads(s, Eigen::Vector3f::Zero()), m.duration(), "LINEAR");
  const double at_frames = position_error(bvh, s, want, 0, frames);
  std::printf("[blender] dance.bvh: joints within %.2e m at frames; %.2e m from slerp between frames\n", at_frames,
              position_error(bvh, s, slerped, frames, times.size()));
  EXPECT_LT(at_frames, 1e-5);
}

// Times at which every channel of the file's animation has a key.
std::vector<double> common_key_times(const tinygltf::Model& model) {
  std::map<float, int> count;
  const auto& anim = model.animations.at(0);
  for (const auto& ch : anim.channels) {
    const std::vector<float> in = floats(model, anim.samplers.at(ch.sampler).input);
    for (float t : std::set<float>(in.begin(), in.end())) ++count[t];
  }
  std::vector<double> t;
  for (const auto& [time, n] : count)
    if (n == int(anim.channels.size())) t.push_back(time);
  return t;
}

TEST(BlenderConsumer, CurvesGlbAndGltfHoldTheKeys) {
  // Blender's importer keeps a CUBICSPLINE key's value but not its tangents (it gives the
  // Bézier keys its own automatic handles), so the file's pose is exact only where keys
  // are: at the times where every channel has one (the beats), checked tightly; between
  // keys the distance to the dance the tracks describe is only measured.
  const auto& s = motion::smpl_skeleton();
  const CurvesDance dance(8, 0.5, 62);
  const auto& tracks = dance.tracks;
  const auto& m = dance.motion;
  const GltfOptions& opt = dance.options;
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  write_gltf(dir + "/dance.glb", m, opt);
  write_gltf(dir + "/dance.gltf", m, opt);
  std::vector<double> times = common_key_times(load_gltf(dir + "/dance.glb"));
  ASSERT_EQ(times.size(), 9u);
  const size_t keys = times.size();
  for (double t = 0.0123; t < 4.0; t += 0.0517) times.push_back(t);
  std::vector<Pose> want;
  for (double t : times) want.push_back(track_pose(s, tracks, t));
  const auto views = blender({{dir + "/dance.glb", times, 9}, {dir + "/dance.gltf", times, 9}}, dir);
  for (const BlenderView& v : views) {
    const std::string what = file_name(v.json["file"]);
    expect_armature(v, s, rest_heads(s, make_body_mesh(s).bind_root), 4.0, "BEZIER");
    const double at_keys = position_error(v, s, want, 0, keys), skin = skin_error(v, s, want, 0, keys);
    std::printf("[blender] curves %s: joints within %.2e m at the keys, skinned vertices %.2e m; between keys %.2e m off the curves\n",
                what.c_str(), at_keys, skin, position_error(v, s, want, keys, times.size()));
    EXPECT_LT(at_keys, 1e-5) << what;
    EXPECT_LT(skin, 1e-5) << what;
  }
}

// Joint world positions and rotations of a glTF file at time t, by the tests' own spec reader.
Pose spec_pose(const tinygltf::Model& model, int joints, double t) {
  const std::vector<Eigen::Matrix4d> world = world_matrices(model, t);
  Pose p;
  for (int j = 0; j < joints; ++j) {
    p.positions.push_back(world[j].topRightCorner<3, 1>().cast<float>());
    p.world.emplace_back(Eigen::Quaterniond(world[j].topLeftCorner<3, 3>()).cast<float>());
  }
  return p;
}

TEST(BlenderConsumer, GeneratedGlbBvhAndCurvesLoadAndAgree) {
  // The whole CLI path: `dancenet generate` with the shipped model on a short synthetic song,
  // to .glb (both samplings) and .bvh, all imported in one Blender start.
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  const double duration = generate_dances(dir, {"dance.glb", "dance.bvh", "curves.glb --sampling curves"});
  const auto& s = motion::smpl_skeleton();
  std::vector<double> frames;
  for (double t = 0; t < duration; t += 0.5) frames.push_back(t);
  frames.push_back(duration);
  const tinygltf::Model linear = load_gltf(dir + "/dance.glb"), curves = load_gltf(dir + "/curves.glb");
  // The curves file at its common keys, then every frame (between keys: measured only).
  std::vector<double> keys = common_key_times(curves);
  ASSERT_GT(keys.size(), 5u);
  const size_t common = keys.size();
  for (int k = 0; k / 30.0 <= duration + 1e-9; ++k) keys.push_back(k / 30.0);
  const auto views = blender({{dir + "/dance.glb", frames, 13}, {dir + "/dance.bvh", frames}, {dir + "/curves.glb", keys, 13}}, dir);
  const BlenderView &glb = views[0], &bvh = views[1], &cur = views[2];
  // The linear file as the spec reads it; Blender's BVH of the same dance at the same frames.
  std::vector<Pose> want, want_curves;
  for (double t : frames) want.push_back(spec_pose(linear, s.joints(), t));
  for (double t : keys) want_curves.push_back(spec_pose(curves, s.joints(), t));
  const Eigen::Vector3f bind_root = make_body_mesh(s).bind_root;
  expect_armature(glb, s, rest_heads(s, bind_root), duration, "LINEAR");
  expect_armature(cur, s, rest_heads(s, bind_root), duration, "BEZIER");
  expect_armature(bvh, s, rest_heads(s, Eigen::Vector3f::Zero()), duration, "LINEAR");
  const double e_glb = position_error(glb, s, want, 0, frames.size()), e_bvh = position_error(bvh, s, want, 0, frames.size());
  const double e_curves = position_error(cur, s, want_curves, 0, common);
  const double skin = std::max(skin_error(glb, s, want, 0, frames.size()), skin_error(cur, s, want_curves, 0, common));
  std::printf("[blender] generated .glb %.2e m, .bvh %.2e m from the .glb's spec reading at frames; curves .glb %.2e m at its "
              "%zu common keys, %.2e m off its curves at frames; skinned vertices %.2e m\n",
              e_glb, e_bvh, e_curves, common, position_error(cur, s, want_curves, common, keys.size()), skin);
  EXPECT_LT(e_glb, 1e-5);
  EXPECT_LT(e_bvh, 1e-5);
  EXPECT_LT(e_curves, 1e-5);
  EXPECT_LT(skin, 1e-5);
}

}  // namespace
}  // namespace dancenet::exporter
