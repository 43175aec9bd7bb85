// retarget_motion: world-direction transfer of a SMPL dance onto a character (retarget.hpp).
#include "dancenet/retarget/retarget.hpp"

#include "dancenet/data/retarget.hpp"
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/quaternion.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dancenet::retarget {
namespace {

// SMPL joints the root and the legs use.
enum : int { kPelvis = 0, kLHip = 1, kRHip = 2, kLKnee = 4, kRKnee = 5, kLAnkle = 7, kRAnkle = 8 };
constexpr int kLegs[2][3] = {{kLHip, kLKnee, kLAnkle}, {kRHip, kRKnee, kRAnkle}};

// The character as a motion::Skeleton for data::rest_corrections: joint 0 is a virtual root at
// the origin, joint k + 1 is node order[k], offsets are world rest positions' differences.
motion::Skeleton world_skeleton(const Character& c, std::vector<int>& index_of_node) {
  motion::Skeleton s;
  s.names.push_back("<scene>");
  s.parents.push_back(-1);
  s.offsets.push_back(Eigen::Vector3f::Zero());
  index_of_node.assign(c.names.size(), -1);
  for (int n : c.order) {
    index_of_node[n] = s.joints();
    const int p = c.parents[n];
    s.names.push_back(c.names[n]);
    s.parents.push_back(p < 0 ? 0 : index_of_node[p]);
    s.offsets.push_back(c.world_position[n] - (p < 0 ? Eigen::Vector3f::Zero() : c.world_position[p]));
  }
  return s;
}

float leg_length(const Eigen::Vector3f* p, const int* hip_knee_ankle) {
  return (p[hip_knee_ankle[1]] - p[hip_knee_ankle[0]]).norm() + (p[hip_knee_ankle[2]] - p[hip_knee_ankle[1]]).norm();
}

}  // namespace

CharacterAnimation retarget_motion(const motion::Motion& dance, const Character& c, const BoneMap& map,
                                   const RetargetOptions& options) {
  const motion::Skeleton& smpl = motion::smpl_skeleton();
  if (dance.skeleton.names != smpl.names) throw std::runtime_error("retarget: the dance is not on the SMPL skeleton");
  const int T = dance.frames(), J = 24, N = static_cast<int>(c.names.size());
  if (T == 0) throw std::runtime_error("retarget: the dance has no frames");

  // Rest corrections C_j between SMPL's rest bones and the character's.
  std::vector<int> index_of_node;
  const motion::Skeleton ws = world_skeleton(c, index_of_node);
  std::vector<int> map_index(J, -1);
  for (int j = 0; j < J; ++j) map_index[j] = map.node[j] >= 0 ? index_of_node[map.node[j]] : -1;
  const std::vector<Eigen::Quaternionf> corr = data::rest_corrections(ws, map_index);
  std::vector<Eigen::Quaternionf> to_rest(J);  // C_j⁻¹ · W_n(rest)
  for (int j = 0; j < J; ++j)
    if (map.node[j] >= 0) to_rest[j] = (corr[j].conjugate() * c.world_rotation[map.node[j]]).normalized();
  // Each mapped joint's next mapped joint along its chain; where SMPL joints between them are
  // unmapped (a rig without a chest), the node turns further so its bone points along SMPL's
  // j → next instead of along j's own rotation alone.
  std::vector<int> next(J, -1);
  std::vector<Eigen::Vector3f> smpl_bone(J, Eigen::Vector3f::Zero());
  const std::vector<int> mapped(map.node.begin(), map.node.end());
  for (int j = 0; j < J; ++j)
    if (map.node[j] >= 0 && (next[j] = data::next_mapped_joint(mapped, j)) >= 0 && smpl.parents[next[j]] == j) next[j] = -1;

  // SMPL at rest, standing on the floor: rest positions lifted by its lowest sole point.
  std::vector<Eigen::Vector3f> smpl_rest(J);
  std::vector<Eigen::Quaternionf> identity(J, Eigen::Quaternionf::Identity()), smpl_rest_rot(J);
  motion::forward_kinematics_frame(smpl, Eigen::Vector3f::Zero(), identity.data(), smpl_rest.data(), smpl_rest_rot.data());
  motion::Motion rest_dance;
  rest_dance.skeleton = smpl;
  rest_dance.root_positions = {Eigen::Vector3f::Zero()};
  rest_dance.local_rotations = identity;
  const float lift = -motion::sole_heights(rest_dance)[0];
  for (auto& p : smpl_rest) p.y() += lift;
  for (int j = 0; j < J; ++j)
    if (next[j] >= 0) smpl_bone[j] = smpl_rest[next[j]] - smpl_rest[j];

  std::vector<Eigen::Vector3f> char_rest(J, Eigen::Vector3f::Zero());
  for (int j = 0; j < J; ++j)
    if (map.node[j] >= 0) char_rest[j] = c.world_position[map.node[j]];
  const float smpl_legs = leg_length(smpl_rest.data(), kLegs[0]) + leg_length(smpl_rest.data(), kLegs[1]);
  const float char_legs = leg_length(char_rest.data(), kLegs[0]) + leg_length(char_rest.data(), kLegs[1]);
  if (!(char_legs > 1e-6f) || !std::isfinite(char_legs)) throw std::runtime_error(c.path + ": the character's legs have no length");
  const float s = char_legs / smpl_legs;
  CharacterAnimation out;
  out.fps = dance.fps;
  out.frames = T;
  out.scale = s;
  out.root_node = map.node[kPelvis];
  std::vector<int> joint_of_node(N, -1);
  for (int j = 0; j < J; ++j)
    if (map.node[j] >= 0) {
      joint_of_node[map.node[j]] = j;
      out.nodes.push_back(map.node[j]);
    }
  std::sort(out.nodes.begin(), out.nodes.end(), [&](int a, int b) { return index_of_node[a] < index_of_node[b]; });
  const int M = static_cast<int>(out.nodes.size());
  out.rotations.resize(size_t(T) * M);
  out.root_translations.resize(T);

  // The legs hang from the midpoint of the hips: it goes where SMPL's goes (scaled, plus
  // `delta`), so a character whose pelvis bone sits higher or lower above its hip joints
  // than SMPL's keeps its feet at SMPL's height.
  const Eigen::Vector3f smpl_mid = 0.5f * (smpl_rest[kLHip] + smpl_rest[kRHip]);
  const Eigen::Vector3f char_mid = 0.5f * (char_rest[kLHip] + char_rest[kRHip]);
  Eigen::Vector3f delta = char_mid - s * smpl_mid;
  const Eigen::Vector3f hips_to_mid = c.world_rotation[out.root_node].conjugate() * (char_mid - char_rest[kPelvis]);

  // One frame of the character from SMPL's world rotations R and positions P (no IK): pose
  // turns the mapped nodes with their joints, place puts every node where its parent and the
  // root put it, the unmapped ones rigid on their parents.
  std::vector<Eigen::Quaternionf> world(N);
  std::vector<Eigen::Vector3f> position(N);
  auto place = [&](const Eigen::Vector3f* P) {
    for (int n : c.order) {
      const int p = c.parents[n];
      if (n == out.root_node)
        position[n] = s * 0.5f * (P[kLHip] + P[kRHip]) + delta - world[n] * hips_to_mid;
      else
        position[n] = p < 0 ? c.rest[n].translation : Eigen::Vector3f(position[p] + c.world_scale[p] * (world[p] * c.rest[n].translation));
      if (joint_of_node[n] < 0) world[n] = p < 0 ? c.rest[n].rotation : (world[p] * c.rest[n].rotation).normalized();
    }
  };
  auto pose = [&](const Eigen::Quaternionf* R, const Eigen::Vector3f* P) {
    for (int n : c.order) {
      const int j = joint_of_node[n];
      if (j < 0) continue;
      const Eigen::Quaternionf absorb = next[j] < 0 ? Eigen::Quaternionf::Identity()
                                                    : Eigen::Quaternionf::FromTwoVectors(R[j] * smpl_bone[j], P[next[j]] - P[j]);
      world[n] = (absorb * R[j] * to_rest[j]).normalized();
    }
    place(P);
  };

  // Calibration on SMPL's rest pose: the character, posed like it, is raised so that its
  // ankles are at their own rest height (its feet on its floor); each ankle's height above
  // SMPL's, scaled, is what the IK targets keep. Its sideways offset is not kept: a planted
  // foot stays under SMPL's, scaled, whatever the body turns, and a character with a wider
  // or narrower pelvis stands with its legs a little (a constant ~2° for 3 cm) more or less
  // splayed where its feet bear weight.
  pose(identity.data(), smpl_rest.data());
  float raise = 0;
  for (int side = 0; side < 2; ++side) raise += 0.5f * (char_rest[kLegs[side][2]].y() - position[map.node[kLegs[side][2]]].y());
  delta.y() += raise;
  float ankle_lift[2];
  for (int side = 0; side < 2; ++side) {
    const int ankle = kLegs[side][2];
    ankle_lift[side] = position[map.node[ankle]].y() + raise - (s * smpl_rest[ankle].y() + delta.y());
  }

  const motion::WorldPose w = motion::forward_kinematics(dance);
  motion::FootTargets feet;
  if (options.plant_feet) feet = motion::foot_targets(dance, options.feet);
  const int root_parent = c.parents[out.root_node];
  for (int t = 0; t < T; ++t) {
    const Eigen::Quaternionf* R = &w.rotations[size_t(t) * J];
    const Eigen::Vector3f* P = &w.positions[size_t(t) * J];
    pose(R, P);
    for (int side = 0; side < 2 && options.plant_feet; ++side) {
      const float wt = feet.weight[side][t];
      if (wt <= 0) continue;
      const int hip = map.node[kLegs[side][0]], knee = map.node[kLegs[side][1]], ankle = map.node[kLegs[side][2]];
      const Eigen::Vector3f target = s * P[kLegs[side][2]] + delta + Eigen::Vector3f(0, ankle_lift[side], 0);
      const Eigen::Vector3f now = position[ankle];
      // A straight leg bends about SMPL's hip x axis (the body's left), as on SMPL.
      const motion::LimbIk ik = motion::solve_limb_ik(position[hip], position[knee], now, now + wt * (target - now),
                                                      R[kLegs[side][0]] * Eigen::Vector3f::UnitX());
      world[hip] = (ik.swing * world[hip]).normalized();
      world[knee] = (ik.swing * ik.bend * world[knee]).normalized();
      place(P);
    }
    for (int i = 0; i < M; ++i) {
      const int n = out.nodes[i], p = c.parents[n];
      out.rotations[size_t(t) * M + i] = p < 0 ? world[n] : (world[p].conjugate() * world[n]).normalized();
    }
    const Eigen::Vector3f up = root_parent < 0 ? Eigen::Vector3f::Zero() : position[root_parent];
    out.root_translations[t] = root_parent < 0 ? position[out.root_node]
                                               : Eigen::Vector3f(world[root_parent].conjugate() * (position[out.root_node] - up) /
                                                                 c.world_scale[root_parent]);
  }
  motion::align_hemispheres(out.rotations, M);
  return out;
}

}  // namespace dancenet::retarget
