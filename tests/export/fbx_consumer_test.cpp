// Our FBX files read by real consumers: Blender's own FBX importer (io_scene_fbx, Debian's
// Blender 3.4.1, through tools/consumers/blender_sample.py, one Blender start for all files)
// and assimp (Debian's assimp-utils 5.2.5, `assimp export … -fassjson`). Both read keys, not
// tangents (Blender bakes the union of a node's key times and interpolates linearly between
// each curve's keys; assimp does the same), so `curves` files are compared at their keys;
// between keys only the tests' own reader (fbx_test.cpp) checks the cubic tangents.
// docs/export.md lists the tolerances and the figures.
#include "dancenet/export/body_mesh.hpp"
#include "dancenet/export/fbx.hpp"

#include "export/blender_util.hpp"
#include "export/consumer_util.hpp"
#include "export/fbx_eval.hpp"
#include "export/gltf_eval.hpp"

#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

namespace dancenet::exporter {
namespace {

using namespace testing;

// Times (s) at which every animation curve of the file has a key.
std::vector<double> common_keys(const FbxScene& scene) {
  std::map<double, size_t> count;
  for (const auto& [id, c] : scene.curves)
    for (double t : c.times) ++count[std::round(t * 1e9) / 1e9];
  std::vector<double> out;
  for (const auto& [t, n] : count)
    if (n == scene.curves.size()) out.push_back(t);
  return out;
}

// Joint world positions (m) of a glTF file at t, by the tests' own spec reader.
Pose gltf_pose(const tinygltf::Model& model, int joints, double t) {
  const std::vector<Eigen::Matrix4d> world = world_matrices(model, t);
  Pose p;
  for (int j = 0; j < joints; ++j) p.positions.push_back(world[j].topRightCorner<3, 1>().cast<float>());
  return p;
}

TEST(FbxBlenderConsumer, BothSamplingsAndGeneratedDancesPlayTheDance) {
  const auto& s = motion::smpl_skeleton();
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  const motion::Motion m = smooth_motion(61, 30, 21, 1.2f);
  write_fbx(dir + "/linear.fbx", m);
  const CurvesDance dance(8, 0.5, 62);
  write_fbx(dir + "/curves.fbx", dance.motion, dance.options);
  const double duration = generate_dances(dir, {"gen.fbx", "gen_curves.fbx --sampling curves", "gen_curves.glb --sampling curves"});

  std::vector<double> frames;
  std::vector<Pose> want_linear;
  for (int k = 0; k < m.frames(); ++k) frames.push_back(k / 30.0), want_linear.push_back(motion_pose(m, k / 30.0));
  // The curves file at its common keys (the beats), then at times between keys (measured).
  std::vector<double> keys = common_keys(read_fbx_scene(dir + "/curves.fbx"));
  ASSERT_EQ(keys.size(), 9u);
  const size_t common = keys.size();
  for (double t = 0.0123; t < 4.0; t += 0.0517) keys.push_back(t);
  std::vector<Pose> want_curves;
  for (double t : keys) want_curves.push_back(track_pose(s, dance.tracks, t));
  // The generated dances: against the same dance's curves .glb as the glTF spec reads it.
  const tinygltf::Model glb = load_gltf(dir + "/gen_curves.glb");
  std::vector<double> gen_frames;
  for (int k = 0; k / 30.0 <= duration + 1e-9; k += 3) gen_frames.push_back(k / 30.0);
  std::vector<double> gen_keys = common_keys(read_fbx_scene(dir + "/gen_curves.fbx"));
  ASSERT_GT(gen_keys.size(), 5u);
  std::vector<Pose> want_gen, want_gen_keys;
  for (double t : gen_frames) want_gen.push_back(gltf_pose(glb, s.joints(), t));
  for (double t : gen_keys) want_gen_keys.push_back(gltf_pose(glb, s.joints(), t));

  const auto views = blender({{dir + "/linear.fbx", frames, 9},
                              {dir + "/curves.fbx", keys, 9},
                              {dir + "/gen.fbx", gen_frames},
                              {dir + "/gen_curves.fbx", gen_keys}},
                             dir);
  const std::vector<Eigen::Vector3f> rest = rest_heads(s, make_body_mesh(s).bind_root);
  const double durations[] = {m.duration(), 4.0, duration, duration};
  for (size_t i = 0; i < views.size(); ++i) expect_armature(views[i], s, rest, durations[i], "LINEAR");
  const double linear = position_error(views[0], s, want_linear, 0, frames.size());
  const double linear_skin = skin_error(views[0], s, want_linear, 0, frames.size());
  const double at_keys = position_error(views[1], s, want_curves, 0, common);
  const double curves_skin = skin_error(views[1], s, want_curves, 0, common);
  const double between = position_error(views[1], s, want_curves, common, keys.size());
  const double gen = position_error(views[2], s, want_gen, 0, gen_frames.size());
  const double gen_at_keys = position_error(views[3], s, want_gen_keys, 0, gen_keys.size());
  std::printf("[blender fbx] %s: linear joints within %.2e m at all %zu frames (skin %.2e m); curves %.2e m at the %zu "
              "common keys (skin %.2e m), %.2e m off the curves between keys; generated: linear %.2e m at frames, curves "
              "%.2e m at %zu keys (vs the dance's curves .glb)\n",
              views[0].json["importer"].get<std::string>().c_str(), linear, frames.size(), linear_skin, at_keys, common,
              curves_skin, between, gen, gen_at_keys, gen_keys.size());
  EXPECT_LT(linear, 1e-4);
  EXPECT_LT(linear_skin, 1e-4);
  EXPECT_LT(at_keys, 1e-4);
  EXPECT_LT(curves_skin, 1e-4);
  EXPECT_LT(gen, 1e-4);
  EXPECT_LT(gen_at_keys, 1e-4);
}

// Node name → (parent name, local translation), over assimp's whole tree.
void collect(const nlohmann::json& node, const std::string& parent, std::map<std::string, std::pair<std::string, Eigen::Vector3d>>& out) {
  const auto& m = node["transformation"];  // row-major 4×4
  out[node["name"]] = {parent, {m[3].get<double>(), m[7].get<double>(), m[11].get<double>()}};
  if (node.contains("children"))
    for (const auto& c : node["children"]) collect(c, node["name"], out);
}

// assimp's skeleton, skin and animation of our file: the joints with their parents and rest
// offsets (cm), three meshes (one per material) with all our triangles, listing (at least)
// the joints whose vertices they have as bones with the inverse bind matrix (cm), one
// animation of J channels. Returns the channels by name.
std::map<std::string, const nlohmann::json*> expect_scene(const nlohmann::json& a, const motion::Skeleton& s,
                                                          const std::string& what) {
  std::map<std::string, std::pair<std::string, Eigen::Vector3d>> nodes;
  collect(a["rootnode"], "", nodes);
  const BodyMesh body = make_body_mesh(s);
  double rest_err = 0;
  for (int j = 0; j < s.joints(); ++j) {
    const auto it = nodes.find(s.names[j]);
    EXPECT_NE(it, nodes.end()) << what << ": no node " << s.names[j];
    if (it == nodes.end()) continue;
    if (j > 0) {
      EXPECT_EQ(it->second.first, s.names[s.parents[j]]) << what;
    }
    const Eigen::Vector3f rest = j == 0 ? body.bind_root : s.offsets[j];
    rest_err = std::max(rest_err, (it->second.second - rest.cast<double>() * 100).norm());
  }
  EXPECT_LT(rest_err, 1e-3) << what << ": rest offsets, cm";
  EXPECT_EQ(a["meshes"].size(), body.parts.size()) << what;
  size_t faces = 0, triangles = 0;
  double offset_err = 0;
  std::set<std::string> bones;
  for (const auto& part : body.parts) triangles += part.indices.size() / 3;
  for (const auto& mesh : a["meshes"]) {
    faces += mesh["faces"].size();
    for (const auto& bone : mesh["bones"]) {
      const int j = s.index(bone["name"]);
      EXPECT_GE(j, 0) << what << ": bone " << bone["name"];
      if (j < 0) continue;
      bones.insert(bone["name"]);
      Eigen::Matrix4d got, want = Eigen::Matrix4d::Identity();
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) got(r, c) = bone["offsetmatrix"][4 * r + c].get<double>();
      want.topRightCorner<3, 1>() = -body.bind_positions[j].cast<double>() * 100;
      offset_err = std::max(offset_err, (got - want).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_EQ(faces, triangles) << what;
  for (const auto& part : body.parts)  // every joint that carries vertices is a bone
    for (int j : std::set<int>(part.joints.begin(), part.joints.end())) EXPECT_TRUE(bones.count(s.names[j])) << what << ": " << s.names[j];
  EXPECT_LT(offset_err, 1e-3) << what << ": bone offset matrices, cm";
  EXPECT_EQ(a["animations"].size(), 1u) << what;
  std::map<std::string, const nlohmann::json*> channels;
  for (const auto& ch : a["animations"][0]["channels"]) channels[ch["name"]] = &ch;
  EXPECT_EQ(channels.size(), size_t(s.joints())) << what;
  return channels;
}

// Largest quaternion component difference (either sign) of a w, x, y, z key from `want`.
double rotation_error(const nlohmann::json& key, const Eigen::Quaternionf& want) {
  const Eigen::Vector4d got(key[1].get<double>(), key[2].get<double>(), key[3].get<double>(), key[0].get<double>());
  const Eigen::Vector4d w = want.cast<double>().normalized().coeffs();
  return std::min((got - w).cwiseAbs().maxCoeff(), (got + w).cwiseAbs().maxCoeff());
}

TEST(FbxAssimpConsumer, LinearKeysAreTheFramesAndCurvesKeysTheTracks) {
  const auto& s = motion::smpl_skeleton();
  const test::TempDir tmp;
  const motion::Motion m = smooth_motion(60, 30, 71, 1.2f);
  write_fbx(tmp.file("linear.fbx"), m);
  const nlohmann::json a = assimp(tmp.file("linear.fbx"));
  auto channels = expect_scene(a, s, "linear.fbx");
  const double tps = a["animations"][0]["tickspersecond"].get<double>();
  EXPECT_NEAR(a["animations"][0]["duration"].get<double>() / tps, m.duration(), 1e-4);
  double rot = 0, pos = 0;
  for (int j = 0; j < s.joints(); ++j) {
    if (!channels.count(s.names[j])) continue;
    const auto& ch = *channels[s.names[j]];
    ASSERT_EQ(ch["rotationkeys"].size(), size_t(m.frames())) << s.names[j];
    for (int k = 0; k < m.frames(); ++k) {
      EXPECT_NEAR(ch["rotationkeys"][k][0].get<double>() / tps, k / 30.0, 1e-5);
      rot = std::max(rot, rotation_error(ch["rotationkeys"][k][1], m.rotation(k, j)));
    }
    if (j) continue;
    ASSERT_EQ(ch["positionkeys"].size(), size_t(m.frames()));
    for (int k = 0; k < m.frames(); ++k) {
      const auto& p = ch["positionkeys"][k][1];
      pos = std::max(pos, (Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>()) / 100 -
                           m.root_positions[k].cast<double>()).norm());
    }
  }
  std::printf("[assimp fbx] linear: %d rotation keys per joint within %.2e of the frames, pelvis keys within %.2e m\n",
              m.frames(), rot, pos);
  EXPECT_LT(rot, 1e-5);
  EXPECT_LT(pos, 1e-5);

  // Curves: assimp keys each node at the union of its curves' key times; at the times that
  // are rotation keys the rotation is the key's, which must be the tracks' there.
  const CurvesDance dance(8, 0.5, 72);
  write_fbx(tmp.file("curves.fbx"), dance.motion, dance.options);
  const nlohmann::json c = assimp(tmp.file("curves.fbx"));
  channels = expect_scene(c, s, "curves.fbx");
  const double ctps = c["animations"][0]["tickspersecond"].get<double>();
  const FbxScene scene = read_fbx_scene(tmp.file("curves.fbx"));
  double key_err = 0;
  size_t keys = 0;
  for (int j = 0; j < s.joints(); ++j) {
    if (!channels.count(s.names[j])) continue;
    const FbxModel& model = *scene.model(s.names[j]);
    std::set<long long> rotation_keys, all;
    for (double t : model.r[0]->times) rotation_keys.insert(std::llround(t * 1e6)), all.insert(std::llround(t * 1e6));
    if (j == 0)
      for (double t : model.t[0]->times) all.insert(std::llround(t * 1e6));
    const auto& rk = (*channels[s.names[j]])["rotationkeys"];
    EXPECT_EQ(rk.size(), all.size()) << s.names[j];
    for (const auto& k : rk) {
      const double t = k[0].get<double>() / ctps;
      if (!rotation_keys.count(std::llround(t * 1e6))) continue;
      key_err = std::max(key_err, rotation_error(k[1], track_rotation(dance.tracks, j, t)));
      ++keys;
    }
  }
  std::printf("[assimp fbx] curves: %zu rotation keys within %.2e of the Hermite tracks\n", keys, key_err);
  EXPECT_GT(keys, size_t(s.joints()) * 9);
  EXPECT_LT(key_err, 1e-4);
}

}  // namespace
}  // namespace dancenet::exporter
