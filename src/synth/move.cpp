// Checking, mirroring and posing a move (see move.hpp).
#include "dancenet/synth/move.hpp"

#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/skeleton.hpp"
#include "dancenet/synth/pose.hpp"

#include <cmath>
#include <stdexcept>

namespace dancenet::synth {
namespace {

void fail(const Move& m, const std::string& why) { throw std::runtime_error("move '" + m.name + "': " + why); }

}  // namespace

const char* move_family_name(MoveFamily f) {
  static const char* names[kMoveFamilyCount] = {"step", "travel", "turn", "jump", "arms", "isolation", "groove", "real"};
  return names[static_cast<int>(f)];
}

float heading_of(const Eigen::Quaternionf& pelvis) {
  const Eigen::Vector3f f = pelvis * Eigen::Vector3f::UnitZ();
  return std::atan2(f.x(), f.z());
}

Eigen::Quaternionf unturned(const Eigen::Quaternionf& pelvis) {
  return Eigen::Quaternionf(Eigen::AngleAxisf(-heading_of(pelvis), Eigen::Vector3f::UnitY())) * pelvis;
}

float floor_height(const JointRotations& local) {
  Eigen::Vector3f pos[kMoveJoints];
  Eigen::Quaternionf rot[kMoveJoints];
  motion::forward_kinematics_frame(motion::smpl_skeleton(), Eigen::Vector3f::Zero(), local.data(), pos, rot);
  float lowest = 1e9f;
  for (int side : {0, 1}) {
    const int a = side ? kRAnkle : kLAnkle, f = side ? kRFoot : kLFoot;
    lowest = std::min({lowest, (pos[a] + rot[a] * kHeelBelowAnkle).y(), (pos[f] + rot[f] * kToeBelowFoot).y()});
  }
  return -lowest;
}

std::array<Eigen::Vector3f, kMoveJoints> move_joint_positions(const Move& m, int s) {
  const JointRotations& local = m.rotations.at(s);
  const Eigen::Vector3f r = m.root.at(s);
  const Eigen::Vector3f pelvis(r.x(), floor_height(local) + r.y(), r.z());
  std::array<Eigen::Vector3f, kMoveJoints> pos;
  Eigen::Quaternionf rot[kMoveJoints];
  motion::forward_kinematics_frame(motion::smpl_skeleton(), pelvis, local.data(), pos.data(), rot);
  return pos;
}

void finish_move(Move& m) {
  if (m.name.empty()) throw std::runtime_error("move without a name");
  if (m.beats < 1 || m.beats > 8) fail(m, "spans " + std::to_string(m.beats) + " beats (1..8)");
  if (int(m.rotations.size()) != m.samples() || int(m.root.size()) != m.samples())
    fail(m, "has " + std::to_string(m.rotations.size()) + " rotation and " + std::to_string(m.root.size()) +
                " root samples, not " + std::to_string(m.samples()));
  for (const JointRotations& r : m.rotations)
    for (const Eigen::Quaternionf& q : r)
      if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0f) > 1e-3f) fail(m, "has a rotation that is not a unit quaternion");
  for (const Eigen::Vector3f& p : m.root)
    if (!p.allFinite() || std::abs(p.x()) > 20 || std::abs(p.z()) > 20 || p.y() < -0.5f || p.y() > 2)
      fail(m, "has a root position that is not finite or out of range");
  if (m.root[0].x() != 0 || m.root[0].z() != 0) fail(m, "does not start at the origin");
  for (float w : m.style_weight)
    if (!(w >= 0 && w <= 1)) fail(m, "has a style weight outside 0..1");
  if (!(m.min_bpm > 0 && m.min_bpm <= m.natural_bpm && m.natural_bpm <= m.max_bpm)) fail(m, "has an impossible tempo range");
  double path = 0;
  std::array<Eigen::Vector3f, kMoveJoints> prev = move_joint_positions(m, 0);
  for (int s = 1; s < m.samples(); ++s) {
    const auto cur = move_joint_positions(m, s);
    for (int j : motion::kSmplMainJoints) path += (cur[j] - prev[j]).norm();
    prev = cur;
  }
  m.energy = float(path / (motion::kSmplMainJoints.size() * double(m.beats)));
}

Move mirror_move(const Move& m) {
  Move out = m;
  out.name = m.name + "/mirror";
  for (size_t s = 0; s < m.rotations.size(); ++s) {
    for (int j = 0; j < kMoveJoints; ++j) {
      // Reflecting through the body's midplane (x ↦ −x) maps a rotation (w, x, y, z) to
      // (w, x, −y, −z); the joint takes its twin's place.
      const Eigen::Quaternionf& q = m.rotations[s][j];
      out.rotations[s][mirror_joint(j)] = Eigen::Quaternionf(q.w(), q.x(), -q.y(), -q.z());
    }
    out.root[s].x() = -m.root[s].x();
  }
  return out;
}

}  // namespace dancenet::synth
