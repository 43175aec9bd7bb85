// The tests' own reading of a glTF file, written from the glTF 2.0 specification and not
// from the exporter's code: accessor data, animation sampling (LINEAR lerp/slerp,
// CUBICSPLINE Hermite with tangents scaled by the key interval, rotations normalised) and
// node world transforms (T·R·S composed from the root).
#pragma once

#include <tiny_gltf.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace dancenet::exporter::testing {

inline tinygltf::Model load_gltf(const std::string& path) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  const bool glb = path.size() > 4 && path.substr(path.size() - 4) == ".glb";
  const bool ok = glb ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                      : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  if (!ok) throw std::runtime_error("test could not load " + path + ": " + err);
  return model;
}

// All components of a FLOAT accessor, element-major.
inline std::vector<float> floats(const tinygltf::Model& m, int accessor) {
  const auto& acc = m.accessors.at(accessor);
  if (acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) throw std::runtime_error("not a float accessor");
  const auto& view = m.bufferViews.at(acc.bufferView);
  const auto& buf = m.buffers.at(view.buffer);
  const int n = tinygltf::GetNumComponentsInType(acc.type);
  const size_t stride = view.byteStride ? view.byteStride : n * sizeof(float);
  std::vector<float> out(acc.count * n);
  for (size_t e = 0; e < acc.count; ++e)
    std::memcpy(&out[e * n], buf.data.data() + view.byteOffset + acc.byteOffset + e * stride, n * sizeof(float));
  return out;
}

// Integer components (UNSIGNED_BYTE/SHORT/INT) of an accessor, element-major.
inline std::vector<unsigned> integers(const tinygltf::Model& m, int accessor) {
  const auto& acc = m.accessors.at(accessor);
  const auto& view = m.bufferViews.at(acc.bufferView);
  const unsigned char* base = m.buffers.at(view.buffer).data.data() + view.byteOffset + acc.byteOffset;
  const int n = tinygltf::GetNumComponentsInType(acc.type);
  const int size = tinygltf::GetComponentSizeInBytes(acc.componentType);
  const size_t stride = view.byteStride ? view.byteStride : n * size;
  std::vector<unsigned> out;
  for (size_t e = 0; e < acc.count; ++e)
    for (int c = 0; c < n; ++c) {
      const unsigned char* p = base + e * stride + c * size;
      unsigned v = 0;
      if (size == 1) v = *p;
      if (size == 2) { uint16_t x; std::memcpy(&x, p, 2); v = x; }
      if (size == 4) { uint32_t x; std::memcpy(&x, p, 4); v = x; }
      out.push_back(v);
    }
  return out;
}

// The spec's slerp (shorter arc), falling back to normalised lerp for nearly equal keys.
inline Eigen::VectorXd spec_slerp(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double t) {
  const double d = a.dot(b);
  const double angle = std::acos(std::min(1.0, std::abs(d)));
  const double sign = d < 0 ? -1.0 : 1.0;
  if (angle < 1e-6) return ((1 - t) * a + sign * t * b).normalized();
  return std::sin(angle * (1 - t)) / std::sin(angle) * a + sign * std::sin(angle * t) / std::sin(angle) * b;
}

// Sampler value at time t (components of the target path), per the spec.
inline Eigen::VectorXd sample(const tinygltf::Model& m, const tinygltf::AnimationSampler& s, bool rotation, double t) {
  const std::vector<float> in = floats(m, s.input), out = floats(m, s.output);
  const int n = rotation ? 4 : 3;
  const bool cubic = s.interpolation == "CUBICSPLINE";
  const int K = static_cast<int>(in.size());
  auto value = [&](int k) {
    Eigen::VectorXd v(n);
    for (int c = 0; c < n; ++c) v[c] = out[(cubic ? 3 * k + 1 : k) * n + c];
    return v;
  };
  auto tangent = [&](int k, int which /*0 in, 2 out*/) {
    Eigen::VectorXd v(n);
    for (int c = 0; c < n; ++c) v[c] = out[(3 * k + which) * n + c];
    return v;
  };
  Eigen::VectorXd r;
  if (t <= in[0]) {
    r = value(0);
  } else if (t >= in[K - 1]) {
    r = value(K - 1);
  } else {
    int k = 0;
    while (!(t >= in[k] && t < in[k + 1])) ++k;
    const double td = double(in[k + 1]) - double(in[k]), u = (t - in[k]) / td;
    if (cubic) {
      const double u2 = u * u, u3 = u2 * u;
      r = (2 * u3 - 3 * u2 + 1) * value(k) + td * (u3 - 2 * u2 + u) * tangent(k, 2) +
          (-2 * u3 + 3 * u2) * value(k + 1) + td * (u3 - u2) * tangent(k + 1, 0);
    } else if (s.interpolation == "STEP") {
      r = value(k);
    } else if (rotation) {
      r = spec_slerp(value(k), value(k + 1), u);
    } else {
      r = (1 - u) * value(k) + u * value(k + 1);
    }
  }
  if (rotation) r.normalize();
  return r;
}

// The local matrix of a node from its TRS (or matrix) properties, with optional overrides.
inline Eigen::Matrix4d local_matrix(const tinygltf::Node& n, const Eigen::Vector3d* t = nullptr,
                                    const Eigen::Vector4d* r = nullptr) {
  if (n.matrix.size() == 16) return Eigen::Map<const Eigen::Matrix4d>(n.matrix.data());
  Eigen::Vector3d tr = n.translation.size() == 3 ? Eigen::Vector3d(n.translation[0], n.translation[1], n.translation[2])
                                                 : Eigen::Vector3d::Zero();
  Eigen::Vector4d q = n.rotation.size() == 4 ? Eigen::Vector4d(n.rotation[0], n.rotation[1], n.rotation[2], n.rotation[3])
                                             : Eigen::Vector4d(0, 0, 0, 1);
  Eigen::Vector3d sc = n.scale.size() == 3 ? Eigen::Vector3d(n.scale[0], n.scale[1], n.scale[2]) : Eigen::Vector3d::Ones();
  if (t) tr = *t;
  if (r) q = *r;
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topLeftCorner<3, 3>() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).toRotationMatrix() * sc.asDiagonal();
  M.topRightCorner<3, 1>() = tr;
  return M;
}

// World matrices of all nodes of the default scene at animation time t (animation 0;
// t < 0: the static pose).
inline std::vector<Eigen::Matrix4d> world_matrices(const tinygltf::Model& m, double t) {
  std::map<int, Eigen::Vector3d> trans;
  std::map<int, Eigen::Vector4d> rots;
  if (t >= 0 && !m.animations.empty())
    for (const auto& ch : m.animations[0].channels) {
      const auto& s = m.animations[0].samplers.at(ch.sampler);
      if (ch.target_path == "translation") trans[ch.target_node] = sample(m, s, false, t);
      if (ch.target_path == "rotation") rots[ch.target_node] = sample(m, s, true, t);
    }
  std::vector<Eigen::Matrix4d> world(m.nodes.size(), Eigen::Matrix4d::Identity());
  std::vector<int> parent(m.nodes.size(), -1);
  for (size_t i = 0; i < m.nodes.size(); ++i)
    for (int c : m.nodes[i].children) parent[c] = static_cast<int>(i);
  std::vector<bool> done(m.nodes.size(), false);
  std::function<void(int)> visit = [&](int i) {
    if (done[i]) return;
    const auto ti = trans.find(i);
    const auto ri = rots.find(i);
    const Eigen::Matrix4d L = local_matrix(m.nodes[i], ti == trans.end() ? nullptr : &ti->second,
                                           ri == rots.end() ? nullptr : &ri->second);
    if (parent[i] >= 0) {
      visit(parent[i]);
      world[i] = world[parent[i]] * L;
    } else {
      world[i] = L;
    }
    done[i] = true;
  };
  for (size_t i = 0; i < m.nodes.size(); ++i) visit(static_cast<int>(i));
  return world;
}

}  // namespace dancenet::exporter::testing
