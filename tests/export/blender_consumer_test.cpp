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

// What Blender made of one file (one entry of blender_sample.py's JSON).
struct BlenderView {
  nlohmann::json json;
  std::vector<std::string> names;
  std::vector<int> parents;
  int bone(const std::string& name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    return it == names.end() ? -1 : int(it - names.begin());
  }
  Eigen::Vector3d rest(int b) const { return vec(json["bones"][b]["rest"]); }
  Eigen::Vector3d position(int i, int b) const { return vec(json["positions"][i][b]); }
  static Eigen::Vector3d vec(const nlohmann::json& v) {
    return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
  }
};

struct BlenderJob {
  std::string path;
  std::vector<double> times;
  int skin_stride = 0;
};

// Imports and samples every job's file in one Blender process; results in job order.
std::vector<BlenderView> blender(const std::vector<BlenderJob>& jobs, const std::string& dir) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& j : jobs) list.push_back({{"file", j.path}, {"times", j.times}, {"skin_stride", j.skin_stride}});
  const std::string in = dir + "/blender_jobs.json", out = dir + "/blender_out.json";
  std::ofstream(in) << list.dump();
  // --python-exit-code: an uncaught Python error would otherwise still exit 0.
  run_consumer("blender -b --factory-startup --python-exit-code 3 --python '" DANCENET_SOURCE_DIR
               "/tools/consumers/blender_sample.py' -- '" + in + "' '" + out + "'",
               "blender_sample.py");
  std::ifstream f(out);
  const nlohmann::json results = nlohmann::json::parse(f);
  std::vector<BlenderView> views;
  for (const auto& r : results) {
    BlenderView v;
    v.json = r;
    for (const auto& b : r["bones"]) {
      v.names.push_back(b["name"]);
      v.parents.push_back(b["parent"]);
    }
    views.push_back(std::move(v));
  }
  EXPECT_EQ(views.size(), jobs.size());
  return views;
}

std::string file_name(const std::string& path) { return path.substr(path.rfind('/') + 1); }

// The armature has exactly the skeleton's joints with its parents, rest heads at `rest`
// (world, m), keys over [0, duration] and the `interpolation` asked.
void expect_armature(const BlenderView& v, const motion::Skeleton& s, const std::vector<Eigen::Vector3f>& rest,
                     double duration, const std::string& interpolation) {
  const std::string what = file_name(v.json["file"]);
  EXPECT_EQ(int(v.names.size()), s.joints()) << what;
  double rest_err = 0;
  std::string worst;
  for (int j = 0; j < s.joints(); ++j) {
    const int b = v.bone(s.names[j]);
    ASSERT_GE(b, 0) << what << ": no bone " << s.names[j];
    const int p = v.parents[b];
    EXPECT_EQ(p < 0 ? std::string("-") : v.names[p], s.parents[j] < 0 ? std::string("-") : s.names[s.parents[j]])
        << what << ": " << s.names[j];
    if (const double e = (v.rest(b) - rest[j].cast<double>()).norm(); e > rest_err) rest_err = e, worst = s.names[j];
  }
  EXPECT_LT(rest_err, 1e-5) << what << ": rest head of " << worst;
  EXPECT_NEAR(v.json["keys"][0].get<double>(), 0, 1e-5) << what;
  EXPECT_NEAR(v.json["keys"][1].get<double>(), duration, 1e-5) << what;
  EXPECT_EQ(v.json["interpolation"], nlohmann::json::array({interpolation})) << what;
}

// Largest distance between Blender's joint world positions and `poses`, over the times
// [first, last) and all joints (matched by name).
double position_error(const BlenderView& v, const motion::Skeleton& s, const std::vector<Pose>& poses, size_t first,
                      size_t last) {
  double e = 0;
  for (int j = 0; j < s.joints(); ++j) {
    const int b = v.bone(s.names[j]);
    if (b < 0) return INFINITY;  // expect_armature reports which
    for (size_t i = first; i < last; ++i)
      e = std::max(e, (v.position(int(i), b) - poses[i].positions[j].cast<double>()).norm());
  }
  return e;
}

// Blender's skinned mesh against our rigid skin, at the times [first, last): every sampled
// vertex's rest position must be one of our body's bind-pose vertices, bound to the same
// joint (Blender's strongest vertex group); its deformed position must be where that joint
// carries it. Returns the largest deformed-position error, m.
double skin_error(const BlenderView& v, const motion::Skeleton& s, const std::vector<Pose>& poses, size_t first,
                  size_t last) {
  const std::string what = file_name(v.json["file"]);
  const BodyMesh body = make_body_mesh(s);
  size_t vertices = 0;
  for (const auto& part : body.parts) vertices += part.positions.size();
  EXPECT_EQ(v.json["skin"].size(), 1u) << what;
  double err = 0;
  int checked = 0;
  for (const auto& mesh : v.json["skin"]) {
    EXPECT_EQ(mesh["vertices"].get<size_t>(), vertices) << what;
    for (size_t k = 0; k < mesh["bind"].size(); ++k) {
      const int j = s.index(mesh["joint"][k]);
      if (j < 0) {
        ADD_FAILURE() << what << ": vertex group " << mesh["joint"][k] << " is no joint";
        continue;
      }
      const Eigen::Vector3f at = BlenderView::vec(mesh["bind"][k]).cast<float>();
      float nearest = 1e9f;
      Eigen::Vector3f bind;
      for (const auto& part : body.parts)
        for (size_t i = 0; i < part.positions.size(); ++i)
          if (part.joints[i] == j && (part.positions[i] - at).norm() < nearest) {
            nearest = (part.positions[i] - at).norm();
            bind = part.positions[i];
          }
      EXPECT_LT(nearest, 1e-6f) << what << ": vertex " << k << " is not one of ours bound to " << s.names[j];
      for (size_t i = first; i < last; ++i) {
        const Eigen::Vector3f want = skinned(poses[i], body, j, bind);
        err = std::max(err, (BlenderView::vec(mesh["positions"][i][k]) - want.cast<double>()).norm());
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100) << what;
  return err;
}

// The SMPL rest pose the way a file stands it: glTF at the body's bind pose (feet on the
// floor), BVH with its root at the origin.
std::vector<Eigen::Vector3f> rest_heads(const motion::Skeleton& s, const Eigen::Vector3f& root) {
  return pose_of(s, root, std::vector<Eigen::Quaternionf>(s.joints(), Eigen::Quaternionf::Identity())).positions;
}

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
