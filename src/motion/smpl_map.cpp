// Mapping a foreign skeleton's joint names onto the 24 SMPL joints.
//
// A name is reduced to (side, stem): lower case, without rig prefixes ("cc_base_",
// "mixamorig:", "m_avg_", VRoid's "j_bip_", Rigify's "def-"/"org-"/"mch-"), with the side
// taken from a "l"/"r"/"left"/"right" prefix or a "_l"/"_r"/".l"/".r" suffix. Each SMPL joint
// lists the stems rigs use for it, most specific first. Rigify numbers its spine from the
// hips ("spine" is the pelvis, "spine.001" the lower back ... "spine.006" the head), which
// is renamed to the common stems before matching.
#include "dancenet/motion/formats.hpp"
#include "dancenet/core/text.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

namespace dancenet::motion {
namespace {

struct Key {
  char side = 0;  // 'l', 'r' or 0
  std::string stem;
  int rank = 0;   // 1 for Rigify's helper bones (org-, mch-): a def- or plain bone of the same key wins
};

bool starts(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }
bool ends(const std::string& s, const std::string& p) { return s.size() >= p.size() && s.compare(s.size() - p.size(), p.size(), p) == 0; }

Key key_of(const std::string& name) {
  std::string n = core::to_lower(name);
  Key k;
  for (const char* pre : {"org-", "mch-"})
    if (starts(n, pre)) n = n.substr(4), k.rank = 1;
  for (const char* pre : {"cc_base_", "mixamorig:", "mixamorig_", "m_avg_", "bip01_", "bip01 ", "def-", "j_bip_c_"})
    if (starts(n, pre)) n = n.substr(std::string(pre).size());
  if (starts(n, "j_bip_l_") || starts(n, "j_bip_r_")) n = n.substr(6);  // VRoid: J_Bip_L_UpperArm
  if (starts(n, "left")) {
    k.side = 'l', n = n.substr(4);
  } else if (starts(n, "right")) {
    k.side = 'r', n = n.substr(5);
  } else if (starts(n, "l_") || starts(n, "r_")) {
    k.side = n[0], n = n.substr(2);
  } else if (ends(n, "_l") || ends(n, "_r") || ends(n, ".l") || ends(n, ".r")) {
    k.side = n.back(), n = n.substr(0, n.size() - 2);
  } else if (name.size() > 1 && (name[0] == 'l' || name[0] == 'r') && std::isupper(static_cast<unsigned char>(name[1]))) {
    k.side = name[0], n = n.substr(1);  // Poser/DAZ: lShldr, rThigh
  }
  for (char c : n)
    if (c != '_' && c != ' ') k.stem.push_back(c);
  return k;
}

// Rigify's spine numbering → the common stems, applied when a skeleton has "spine.001".
const char* rigify_stem(const std::string& stem) {
  static const std::pair<const char*, const char*> table[] = {
      {"spine", "pelvis"}, {"spine.001", "spine"}, {"spine.002", "spine1"}, {"spine.003", "spine2"},
      {"spine.004", "neck"}, {"spine.006", "head"}};
  for (const auto& [from, to] : table)
    if (stem == from) return to;
  return nullptr;
}

struct Role {
  const char* smpl;
  char side;
  std::vector<const char*> stems;
};

const std::vector<Role>& roles() {
  static const std::vector<Role> r = {
      {"Pelvis", 0, {"pelvis", "hips", "hip"}},
      {"L_Hip", 'l', {"hip", "thigh", "upleg", "upperleg"}},
      {"R_Hip", 'r', {"hip", "thigh", "upleg", "upperleg"}},
      {"Spine1", 0, {"abdomen", "waist", "spine", "spine1", "spine01"}},
      {"L_Knee", 'l', {"knee", "shin", "calf", "leg", "lowerleg"}},
      {"R_Knee", 'r', {"knee", "shin", "calf", "leg", "lowerleg"}},
      {"Spine2", 0, {"chest", "spine01", "spine1", "spine2", "spine02"}},
      {"L_Ankle", 'l', {"ankle", "foot"}},
      {"R_Ankle", 'r', {"ankle", "foot"}},
      {"Spine3", 0, {"spine02", "spine2", "spine3", "chest2", "upperchest", "spine03"}},
      {"L_Foot", 'l', {"foot", "toebase", "toes", "toe", "ball"}},
      {"R_Foot", 'r', {"foot", "toebase", "toes", "toe", "ball"}},
      {"Neck", 0, {"neck", "necktwist01", "neck01"}},
      {"L_Collar", 'l', {"collar", "clavicle", "shoulder"}},
      {"R_Collar", 'r', {"collar", "clavicle", "shoulder"}},
      {"Head", 0, {"head"}},
      {"L_Shoulder", 'l', {"shoulder", "shldr", "upperarm", "arm"}},
      {"R_Shoulder", 'r', {"shoulder", "shldr", "upperarm", "arm"}},
      {"L_Elbow", 'l', {"elbow", "forearm", "lowerarm"}},
      {"R_Elbow", 'r', {"elbow", "forearm", "lowerarm"}},
      {"L_Wrist", 'l', {"wrist", "hand"}},
      {"R_Wrist", 'r', {"wrist", "hand"}},
      {"L_Hand", 'l', {"hand", "mid1", "middle1", "handmiddle1"}},
      {"R_Hand", 'r', {"hand", "mid1", "middle1", "handmiddle1"}},
  };
  return r;
}

}  // namespace

std::vector<int> smpl_joint_map(const Skeleton& s) {
  std::vector<int> map(24, -1);
  // SMPL's own names first: a skeleton that has them maps one to one.
  const Skeleton& smpl = smpl_skeleton();
  bool all = true;
  for (int i = 0; i < 24; ++i) all = all && (map[i] = s.index(smpl.names[i])) >= 0;
  if (all) return map;
  std::vector<Key> keys;
  for (const auto& n : s.names) keys.push_back(key_of(n));
  if (std::any_of(keys.begin(), keys.end(), [](const Key& k) { return k.stem == "spine.001"; }))
    for (Key& k : keys)
      if (const char* common = rigify_stem(k.stem)) k.stem = common;
  std::vector<bool> used(s.joints(), false);
  for (int i = 0; i < 24; ++i) {
    map[i] = -1;
    const Role& role = roles()[i];
    // Stems that SMPL uses for a different role ("hip" is L_Hip's side-bearing stem but the
    // pelvis's sideless one; "foot"/"hand" likewise) are told apart by the side.
    for (const char* stem : role.stems) {
      for (int rank = 0; rank < 2 && map[i] < 0; ++rank)
        for (int j = 0; j < s.joints() && map[i] < 0; ++j)
          if (!used[j] && keys[j].rank == rank && keys[j].side == role.side && keys[j].stem == stem) map[i] = j;
      if (map[i] >= 0) break;
    }
    if (map[i] >= 0) used[map[i]] = true;
  }
  return map;
}

}  // namespace dancenet::motion
