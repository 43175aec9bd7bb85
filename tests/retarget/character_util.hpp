// What the retargeting tests share: characters made here (exporter::write_gltf's skinned body
// on a renamed, re-posed SMPL skeleton, optionally wrapped as a VRM), GLB chunk surgery, the
// tests' own reading of a written character (export/gltf_eval.hpp, from the glTF spec), and
// the checks the issue asks of every consumer: each mapped bone points within 5° of SMPL's,
// hands and head follow SMPL's scaled by limb length within 5 % of it, planted feet stay put.
#pragma once

#include "dancenet/export/gltf.hpp"
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/skeleton.hpp"

#include "export/gltf_eval.hpp"

#include "common/command.hpp"
#include "common/files.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace dancenet::retarget::testing {

// The JSON and BIN chunks of a GLB file's bytes, and back.
struct Glb {
  nlohmann::json json;
  std::string bin;
};
inline Glb split_glb(const std::string& bytes) {
  uint32_t json_len, bin_len;
  std::memcpy(&json_len, bytes.data() + 12, 4);
  Glb g;
  g.json = nlohmann::json::parse(bytes.substr(20, json_len));
  const size_t at = 20 + json_len;
  std::memcpy(&bin_len, bytes.data() + at, 4);
  g.bin = bytes.substr(at + 8, bin_len);
  return g;
}
inline std::string join_glb(const Glb& g) {
  std::string text = g.json.dump(), bin = g.bin;
  while (text.size() % 4) text.push_back(' ');
  while (bin.size() % 4) bin.push_back('\0');
  auto u32 = [](std::string& s, uint32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); };
  std::string out = "glTF";
  u32(out, 2);
  u32(out, uint32_t(28 + text.size() + bin.size()));
  u32(out, uint32_t(text.size()));
  u32(out, 0x4E4F534Au);
  out += text;
  u32(out, uint32_t(bin.size()));
  u32(out, 0x004E4942u);
  return out + bin;
}

// How a test character differs from SMPL.
struct CharacterSpec {
  std::map<std::string, std::string> names;  // SMPL joint → bone name; a joint not listed keeps SMPL's
  std::vector<std::string> dropped;          // SMPL joints the rig lacks (their children hang on)
  float arm_down_deg = 0;                    // A-pose: arms turned down about the front axis
  float size = 1;                            // uniform proportion
  float hip_width = 1;                       // factor on the hips' sideways offsets from the pelvis
  int vrm = 0;                               // 0: plain glTF; 1: VRM 1.0 humanoid (VRMC_vrm); 10: VRM 0.x
};

// Writes the character as .glb (or .vrm when spec.vrm): SMPL's rest offsets re-posed and
// scaled, the capsule body skinned to it, and an "idle" animation of two rest frames that
// retargeting must leave alone. Returns the path.
inline std::string write_test_character(const std::string& path, const CharacterSpec& spec) {
  const motion::Skeleton& smpl = motion::smpl_skeleton();
  std::vector<Eigen::Vector3f> pos(24);
  for (int j = 0; j < 24; ++j) {
    Eigen::Vector3f offset = spec.size * smpl.offsets[j];
    if (j == 1 || j == 2) offset.x() *= spec.hip_width;
    pos[j] = (j ? pos[smpl.parents[j]] : Eigen::Vector3f::Zero()) + offset;
  }
  for (const char* side : {"L_", "R_"}) {
    const float sign = side[0] == 'L' ? 1.0f : -1.0f;
    const Eigen::Vector3f pivot = pos[smpl.index(std::string(side) + "Shoulder")];
    const Eigen::AngleAxisf down(-sign * spec.arm_down_deg * float(M_PI) / 180, Eigen::Vector3f::UnitZ());
    for (const char* j : {"Elbow", "Wrist", "Hand"}) {
      Eigen::Vector3f& p = pos[smpl.index(std::string(side) + j)];
      p = pivot + down * (p - pivot);
    }
  }
  motion::Skeleton s;
  std::vector<int> kept(24, -1);
  for (int j = 0; j < 24; ++j) {
    if (std::find(spec.dropped.begin(), spec.dropped.end(), smpl.names[j]) != spec.dropped.end()) continue;
    int p = j ? smpl.parents[j] : -1;
    while (p >= 0 && kept[p] < 0) p = smpl.parents[p];
    kept[j] = s.joints();
    const auto it = spec.names.find(smpl.names[j]);
    s.names.push_back(it == spec.names.end() ? smpl.names[j] : it->second);
    s.parents.push_back(p < 0 ? -1 : kept[p]);
    s.offsets.push_back(p < 0 ? Eigen::Vector3f(spec.size * smpl.offsets[0]) : Eigen::Vector3f(pos[j] - pos[p]));
  }
  motion::Motion idle;
  idle.skeleton = s;
  idle.root_positions = {Eigen::Vector3f(0, 0.9f * spec.size, 0), Eigen::Vector3f(0, 0.9f * spec.size, 0)};
  idle.local_rotations.assign(2 * s.joints(), Eigen::Quaternionf::Identity());
  const std::string glb = path.substr(0, path.rfind('.')) + ".tmp.glb";
  exporter::write_gltf(glb, idle);
  Glb g = split_glb(test::read_bytes(glb));
  std::remove(glb.c_str());
  g.json["animations"][0]["name"] = "idle";
  if (spec.vrm) {
    nlohmann::json bones = spec.vrm == 1 ? nlohmann::json::object() : nlohmann::json::array();
    static const char* vrm_names[24] = {
        "hips", "leftUpperLeg", "rightUpperLeg", "spine", "leftLowerLeg", "rightLowerLeg", "chest", "leftFoot",
        "rightFoot", "upperChest", "leftToes", "rightToes", "neck", "leftShoulder", "rightShoulder", "head",
        "leftUpperArm", "rightUpperArm", "leftLowerArm", "rightLowerArm", "leftHand", "rightHand",
        "leftMiddleProximal", "rightMiddleProximal"};
    for (int j = 0; j < 24; ++j) {
      if (kept[j] < 0) continue;
      if (spec.vrm == 1)
        bones[vrm_names[j]] = {{"node", kept[j]}};
      else
        bones.push_back({{"bone", vrm_names[j]}, {"node", kept[j]}});
    }
    const char* ext = spec.vrm == 1 ? "VRMC_vrm" : "VRM";
    nlohmann::json vrm = {{"humanoid", {{"humanBones", bones}}}};
    if (spec.vrm == 1)
      vrm["specVersion"] = "1.0", vrm["meta"] = {{"name", "test"}, {"authors", {"dancenet tests"}}, {"licenseUrl", "https://vrm.dev/licenses/1.0/"}};
    g.json["extensions"][ext] = vrm;
    g.json["extensionsUsed"] = {ext};
  }
  test::write_bytes(path, join_glb(g));
  return path;
}

// A character's node world positions over time, by node name, from any reader.
struct CharacterView {
  std::vector<std::string> names;
  std::vector<std::vector<Eigen::Vector3d>> positions;  // per time, per name
  int index(const std::string& n) const {
    const auto it = std::find(names.begin(), names.end(), n);
    return it == names.end() ? -1 : int(it - names.begin());
  }
};

// Our own reading (gltf_eval.hpp) of animation `animation` of a written file at `times`.
inline CharacterView read_view(const std::string& path, int animation, const std::vector<double>& times) {
  tinygltf::Model m;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  const bool binary = test::read_bytes(path).compare(0, 4, "glTF") == 0;
  if (!(binary ? loader.LoadBinaryFromFile(&m, &err, &warn, path) : loader.LoadASCIIFromFile(&m, &err, &warn, path)))
    throw std::runtime_error("test could not load " + path + ": " + err);
  std::swap(m.animations[0], m.animations.at(animation));  // world_matrices plays animation 0
  CharacterView v;
  for (const auto& n : m.nodes) v.names.push_back(n.name);
  for (double t : times) {
    const auto world = exporter::testing::world_matrices(m, t);
    std::vector<Eigen::Vector3d> p;
    for (const auto& w : world) p.push_back(w.block<3, 1>(0, 3));
    v.positions.push_back(p);
  }
  return v;
}

// The SMPL dance's joint positions at frames `frames`.
inline std::vector<std::vector<Eigen::Vector3d>> smpl_positions(const motion::Motion& m, const std::vector<int>& frames) {
  const motion::WorldPose w = motion::forward_kinematics(m);
  std::vector<std::vector<Eigen::Vector3d>> out;
  for (int k : frames) {
    std::vector<Eigen::Vector3d> p;
    for (int j = 0; j < 24; ++j) p.push_back(w.positions[size_t(k) * 24 + j].cast<double>());
    out.push_back(p);
  }
  return out;
}

// What the checks found, for the test's assertions and messages.
struct Follow {
  double worst_angle_deg = 0;    // bone directions vs SMPL's, legs apart
  std::string worst_bone;
  double worst_leg_deg = 0;      // the thighs' and shins' directions (the leg IK bends them)
  std::string worst_leg;
  double worst_hand_head = 0;    // hand and head position error over the limb's length
  std::string worst_limb;
  double worst_plant_m = 0;      // the most a planted character ankle moved within one plant
  int plants = 0;                // SMPL foot plants checked
};

// Compares a character view (times = frames[k] / fps) with the SMPL dance. `bone` maps SMPL
// joint names to the character's bone names (joints the rig lacks are absent).
inline Follow check_follows(const CharacterView& v, const motion::Motion& dance, const std::vector<int>& frames,
                            const std::map<std::string, std::string>& bone) {
  const motion::Skeleton& smpl = motion::smpl_skeleton();
  const auto sp = smpl_positions(dance, frames);
  for (const auto& [joint, name] : bone)
    if (v.index(name) < 0) ADD_FAILURE() << "the view has no bone '" << name << "' (" << joint << ")";
  auto node = [&](const std::string& j) {
    const auto it = bone.find(j);
    return it == bone.end() ? -1 : v.index(it->second);
  };
  // SMPL's chain: the next joint along each bone that the rig has.
  auto next = [&](int j) {
    for (int d = j;;) {
      int c = -1;
      if (d == 0) c = 3;
      else if (d == 9) c = 12;
      else
        for (int k = d + 1; k < 24 && c < 0; ++k)
          if (smpl.parents[k] == d) c = k;
      if (c < 0) return -1;
      if (node(smpl.names[c]) >= 0) return c;
      d = c;
    }
  };
  Follow f;
  for (size_t i = 0; i < frames.size(); ++i) {
    const auto& cp = v.positions[i];
    for (int j = 0; j < 24; ++j) {
      const int d = next(j), a = node(smpl.names[j]);
      if (d < 0 || a < 0) continue;
      const Eigen::Vector3d mine = cp[node(smpl.names[d])] - cp[a], theirs = sp[i][d] - sp[i][j];
      const double deg = std::acos(std::clamp(mine.normalized().dot(theirs.normalized()), -1.0, 1.0)) * 180 / M_PI;
      const bool leg = j == 1 || j == 2 || j == 4 || j == 5;
      double& worst = leg ? f.worst_leg_deg : f.worst_angle_deg;
      if (deg > worst) worst = deg, (leg ? f.worst_leg : f.worst_bone) = smpl.names[j] + " at frame " + std::to_string(frames[i]);
    }
    // Hands from the shoulders, scaled by arm length; the head from the pelvis, by the spine's.
    auto limb = [&](const std::vector<int>& chain) {
      double mine = 0, theirs = 0;
      for (size_t k = 1; k < chain.size(); ++k) {
        mine += (cp[node(smpl.names[chain[k]])] - cp[node(smpl.names[chain[k - 1]])]).norm();
        theirs += (sp[i][chain[k]] - sp[i][chain[k - 1]]).norm();
      }
      const Eigen::Vector3d want = mine / theirs * (sp[i][chain.back()] - sp[i][chain.front()]);
      const Eigen::Vector3d got = cp[node(smpl.names[chain.back()])] - cp[node(smpl.names[chain.front()])];
      const double err = (got - want).norm() / mine;
      if (err > f.worst_hand_head) f.worst_hand_head = err, f.worst_limb = smpl.names[chain.back()] + " at frame " + std::to_string(frames[i]);
    };
    limb({16, 18, 20});
    limb({17, 19, 21});
    std::vector<int> spine = {0};
    for (int j : {3, 6, 9, 12, 15})
      if (node(smpl.names[j]) >= 0) spine.push_back(j);
    limb(spine);
  }
  // Plants: runs of ≥ 5 sampled frames where SMPL's ankle stays within 2 mm of where it landed.
  for (int ankle : {7, 8}) {
    const int a = node(smpl.names[ankle]);
    for (size_t i0 = 0; i0 < frames.size();) {
      size_t i1 = i0;
      while (i1 + 1 < frames.size() && frames[i1 + 1] == frames[i1] + 1 && (sp[i1 + 1][ankle] - sp[i0][ankle]).norm() < 0.002 &&
             sp[i1 + 1][ankle].y() < 0.15)
        ++i1;
      if (i1 - i0 >= 4) {
        ++f.plants;
        for (size_t i = i0; i <= i1; ++i) f.worst_plant_m = std::max(f.worst_plant_m, (v.positions[i][a] - v.positions[i0][a]).norm());
      }
      i0 = i1 + 1;
    }
  }
  return f;
}

// The character's bone names for each SMPL joint under a CharacterSpec.
inline std::map<std::string, std::string> bones_of(const CharacterSpec& spec) {
  std::map<std::string, std::string> b;
  for (const auto& n : motion::smpl_skeleton().names) {
    if (std::find(spec.dropped.begin(), spec.dropped.end(), n) != spec.dropped.end()) continue;
    const auto it = spec.names.find(n);
    b[n] = it == spec.names.end() ? n : it->second;
  }
  return b;
}

}  // namespace dancenet::retarget::testing
