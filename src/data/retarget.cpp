// Rest-pose-aware world-rotation transfer onto SMPL (see retarget.hpp).
#include "dancenet/data/retarget.hpp"

#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/quaternion.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dancenet::data {
namespace {

// SMPL joint indices (data/smpl_skeleton.json order).
enum : int {
  kPelvis = 0, kLHip = 1, kRHip = 2, kSpine1 = 3, kLKnee = 4, kRKnee = 5, kSpine3 = 9, kLAnkle = 7,
  kRAnkle = 8, kNeck = 12, kLCollar = 13, kRCollar = 14, kHead = 15, kLShoulder = 16, kRShoulder = 17
};

// Joint positions at the rest pose (all local rotations identity, root at the origin).
std::vector<Eigen::Vector3f> rest_positions(const motion::Skeleton& s) {
  std::vector<Eigen::Vector3f> p(s.joints(), Eigen::Vector3f::Zero());
  for (int j = 1; j < s.joints(); ++j) p[j] = p[s.parents[j]] + s.offsets[j];
  return p;
}

// The SMPL child that continues j's bone chain: Spine1 for the pelvis, Neck for Spine3,
// otherwise the only child; -1 for a leaf.
int chain_child(const motion::Skeleton& smpl, int j) {
  if (j == kPelvis) return kSpine1;
  if (j == kSpine3) return kNeck;
  for (int c = j + 1; c < smpl.joints(); ++c)
    if (smpl.parents[c] == j) return c;
  return -1;
}

// The pair of SMPL joints (from, to) whose direction fixes the twist about j's bone.
std::pair<int, int> twist_reference(int j) {
  if (j == kLCollar || j == kRCollar || j >= kLShoulder) return {kPelvis, kNeck};  // arms lie across the body
  if (j == kSpine3 || j == kNeck || j == kHead) return {kRShoulder, kLShoulder};
  return {kRHip, kLHip};
}

// The rotation taking frame (a1, a2) onto (b1, b2): a1 exactly onto b1's direction, the
// plane of a1 and a2 onto that of b1 and b2. Falls back to the shortest rotation a1→b1 when
// either second direction is missing or within ~6° of its first.
Eigen::Quaternionf align(const Eigen::Vector3f& a1, const Eigen::Vector3f* a2, const Eigen::Vector3f& b1,
                         const Eigen::Vector3f* b2) {
  auto frame = [](const Eigen::Vector3f& d1, const Eigen::Vector3f& d2, Eigen::Matrix3f& f) {
    const Eigen::Vector3f e1 = d1.normalized();
    const Eigen::Vector3f side = d2 - d2.dot(e1) * e1;
    if (side.norm() < 0.1f * d2.norm()) return false;
    f.col(0) = e1;
    f.col(1) = side.normalized();
    f.col(2) = f.col(0).cross(f.col(1));
    return true;
  };
  Eigen::Matrix3f fa, fb;
  if (a2 && b2 && frame(a1, *a2, fa) && frame(b1, *b2, fb)) return Eigen::Quaternionf(Eigen::Matrix3f(fb * fa.transpose())).normalized();
  return Eigen::Quaternionf::FromTwoVectors(a1, b1).normalized();
}

float leg_length(const std::vector<Eigen::Vector3f>& rest, int hip, int knee, int ankle) {
  return (rest[knee] - rest[hip]).norm() + (rest[ankle] - rest[knee]).norm();
}

// The next mapped SMPL joint along j's chain, or -1.
int next_mapped(const motion::Skeleton& smpl, const std::vector<int>& map, int j) {
  int d = chain_child(smpl, j);
  while (d >= 0 && map[d] < 0) d = chain_child(smpl, d);
  return d;
}

// The source joint whose rotation drives SMPL joint j: the source parent of the next mapped
// joint's counterpart when that lies between the two (Reallusion's NeckTwist02 between
// NeckTwist01 and Head carries the last stretch of the neck), else map[j] itself. The
// pelvis keeps map[0]: its legs hang from it.
std::vector<int> drivers(const motion::Skeleton& smpl, const motion::Skeleton& source, const std::vector<int>& map) {
  std::vector<int> drv(map);
  for (int j = 1; j < smpl.joints(); ++j) {
    const int d = map[j] >= 0 ? next_mapped(smpl, map, j) : -1;
    if (d < 0) continue;
    const int last = source.parents[map[d]];
    for (int a = last; a >= 0; a = source.parents[a])
      if (a == map[j]) {
        drv[j] = last;
        break;
      }
  }
  return drv;
}

}  // namespace

int next_mapped_joint(const std::vector<int>& map, int j) { return next_mapped(motion::smpl_skeleton(), map, j); }

std::vector<Eigen::Quaternionf> rest_corrections(const motion::Skeleton& source, const std::vector<int>& map) {
  const motion::Skeleton& smpl = motion::smpl_skeleton();
  const int J = smpl.joints();
  const std::vector<Eigen::Vector3f> rs = rest_positions(smpl), rt = rest_positions(source);
  std::vector<Eigen::Quaternionf> c(J, Eigen::Quaternionf::Identity());
  std::vector<bool> set(J, false);
  for (int j = 0; j < J; ++j) {
    if (map[j] < 0) continue;
    const int d = next_mapped(smpl, map, j);
    const Eigen::Vector3f a1 = rs[d >= 0 ? d : 0] - rs[j], b1 = d >= 0 ? Eigen::Vector3f(rt[map[d]] - rt[map[j]]) : Eigen::Vector3f::Zero();
    if (d < 0 || a1.norm() < 1e-6f || b1.norm() < 1e-6f) {  // no bone to align: inherit
      for (int p = smpl.parents[j]; p >= 0; p = smpl.parents[p])
        if (set[p]) {
          c[j] = c[p];
          break;
        }
      set[j] = smpl.parents[j] >= 0;
      continue;
    }
    const auto [from, to] = twist_reference(j);
    const bool twist = map[from] >= 0 && map[to] >= 0;
    const Eigen::Vector3f a2 = rs[to] - rs[from], b2 = twist ? Eigen::Vector3f(rt[map[to]] - rt[map[from]]) : a2;
    c[j] = align(a1, twist ? &a2 : nullptr, b1, twist ? &b2 : nullptr);
    set[j] = true;
  }
  return c;
}

motion::Motion retarget_to_smpl(const motion::Motion& source, const std::string& what) {
  const motion::Skeleton& smpl = motion::smpl_skeleton();
  if (source.skeleton.names == smpl.names) return source;
  const std::vector<int> map = motion::smpl_joint_map(source.skeleton);
  const int found = static_cast<int>(std::count_if(map.begin(), map.end(), [](int i) { return i >= 0; }));
  if (map.empty() || map[0] < 0 || found < 12)
    throw std::runtime_error(what + ": only " + std::to_string(found) +
                             " of the 24 SMPL joints (pelvis first) were recognised in the skeleton's joint names");
  const std::vector<Eigen::Quaternionf> corr = rest_corrections(source.skeleton, map);
  const std::vector<int> drv = drivers(smpl, source.skeleton, map);

  float scale = 1.0f;
  if (map[kLHip] >= 0 && map[kLKnee] >= 0 && map[kLAnkle] >= 0 && map[kRHip] >= 0 && map[kRKnee] >= 0 &&
      map[kRAnkle] >= 0) {
    const std::vector<Eigen::Vector3f> rs = rest_positions(smpl), rt = rest_positions(source.skeleton);
    const float src = leg_length(rt, map[kLHip], map[kLKnee], map[kLAnkle]) + leg_length(rt, map[kRHip], map[kRKnee], map[kRAnkle]);
    const float dst = leg_length(rs, kLHip, kLKnee, kLAnkle) + leg_length(rs, kRHip, kRKnee, kRAnkle);
    if (src > 1e-4f && std::isfinite(src)) scale = dst / src;
  }

  const motion::WorldPose src = motion::forward_kinematics(source);
  const int T = source.frames(), Js = source.skeleton.joints(), J = smpl.joints();
  std::vector<Eigen::Quaternionf> world(size_t(T) * J);
  motion::Motion out;
  out.skeleton = smpl;
  out.fps = source.fps;
  out.beats = source.beats;
  out.root_positions.resize(T);
  for (int t = 0; t < T; ++t) {
    for (int j = 0; j < J; ++j) {
      const int p = smpl.parents[j];
      world[size_t(t) * J + j] = map[j] >= 0 ? src.rotations[size_t(t) * Js + drv[j]] * corr[j]
                                             : (p >= 0 ? world[size_t(t) * J + p] : Eigen::Quaternionf::Identity());
    }
    out.root_positions[t] = scale * src.positions[size_t(t) * Js + map[0]];
  }
  out.local_rotations = motion::world_to_local(smpl, world);
  for (auto& q : out.local_rotations) q = motion::qnormalise(q);
  return out;
}

}  // namespace dancenet::data
