// map_bones: SMPL joint → character node, from a bone-map file, the VRM humanoid or names.
#include "dancenet/retarget/bone_map.hpp"

#include "dancenet/core/json_file.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <algorithm>
#include <stdexcept>

namespace dancenet::retarget {
namespace {

// VRM's human bone names in SMPL joint order (L_Hand: the middle finger's first bone, where
// SMPL's hand joint sits).
constexpr const char* kVrmBones[24] = {
    "hips",          "leftUpperLeg",  "rightUpperLeg", "spine",        "leftLowerLeg", "rightLowerLeg",
    "chest",         "leftFoot",      "rightFoot",     "upperChest",   "leftToes",     "rightToes",
    "neck",          "leftShoulder",  "rightShoulder", "head",         "leftUpperArm", "rightUpperArm",
    "leftLowerArm",  "rightLowerArm", "leftHand",      "rightHand",    "leftMiddleProximal", "rightMiddleProximal"};

bool is_joint(const Character& c, int node) { return std::find(c.joints.begin(), c.joints.end(), node) != c.joints.end(); }

// The humanoid of a VRM 1.0 (VRMC_vrm: humanBones {name: {node}}) or 0.x (VRM: humanBones
// [{bone, node}]) file; false when it has neither.
bool from_vrm(const Character& c, BoneMap& map) {
  const nlohmann::json& ext = c.document.value("extensions", nlohmann::json::object());
  if (!ext.is_object()) return false;
  std::vector<std::pair<std::string, int>> bones;
  if (ext.contains("VRMC_vrm")) {
    const auto& hb = ext["VRMC_vrm"].value("humanoid", nlohmann::json::object()).value("humanBones", nlohmann::json::object());
    if (!hb.is_object()) return false;
    for (const auto& [name, b] : hb.items())
      if (b.is_object() && b.contains("node") && b["node"].is_number_integer()) bones.emplace_back(name, b["node"].get<int>());
    map.source = "VRM 1.0 humanoid";
  } else if (ext.contains("VRM")) {
    const auto& hb = ext["VRM"].value("humanoid", nlohmann::json::object()).value("humanBones", nlohmann::json::array());
    if (!hb.is_array()) return false;
    for (const auto& b : hb)
      if (b.is_object() && b.contains("bone") && b["bone"].is_string() && b.contains("node") && b["node"].is_number_integer())
        bones.emplace_back(b["bone"].get<std::string>(), b["node"].get<int>());
    map.source = "VRM 0.x humanoid";
  } else {
    return false;
  }
  for (const auto& [name, node] : bones)
    for (int j = 0; j < 24; ++j)
      if (name == kVrmBones[j] && is_joint(c, node)) map.node[j] = node;
  return true;
}

void from_names(const Character& c, BoneMap& map) {
  motion::Skeleton s;
  for (int n : c.joints) {
    s.names.push_back(c.names[n]);
    s.parents.push_back(-1);
  }
  const std::vector<int> m = motion::smpl_joint_map(s);
  for (int j = 0; j < 24; ++j) map.node[j] = m[j] >= 0 ? c.joints[m[j]] : -1;
  map.source = "bone names";
}

int joint_of(const std::string& key) {
  const motion::Skeleton& smpl = motion::smpl_skeleton();
  for (int j = 0; j < 24; ++j)
    if (key == smpl.names[j] || key == kVrmBones[j]) return j;
  return -1;
}

void from_file(const Character& c, const std::string& file, BoneMap& map) {
  const nlohmann::json doc = core::read_json_file(file, "bone map");
  if (!doc.is_object()) throw std::runtime_error(file + ": a bone map is a JSON object {\"SMPL or VRM joint\": \"bone name\"}");
  for (const auto& [key, value] : doc.items()) {
    const int j = joint_of(key);
    if (j < 0) throw std::runtime_error(file + ": unknown joint '" + key + "' (use SMPL's names, e.g. L_Elbow, or VRM's, e.g. leftLowerArm)");
    if (value.is_null()) {
      map.node[j] = -1;
      continue;
    }
    if (!value.is_string()) throw std::runtime_error(file + ": the bone for '" + key + "' must be a name or null");
    const std::string bone = value.get<std::string>();
    const auto it = std::find_if(c.joints.begin(), c.joints.end(), [&](int n) { return c.names[n] == bone; });
    if (it == c.joints.end()) throw std::runtime_error(file + ": " + c.path + "'s skin has no bone named '" + bone + "' (for " + key + ")");
    map.node[j] = *it;
  }
  map.source += " and " + file;
}

}  // namespace

const char* vrm_bone_name(int smpl_joint) { return kVrmBones[smpl_joint]; }

BoneMap map_bones(const Character& c, const std::string& bone_map_file) {
  BoneMap map;
  map.node.fill(-1);
  if (!from_vrm(c, map)) from_names(c, map);
  if (!bone_map_file.empty()) from_file(c, bone_map_file, map);

  // One node plays one joint: a later joint that repeats a node is dropped.
  for (int j = 0; j < 24; ++j)
    for (int i = 0; i < j; ++i)
      if (map.node[j] >= 0 && map.node[j] == map.node[i]) map.node[j] = -1;

  const motion::Skeleton& smpl = motion::smpl_skeleton();
  std::vector<std::string> missing;
  for (int j : {0, 1, 2, 4, 5, 7, 8, 15, 16, 17, 18, 19, 20, 21})
    if (map.node[j] < 0) missing.push_back(smpl.names[j]);
  if (map.node[3] < 0 && map.node[6] < 0 && map.node[9] < 0) missing.insert(missing.begin() + 1, "Spine1 (or Spine2, Spine3)");
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    throw std::runtime_error(c.path + ": no bone found for " + list + " among its " + std::to_string(c.joints.size()) +
                             " skin joints (mapped by " + map.source + "); name them in a --bone-map FILE.json, e.g. {\"" +
                             missing.front().substr(0, missing.front().find(' ')) + "\": \"YourBoneName\"}");
  }
  // Parents before children along the body: a map that puts a knee above its hip is not a humanoid.
  for (int j = 1; j < 24; ++j) {
    if (map.node[j] < 0) continue;
    int p = smpl.parents[j];
    while (p >= 0 && map.node[p] < 0) p = smpl.parents[p];
    bool below = false;
    for (int a = c.parents[map.node[j]]; a >= 0 && !below; a = c.parents[a]) below = a == map.node[p];
    if (!below)
      throw std::runtime_error(c.path + ": bone '" + c.names[map.node[j]] + "' (" + smpl.names[j] + ") does not hang below '" +
                               c.names[map.node[p]] + "' (" + smpl.names[p] + "); fix the mapping with --bone-map FILE.json");
  }
  return map;
}

}  // namespace dancenet::retarget
