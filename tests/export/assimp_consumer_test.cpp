// Our files read by assimp (Debian's `assimp-utils` 5.2.5, the import library of many game
// engines and converters; tools/setup installs it). `assimp export FILE OUT.assjson -fassjson`
// dumps what its glTF 2.0 and BVH importers made of a file: the node tree, the meshes with
// their bones and offset (inverse bind) matrices, and the animation channels with their
// keys. These tests check that against the motion: hierarchy, rest offsets, bind matrices,
// duration, and every key. assimp keeps keys, not curves (a CUBICSPLINE key's tangents
// are dropped), so the checks are at the keys; docs/export.md says what that means.
#include "dancenet/export/body_mesh.hpp"
#include "dancenet/export/gltf.hpp"
#include "dancenet/motion/formats.hpp"

#include "export/consumer_util.hpp"
#include "export/gltf_eval.hpp"

#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <map>

namespace dancenet::exporter {
namespace {

using namespace testing;

// Node name → (parent name, local translation), over the whole tree.
struct NodeInfo {
  std::string parent;
  Eigen::Vector3d translation;
};
void collect(const nlohmann::json& node, const std::string& parent, std::map<std::string, NodeInfo>& out) {
  const auto& m = node["transformation"];  // row-major 4×4
  out[node["name"]] = {parent, {m[3].get<double>(), m[7].get<double>(), m[11].get<double>()}};
  if (node.contains("children"))
    for (const auto& c : node["children"]) collect(c, node["name"], out);
}

// The skeleton's joints appear with their parents and rest offsets (the root: `root_rest`),
// in assimp's units (`unit` per metre); returns the node table.
std::map<std::string, NodeInfo> expect_tree(const nlohmann::json& a, const motion::Skeleton& s, double unit,
                                            const Eigen::Vector3d& root_rest) {
  std::map<std::string, NodeInfo> nodes;
  collect(a["rootnode"], "", nodes);
  double rest_err = 0;
  for (int j = 0; j < s.joints(); ++j) {
    const auto it = nodes.find(s.names[j]);
    EXPECT_NE(it, nodes.end()) << s.names[j];
    if (it == nodes.end()) continue;
    if (j > 0) {
      EXPECT_EQ(it->second.parent, s.names[s.parents[j]]) << s.names[j];
    }
    const Eigen::Vector3d want = j == 0 ? root_rest : Eigen::Vector3d(s.offsets[j].cast<double>() * unit);
    rest_err = std::max(rest_err, (it->second.translation - want).norm() / unit);
  }
  EXPECT_LT(rest_err, 1e-5) << "rest offsets, m";
  return nodes;
}

// One animation whose channels are the skeleton's joints; its duration, every joint's
// rotation key and the root's position keys (assimp's units: `unit` per metre) are the
// `keys` times' values of `rotation(k, j)` and `root(k)`. Returns the largest differences
// (quaternion component, either sign; metres).
template <class Rotation, class Root>
std::pair<double, double> expect_keys(const nlohmann::json& a, const motion::Skeleton& s, const std::vector<double>& keys,
                                      double duration, double unit, Rotation rotation, Root root) {
  EXPECT_EQ(a["animations"].size(), 1u);
  const auto& anim = a["animations"][0];
  const double tps = anim["tickspersecond"].get<double>();
  EXPECT_NEAR(anim["duration"].get<double>() / tps, duration, 1e-5);
  EXPECT_EQ(anim["channels"].size(), size_t(s.joints()));
  double rot_err = 0, pos_err = 0;
  for (const auto& ch : anim["channels"]) {
    const int j = s.index(ch["name"]);
    EXPECT_GE(j, 0) << ch["name"];
    if (j < 0) continue;
    const auto& rk = ch["rotationkeys"];
    EXPECT_EQ(rk.size(), keys.size()) << s.names[j];
    for (size_t k = 0; k < std::min(rk.size(), keys.size()); ++k) {
      EXPECT_NEAR(rk[k][0].get<double>() / tps, keys[k], 1e-5) << s.names[j];
      const auto& q = rk[k][1];  // w, x, y, z
      const Eigen::Vector4d got(q[1].get<double>(), q[2].get<double>(), q[3].get<double>(), q[0].get<double>());
      const Eigen::Vector4d want = rotation(k, j).template cast<double>().normalized().coeffs();
      rot_err = std::max(rot_err, std::min((got - want).cwiseAbs().maxCoeff(), (got + want).cwiseAbs().maxCoeff()));
    }
    if (j != 0) continue;
    const auto& pk = ch["positionkeys"];
    EXPECT_EQ(pk.size(), keys.size());
    for (size_t k = 0; k < std::min(pk.size(), keys.size()); ++k) {
      const auto& p = pk[k][1];
      const Eigen::Vector3d got(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
      pos_err = std::max(pos_err, (got / unit - root(k).template cast<double>()).norm());
    }
  }
  return {rot_err, pos_err};
}

// The skinned meshes: one per body side, all our vertices and triangles, every skin joint
// a bone whose offset matrix is our inverse bind matrix (minus the joint's bind position).
void expect_meshes(const nlohmann::json& a, const motion::Skeleton& s, const std::string& what) {
  const BodyMesh body = make_body_mesh(s);
  ASSERT_EQ(a["meshes"].size(), body.parts.size()) << what;
  double offset_err = 0;
  for (size_t p = 0; p < body.parts.size(); ++p) {
    const auto& mesh = a["meshes"][p];
    EXPECT_EQ(mesh["vertices"].size(), 3 * body.parts[p].positions.size()) << what;
    EXPECT_EQ(mesh["faces"].size(), body.parts[p].indices.size() / 3) << what;
    EXPECT_EQ(mesh["bones"].size(), size_t(s.joints())) << what;
    for (const auto& bone : mesh["bones"]) {
      const int j = s.index(bone["name"]);
      ASSERT_GE(j, 0) << what << ": bone " << bone["name"];
      Eigen::Matrix4d m;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m(r, c) = bone["offsetmatrix"][4 * r + c].get<double>();
      Eigen::Matrix4d want = Eigen::Matrix4d::Identity();
      want.topRightCorner<3, 1>() = -body.bind_positions[j].cast<double>();
      offset_err = std::max(offset_err, (m - want).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(offset_err, 1e-5) << what << ": bone offset matrices";
}

TEST(AssimpConsumer, LinearGltfAndBvhKeysAreTheMotion) {
  const motion::Motion m = smooth_motion(60, 30, 71, 1.2f);
  const auto& s = m.skeleton;
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  std::vector<double> frames;
  for (int k = 0; k < m.frames(); ++k) frames.push_back(k / double(m.fps));
  auto rotation = [&](size_t k, int j) { return m.rotation(int(k), j); };
  auto root = [&](size_t k) { return m.root_positions[k]; };
  const Eigen::Vector3d bind_root = make_body_mesh(s).bind_root.cast<double>();
  for (const std::string name : {"dance.glb", "dance.gltf"}) {
    write_gltf(dir + "/" + name, m);
    const nlohmann::json a = assimp(dir + "/" + name);
    expect_tree(a, s, 1.0, bind_root);
    expect_meshes(a, s, name);
    const auto [rot, pos] = expect_keys(a, s, frames, m.duration(), 1.0, rotation, root);
    std::printf("[assimp] %s: rotation keys within %.2e, pelvis keys within %.2e m\n", name.c_str(), rot, pos);
    EXPECT_LT(rot, 1e-5) << name;
    EXPECT_LT(pos, 1e-5) << name;
  }

  // BVH: cm, one tick per frame, End Sites as extra leaf nodes (EndSite_<joint>).
  motion::write_bvh(dir + "/dance.bvh", m);
  const nlohmann::json a = assimp(dir + "/dance.bvh");
  const auto nodes = expect_tree(a, s, 100.0, Eigen::Vector3d::Zero());
  for (const auto& [name, info] : nodes)
    if (s.index(name) < 0 && name != "ROOT") {
      EXPECT_EQ(name, "EndSite_" + info.parent);
    }
  const auto [rot, pos] = expect_keys(a, s, frames, m.duration(), 100.0, rotation, root);
  std::printf("[assimp] dance.bvh: rotation keys within %.2e, pelvis keys within %.2e m\n", rot, pos);
  EXPECT_LT(rot, 1e-5);
  EXPECT_LT(pos, 1e-5);
}

TEST(AssimpConsumer, CurvesGlbKeepsTheKeys) {
  // CUBICSPLINE: assimp keeps each key's time and value (the tracks' value there, rotations
  // normalised) and drops its tangents. Channels have their own key times (knots, and
  // rotation segments split for the 1e-5 normalisation bound), so assimp's keys are
  // compared one by one with the file's own (the tests' reader). assjson prints 6
  // significant digits: key times in ms to ~5e-6 s.
  const auto& s = motion::smpl_skeleton();
  const CurvesDance dance(8, 0.5, 72);
  const auto& m = dance.motion;
  const GltfOptions& opt = dance.options;
  const test::TempDir tmp;
  const std::string path = tmp.file("dance.glb");
  write_gltf(path, m, opt);
  const nlohmann::json a = assimp(path);
  expect_tree(a, s, 1.0, make_body_mesh(s).bind_root.cast<double>());
  expect_meshes(a, s, "curves dance.glb");
  const auto& anim = a["animations"][0];
  const double tps = anim["tickspersecond"].get<double>();
  EXPECT_NEAR(anim["duration"].get<double>() / tps, 4.0, 1e-5);
  EXPECT_EQ(anim["channels"].size(), size_t(s.joints()));
  std::map<std::string, const nlohmann::json*> channel;
  for (const auto& ch : anim["channels"]) channel[ch["name"]] = &ch;
  const tinygltf::Model file = load_gltf(path);
  double time_err = 0, value_err = 0;
  size_t keys = 0;
  for (const auto& ch : file.animations[0].channels) {
    const std::string& node = file.nodes[ch.target_node].name;
    ASSERT_TRUE(channel.count(node)) << node;
    const bool rotation = ch.target_path == "rotation";
    const auto& got = (*channel[node])[rotation ? "rotationkeys" : "positionkeys"];
    const auto& sampler = file.animations[0].samplers[ch.sampler];
    const std::vector<float> in = floats(file, sampler.input), out = floats(file, sampler.output);
    const int n = rotation ? 4 : 3;
    ASSERT_EQ(got.size(), in.size()) << node << " " << ch.target_path;
    for (size_t k = 0; k < in.size(); ++k) {
      time_err = std::max(time_err, std::abs(got[k][0].get<double>() / tps - in[k]));
      for (int c = 0; c < n; ++c) {
        // assimp's quaternions are w, x, y, z; glTF's x, y, z, w. The middle element of a
        // CUBICSPLINE key (in-tangent, value, out-tangent) is its value.
        const double want = out[(3 * k + 1) * n + c];
        value_err = std::max(value_err, std::abs(got[k][1][rotation ? (c + 1) % 4 : c].get<double>() - want));
      }
      ++keys;
    }
  }
  std::printf("[assimp] curves dance.glb: %zu keys, times within %.2e s, values within %.2e\n", keys, time_err, value_err);
  EXPECT_LT(time_err, 1e-5);
  EXPECT_LT(value_err, 1e-5);
}

}  // namespace
}  // namespace dancenet::exporter
