// The procedural capsule body: geometry of a capsule per bone and a head sphere, rigidly
// skinned, in the bind pose.
#include "dancenet/export/body_mesh.hpp"

#include "dancenet/core/text.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

namespace dancenet::exporter {
namespace {

constexpr int kAround = 16;  // vertices around a capsule
constexpr int kCap = 4;      // latitude rings per hemisphere, pole excluded
constexpr double kPi = 3.14159265358979323846;

// Capsule radius for the bone ending at `child` (SMPL names; others get a radius from the
// bone's length). Torso bones are thick so the body reads as a body, not a stick figure.
float bone_radius(const std::string& child, float length) {
  static const std::map<std::string, float> smpl = {
      {"Spine1", 0.10f}, {"Spine2", 0.11f}, {"Spine3", 0.11f}, {"Neck", 0.05f},
      {"L_Hip", 0.08f},  {"R_Hip", 0.08f},  {"L_Collar", 0.06f}, {"R_Collar", 0.06f},
      {"L_Knee", 0.07f}, {"R_Knee", 0.07f}, {"L_Ankle", 0.05f}, {"R_Ankle", 0.05f},
      {"L_Foot", 0.04f}, {"R_Foot", 0.04f}, {"L_Shoulder", 0.05f}, {"R_Shoulder", 0.05f},
      {"L_Elbow", 0.045f}, {"R_Elbow", 0.045f}, {"L_Wrist", 0.035f}, {"R_Wrist", 0.035f},
      {"L_Hand", 0.03f}, {"R_Hand", 0.03f}, {"Head", 0.05f}};
  if (auto it = smpl.find(child); it != smpl.end()) return it->second;
  return std::clamp(0.2f * length, 0.02f, 0.07f);
}

bool is_head(const std::string& name) {
  return core::to_lower(name).find("head") != std::string::npos;
}

// Appends a triangle, wound so its geometric normal agrees with the vertex normals.
void add_triangle(BodyPart& part, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  const Eigen::Vector3f n = (part.positions[b] - part.positions[a]).cross(part.positions[c] - part.positions[a]);
  const Eigen::Vector3f avg = part.normals[a] + part.normals[b] + part.normals[c];
  if (n.dot(avg) < 0) std::swap(b, c);
  part.indices.insert(part.indices.end(), {a, b, c});
}

// A capsule of radius r around the segment a→b (a sphere when a == b), following `joint`.
void add_capsule(BodyPart& part, const Eigen::Vector3f& a, const Eigen::Vector3f& b, float r, int joint) {
  Eigen::Vector3f d = b - a;
  const float length = d.norm();
  d = length > 1e-6f ? Eigen::Vector3f(d / length) : Eigen::Vector3f::UnitY();
  const Eigen::Vector3f u = d.unitOrthogonal(), v = d.cross(u);
  const auto base = static_cast<std::uint32_t>(part.positions.size());
  auto add_vertex = [&](const Eigen::Vector3f& centre, const Eigen::Vector3f& n) {
    part.positions.push_back(centre + r * n);
    part.normals.push_back(n);
    part.joints.push_back(joint);
  };
  // Latitude rings: around a from just above its pole up to its equator, then around b
  // from its equator (skipped for a sphere, where it would repeat a's) towards its pole.
  std::vector<std::pair<Eigen::Vector3f, double>> rings;
  for (int k = 1; k <= kCap; ++k) rings.emplace_back(a, -kPi / 2 + kPi / 2 * k / kCap);
  for (int k = length > 1e-6f ? 0 : 1; k < kCap; ++k) rings.emplace_back(b, kPi / 2 * k / kCap);
  add_vertex(a, -d);  // pole beyond a
  for (const auto& [centre, phi] : rings)
    for (int j = 0; j < kAround; ++j) {
      const double theta = 2 * kPi * j / kAround;
      const Eigen::Vector3f n = (std::cos(phi) * (std::cos(theta) * u.cast<double>() + std::sin(theta) * v.cast<double>()) +
                                 std::sin(phi) * d.cast<double>()).cast<float>().normalized();
      add_vertex(centre, n);
    }
  add_vertex(b, d);  // pole beyond b
  const int n_rings = static_cast<int>(rings.size());
  auto ring = [&](int i, int j) { return static_cast<std::uint32_t>(base + 1 + i * kAround + (j % kAround)); };
  const std::uint32_t top = base + 1 + n_rings * kAround;
  for (int j = 0; j < kAround; ++j) {
    add_triangle(part, base, ring(0, j + 1), ring(0, j));
    for (int i = 0; i + 1 < n_rings; ++i) {
      add_triangle(part, ring(i, j), ring(i, j + 1), ring(i + 1, j + 1));
      add_triangle(part, ring(i, j), ring(i + 1, j + 1), ring(i + 1, j));
    }
    add_triangle(part, top, ring(n_rings - 1, j), ring(n_rings - 1, j + 1));
  }
}

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

BodySide side_of(const std::string& name) {
  if (starts_with(name, "L_") || starts_with(name, "Left") || starts_with(name, "left")) return BodySide::left;
  if (starts_with(name, "R_") || starts_with(name, "Right") || starts_with(name, "right")) return BodySide::right;
  return BodySide::centre;
}

std::array<float, 3> side_colour(BodySide side) {
  switch (side) {
    case BodySide::left: return {0.80f, 0.22f, 0.16f};
    case BodySide::right: return {0.16f, 0.36f, 0.80f};
    default: return {0.75f, 0.75f, 0.72f};
  }
}

BodyMesh make_body_mesh(const motion::Skeleton& skeleton) {
  const int J = skeleton.joints();
  BodyMesh body;
  std::vector<Eigen::Vector3f> rest(J, Eigen::Vector3f::Zero());
  for (int j = 1; j < J; ++j) rest[j] = rest[skeleton.parents[j]] + skeleton.offsets[j];
  float lowest = 0;
  for (const auto& p : rest) lowest = std::min(lowest, p.y());
  const float foot_radius = 0.04f;
  body.bind_root = Eigen::Vector3f(0, foot_radius - lowest, 0);
  for (auto& p : rest) p += body.bind_root;
  body.bind_positions = rest;

  std::array<BodyPart, 3> parts;
  for (int s = 0; s < 3; ++s) parts[s].side = static_cast<BodySide>(s);
  for (int j = 1; j < J; ++j) {
    const int p = skeleton.parents[j];
    const float length = (rest[j] - rest[p]).norm();
    add_capsule(parts[static_cast<int>(side_of(skeleton.names[j]))], rest[p], rest[j],
                bone_radius(skeleton.names[j], length), p);
  }
  for (int j = 0; j < J; ++j) {
    if (!is_head(skeleton.names[j])) continue;
    const Eigen::Vector3f centre = rest[j] + Eigen::Vector3f(0, 0.09f, 0.01f);
    add_capsule(parts[static_cast<int>(side_of(skeleton.names[j]))], centre, centre, 0.1f, j);
  }
  for (auto& part : parts)
    if (!part.positions.empty()) body.parts.push_back(std::move(part));
  return body;
}

}  // namespace dancenet::exporter
