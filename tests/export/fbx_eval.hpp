// The tests' own reading of an FBX scene (from fbx::decode's node tree): its Models and
// their parents, rest transforms and rotation orders, the animation curves connected to
// Lcl Translation / Lcl Rotation, evaluated the way the FBX SDK defines its keys (constant,
// linear, or cubic with the key attribute's RightSlope/NextLeftSlope in value units per
// second, unweighted: the Hermite of the two keys), and the joints' world positions by
// composing T·R per node (no pivots, offsets or pre-rotations: our files have none, and the
// reader refuses files that do).
#pragma once

#include "dancenet/export/fbx.hpp"
#include "dancenet/export/fbx_binary.hpp"

#include "common/files.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace dancenet::exporter::testing {

template <typename T>
const T& prop(const fbx::Node* n, size_t i = 0) {
  if (!n || n->properties.size() <= i || !std::holds_alternative<T>(n->properties[i]))
    throw std::runtime_error("FBX test reader: unexpected property in " + (n ? n->name : std::string("(missing)")));
  return std::get<T>(n->properties[i]);
}

struct FbxCurve {
  std::vector<double> times, values;               // seconds; file units
  std::vector<int> flags;                          // per key (expanded from the runs)
  std::vector<float> right, next_left;             // slopes per key, per second
  double operator()(double t) const {
    if (t <= times.front()) return values.front();
    if (t >= times.back()) return values.back();
    const size_t i = std::upper_bound(times.begin(), times.end(), t) - times.begin() - 1;
    const double t0 = times[i], t1 = times[i + 1], h = t1 - t0, s = (t - t0) / h;
    if (flags[i] & 0x2) return values[i];
    if (flags[i] & 0x8) {
      const double s2 = s * s, s3 = s2 * s;
      return (2 * s3 - 3 * s2 + 1) * values[i] + h * (s3 - 2 * s2 + s) * right[i] + (-2 * s3 + 3 * s2) * values[i + 1] +
             h * (s3 - s2) * next_left[i];
    }
    return values[i] + s * (values[i + 1] - values[i]);
  }
};

struct FbxModel {
  std::string name, type;
  std::int64_t parent = 0;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero(), rotation = Eigen::Vector3d::Zero();  // cm, degrees
  int rotation_order = 0;
  const FbxCurve* t[3] = {}, *r[3] = {};
};

struct FbxScene {
  fbx::Document doc;
  double unit_scale = 0;  // UnitScaleFactor, cm per unit
  int up_axis = -1;
  std::map<std::int64_t, FbxModel> models;
  std::map<std::int64_t, FbxCurve> curves;
  std::vector<std::int64_t> order;  // model ids, file order

  const FbxModel* model(const std::string& name) const {
    for (const auto& [id, m] : models)
      if (m.name == name) return &m;
    return nullptr;
  }

  // Local rotation of a model at t (Lcl Rotation in its order, curves where connected).
  Eigen::Quaterniond rotation(const FbxModel& m, double t) const {
    Eigen::Vector3d e = m.rotation;
    for (int c = 0; c < 3; ++c)
      if (m.r[c]) e[c] = (*m.r[c])(t);
    e *= M_PI / 180;
    static const char* orders[] = {"XYZ", "XZY", "YZX", "YXZ", "ZXY", "ZYX"};
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    for (const char* a = orders[m.rotation_order]; *a; ++a) {  // the first letter applies first
      const int axis = *a - 'X';
      q = Eigen::Quaterniond(Eigen::AngleAxisd(e[axis], Eigen::Vector3d::Unit(axis))) * q;
    }
    return q;
  }

  Eigen::Vector3d translation(const FbxModel& m, double t) const {
    Eigen::Vector3d p = m.translation;
    for (int c = 0; c < 3; ++c)
      if (m.t[c]) p[c] = (*m.t[c])(t);
    return p;
  }

  // World transform of a model at t, in file units.
  Eigen::Isometry3d world(const FbxModel& m, double t) const {
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.translate(translation(m, t));
    local.rotate(rotation(m, t));
    const auto parent = models.find(m.parent);
    return parent == models.end() ? local : world(parent->second, t) * local;
  }
};

inline FbxScene read_fbx_scene(const std::string& path) {
  FbxScene s;
  s.doc = fbx::decode(test::read_bytes(path), path);
  const fbx::Node& root = s.doc.root;
  for (const auto& p : root.find("GlobalSettings")->find("Properties70")->children) {
    const std::string name = prop<std::string>(&p);
    if (name == "UnitScaleFactor") s.unit_scale = prop<double>(&p, 4);
    if (name == "UpAxis") s.up_axis = prop<std::int32_t>(&p, 4);
  }
  auto base_name = [](const std::string& n) { return n.substr(0, n.find(std::string("\0\1", 2))); };
  for (const auto& o : root.find("Objects")->children) {
    const std::int64_t id = prop<std::int64_t>(&o);
    if (o.name == "Model") {
      FbxModel m;
      m.name = base_name(prop<std::string>(&o, 1));
      m.type = prop<std::string>(&o, 2);
      for (const auto& p : o.find("Properties70")->children) {
        const std::string name = prop<std::string>(&p);
        if (name == "Lcl Translation") m.translation = {prop<double>(&p, 4), prop<double>(&p, 5), prop<double>(&p, 6)};
        if (name == "Lcl Rotation") m.rotation = {prop<double>(&p, 4), prop<double>(&p, 5), prop<double>(&p, 6)};
        if (name == "RotationOrder") m.rotation_order = prop<std::int32_t>(&p, 4);
        if (name == "PreRotation" || name == "PostRotation" || name == "RotationPivot" || name == "ScalingPivot" ||
            name == "RotationOffset")
          throw std::runtime_error("FBX test reader: " + name + " is not supported");
      }
      s.models[id] = m;
      s.order.push_back(id);
    } else if (o.name == "AnimationCurve") {
      FbxCurve c;
      for (std::int64_t k : prop<std::vector<std::int64_t>>(o.find("KeyTime"))) c.times.push_back(k / double(kFbxTicksPerSecond));
      for (float v : prop<std::vector<float>>(o.find("KeyValueFloat"))) c.values.push_back(v);
      const auto& flags = prop<std::vector<std::int32_t>>(o.find("KeyAttrFlags"));
      const auto& data = prop<std::vector<float>>(o.find("KeyAttrDataFloat"));
      const auto& refs = prop<std::vector<std::int32_t>>(o.find("KeyAttrRefCount"));
      EXPECT_EQ(c.times.size(), c.values.size());
      EXPECT_EQ(flags.size(), refs.size());
      EXPECT_EQ(data.size(), 4 * refs.size());
      for (size_t run = 0; run < refs.size(); ++run)
        for (int k = 0; k < refs[run]; ++k) {
          c.flags.push_back(flags[run]);
          c.right.push_back(data[4 * run]);
          c.next_left.push_back(data[4 * run + 1]);
        }
      EXPECT_EQ(c.flags.size(), c.times.size());
      s.curves[id] = c;
    }
  }
  // Curve nodes: id → (model, property); then curves onto them.
  std::map<std::int64_t, std::pair<std::int64_t, std::string>> nodes;
  std::vector<std::tuple<std::int64_t, std::int64_t, std::string>> curve_links;
  for (const auto& c : root.find("Connections")->children) {
    const std::string kind = prop<std::string>(&c);
    const std::int64_t child = prop<std::int64_t>(&c, 1), parent = prop<std::int64_t>(&c, 2);
    if (kind == "OO" && s.models.count(child) && (parent == 0 || s.models.count(parent))) s.models[child].parent = parent;
    if (kind == "OP" && s.models.count(parent)) nodes[child] = {parent, prop<std::string>(&c, 3)};
    if (kind == "OP" && s.curves.count(child)) curve_links.emplace_back(child, parent, prop<std::string>(&c, 3));
  }
  for (const auto& [curve, node, axis] : curve_links) {
    const auto it = nodes.find(node);
    if (it == nodes.end()) continue;
    FbxModel& m = s.models[it->second.first];
    const int c = axis == "d|X" ? 0 : axis == "d|Y" ? 1 : 2;
    if (it->second.second == "Lcl Translation") m.t[c] = &s.curves[curve];
    if (it->second.second == "Lcl Rotation") m.r[c] = &s.curves[curve];
  }
  return s;
}

}  // namespace dancenet::exporter::testing
