// Building the glTF model of a dance (skeleton nodes, skin, capsule body, animation) with
// tinygltf's types, and writing it as .glb or .gltf + .bin, atomically.
//
// tinygltf comes from Debian's libtinygltf-dev, which ships the implementation compiled as
// libtinygltf.so (linked through its CMake package), so no translation unit here defines
// TINYGLTF_IMPLEMENTATION and no stb headers are needed.
#include "dancenet/export/gltf.hpp"

#include "dancenet/core/atomic_file.hpp"
#include "dancenet/core/text.hpp"
#include "dancenet/export/body_mesh.hpp"
#include "dancenet/motion/formats.hpp"
#include "motion_checks.hpp"

#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace dancenet::exporter {
namespace {

using motion::Motion;
using motion::Skeleton;

// The one binary buffer and the views and accessors into it. Every accessor gets its own
// tightly packed view (no byteStride: animation and IBM accessors must not have one).
class BufferBuilder {
 public:
  explicit BufferBuilder(tinygltf::Model& model) : model_(model) { model_.buffers.resize(1); }

  // `data` holds count × components values of one component type.
  template <typename T>
  int add(const std::vector<T>& data, int component_type, int type, int target, bool bounds) {
    const int components = tinygltf::GetNumComponentsInType(type);
    auto& bytes = model_.buffers[0].data;
    while (bytes.size() % 4) bytes.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = bytes.size();
    view.byteLength = data.size() * sizeof(T);
    view.target = target;
    bytes.resize(bytes.size() + view.byteLength);
    std::memcpy(bytes.data() + view.byteOffset, data.data(), view.byteLength);
    model_.bufferViews.push_back(view);

    tinygltf::Accessor acc;
    acc.bufferView = static_cast<int>(model_.bufferViews.size()) - 1;
    acc.componentType = component_type;
    acc.type = type;
    acc.count = data.size() / components;
    if (bounds) {
      acc.minValues.assign(components, std::numeric_limits<double>::infinity());
      acc.maxValues.assign(components, -std::numeric_limits<double>::infinity());
      for (size_t i = 0; i < data.size(); ++i) {
        acc.minValues[i % components] = std::min<double>(acc.minValues[i % components], data[i]);
        acc.maxValues[i % components] = std::max<double>(acc.maxValues[i % components], data[i]);
      }
    }
    model_.accessors.push_back(acc);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

 private:
  tinygltf::Model& model_;
};

// Frame t's rotation of joint j, normalised, on the same hemisphere as `previous`.
Eigen::Quaternionf aligned(const Eigen::Quaternionf& q, const Eigen::Quaternionf* previous) {
  Eigen::Quaternionf r = q.normalized();
  if (previous && previous->dot(r) < 0) r.coeffs() = -r.coeffs();
  return r;
}

void add_channel(tinygltf::Animation& anim, int input, int output, const char* interpolation, int node,
                 const char* path) {
  tinygltf::AnimationSampler sampler;
  sampler.input = input;
  sampler.output = output;
  sampler.interpolation = interpolation;
  anim.samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = static_cast<int>(anim.samplers.size()) - 1;
  channel.target_node = node;
  channel.target_path = path;
  anim.channels.push_back(channel);
}

// One CUBICSPLINE channel from per-component tracks (hermite.hpp's cubic_spline_keys).
void add_cubic_channel(BufferBuilder& buf, tinygltf::Animation& anim, const HermiteTrack* comps, int node,
                       bool rotation) {
  const CubicKeys keys = cubic_spline_keys(comps, rotation ? 4 : 3, rotation);
  add_channel(anim, buf.add(keys.times, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 0, true),
              buf.add(keys.output, TINYGLTF_COMPONENT_TYPE_FLOAT, rotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3, 0, false),
              "CUBICSPLINE", node, rotation ? "rotation" : "translation");
}

tinygltf::Animation build_animation(BufferBuilder& buf, const Motion& m, const GltfOptions& o) {
  const int J = m.skeleton.joints(), T = m.frames();
  tinygltf::Animation anim;
  anim.name = "dance";
  if (o.sampling == Sampling::curves) {
    check_tracks_match(m, *o.tracks, "glTF export");
    add_cubic_channel(buf, anim, o.tracks->root_position.data(), 0, false);
    for (int j = 0; j < J; ++j) add_cubic_channel(buf, anim, o.tracks->local_rotation[j].data(), j, true);
    return anim;
  }
  // LINEAR keys at the frames; a one-frame motion holds its pose for one frame (glTF's
  // LINEAR needs two keys).
  const int keys = std::max(T, 2);
  auto frame = [&](int k) { return std::min(k, T - 1); };
  std::vector<float> times(keys);
  for (int k = 0; k < keys; ++k) times[k] = static_cast<float>(k / double(m.fps));
  const int input = buf.add(times, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 0, true);
  std::vector<float> root(3 * keys);
  for (int k = 0; k < keys; ++k)
    for (int c = 0; c < 3; ++c) root[3 * k + c] = m.root_positions[frame(k)][c];
  add_channel(anim, input, buf.add(root, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 0, false), "LINEAR", 0,
              "translation");
  for (int j = 0; j < J; ++j) {
    std::vector<float> rot(4 * keys);
    Eigen::Quaternionf prev;
    for (int k = 0; k < keys; ++k) {
      prev = aligned(m.rotation(frame(k), j), k ? &prev : nullptr);
      for (int c = 0; c < 4; ++c) rot[4 * k + c] = prev.coeffs()[c];  // Eigen stores x, y, z, w
    }
    add_channel(anim, input, buf.add(rot, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, 0, false), "LINEAR", j,
                "rotation");
  }
  return anim;
}

void add_body(tinygltf::Model& model, BufferBuilder& buf, const Skeleton& s, const BodyMesh& body) {
  const int J = s.joints();
  tinygltf::Mesh mesh;
  mesh.name = "body";
  for (const BodyPart& part : body.parts) {
    tinygltf::Material mat;
    static const char* names[] = {"left", "centre", "right"};
    mat.name = names[static_cast<int>(part.side)];
    const auto rgb = side_colour(part.side);
    mat.pbrMetallicRoughness.baseColorFactor = {rgb[0], rgb[1], rgb[2], 1.0};
    mat.pbrMetallicRoughness.metallicFactor = 0.0;
    mat.pbrMetallicRoughness.roughnessFactor = 0.7;
    model.materials.push_back(mat);

    std::vector<float> pos, nrm, weights;
    for (size_t v = 0; v < part.positions.size(); ++v)
      for (int c = 0; c < 3; ++c) {
        pos.push_back(part.positions[v][c]);
        nrm.push_back(part.normals[v][c]);
      }
    for (size_t v = 0; v < part.positions.size(); ++v) weights.insert(weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.material = static_cast<int>(model.materials.size()) - 1;
    prim.attributes["POSITION"] = buf.add(pos, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
    prim.attributes["NORMAL"] = buf.add(nrm, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    if (J <= 256) {
      std::vector<std::uint8_t> jt;
      for (int jj : part.joints) jt.insert(jt.end(), {std::uint8_t(jj), 0, 0, 0});
      prim.attributes["JOINTS_0"] = buf.add(jt, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    } else {
      std::vector<std::uint16_t> jt;
      for (int jj : part.joints) jt.insert(jt.end(), {std::uint16_t(jj), 0, 0, 0});
      prim.attributes["JOINTS_0"] = buf.add(jt, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    }
    prim.attributes["WEIGHTS_0"] = buf.add(weights, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    if (part.positions.size() <= 65535) {
      std::vector<std::uint16_t> idx(part.indices.begin(), part.indices.end());
      prim.indices = buf.add(idx, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, false);
    } else {
      prim.indices = buf.add(part.indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, false);
    }
    mesh.primitives.push_back(prim);
  }
  model.meshes.push_back(mesh);
}

tinygltf::Value asset_extras(const Motion& m, const GltfOptions& o) {
  tinygltf::Value::Object extras;
  if (!o.song.empty()) extras["song"] = tinygltf::Value(o.song);
  if (o.tempo_bpm > 0) extras["tempo_bpm"] = tinygltf::Value(o.tempo_bpm);
  extras["fps"] = tinygltf::Value(double(m.fps));
  tinygltf::Value::Array beats;
  for (double b : m.beats) beats.emplace_back(b);
  extras["beats"] = tinygltf::Value(std::move(beats));
  extras["sampling"] = tinygltf::Value(std::string(sampling_name(o.sampling)));
  return tinygltf::Value(std::move(extras));
}

tinygltf::Model build_model(const Motion& m, const GltfOptions& o) {
  check_animation_input(m, o, "glTF export");
  const Skeleton& s = m.skeleton;
  const int J = s.joints();
  const BodyMesh body = make_body_mesh(s);
  tinygltf::Model model;
  BufferBuilder buf(model);
  model.asset.version = "2.0";
  model.asset.generator = o.generator;
  model.asset.extras = asset_extras(m, o);

  for (int j = 0; j < J; ++j) {
    tinygltf::Node node;
    node.name = s.names[j];
    const Eigen::Vector3f t = j == 0 ? body.bind_root : s.offsets[j];
    node.translation = {t.x(), t.y(), t.z()};
    model.nodes.push_back(node);
  }
  for (int j = 1; j < J; ++j) model.nodes[s.parents[j]].children.push_back(j);

  // Joint world transforms in the bind pose are pure translations (rest rotations are
  // identity), so each inverse bind matrix is the opposite translation (column-major).
  std::vector<float> ibm;
  for (int j = 0; j < J; ++j) {
    const Eigen::Vector3f& p = body.bind_positions[j];
    ibm.insert(ibm.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -p.x(), -p.y(), -p.z(), 1});
  }
  tinygltf::Skin skin;
  skin.name = "skeleton";
  for (int j = 0; j < J; ++j) skin.joints.push_back(j);
  skin.skeleton = 0;
  skin.inverseBindMatrices = buf.add(ibm, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, 0, false);
  model.skins.push_back(skin);

  add_body(model, buf, s, body);
  tinygltf::Node body_node;
  body_node.name = "body";
  body_node.mesh = 0;
  body_node.skin = 0;
  model.nodes.push_back(body_node);

  model.animations.push_back(build_animation(buf, m, o));

  tinygltf::Scene scene;
  scene.name = "dance";
  scene.nodes = {0, J};
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  model.buffers[0].name = "dance";
  return model;
}

// RFC 3986 percent-encoding of a file name for a relative URI.
std::string uri_encode(const std::string& name) {
  std::string out;
  for (unsigned char c : name) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~') {
      out += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      out += hex;
    }
  }
  return out;
}

}  // namespace

Sampling parse_sampling(const std::string& name) {
  if (name == "linear") return Sampling::linear;
  if (name == "curves") return Sampling::curves;
  throw std::runtime_error("unknown sampling '" + name + "' (want linear or curves)");
}

const char* sampling_name(Sampling sampling) { return sampling == Sampling::curves ? "curves" : "linear"; }

std::string glb_bytes(const Motion& motion, const GltfOptions& options, const std::string& what) {
  tinygltf::Model model = build_model(motion, options);
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&model, out, false, true))
    throw std::runtime_error("cannot write '" + what + "': tinygltf failed to serialise the model");
  return out.str();
}

void write_gltf(const std::string& path, const Motion& motion, const GltfOptions& options) {
  const std::string ext = core::lower_extension(path);
  if (ext != ".glb" && ext != ".gltf")
    throw std::runtime_error("cannot write '" + path + "': a glTF file name ends in .glb or .gltf");
  if (ext == ".glb") return core::write_files_atomically({{path, glb_bytes(motion, options, path)}});
  tinygltf::Model model = build_model(motion, options);
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  // tinygltf's stream writer embeds buffers as base64; a .gltf gets its buffer as a .bin
  // beside it instead, referenced by a relative URI added to the serialised JSON.
  std::vector<unsigned char> bin = std::move(model.buffers[0].data);
  model.buffers.clear();
  if (!writer.WriteGltfSceneToStream(&model, out, true, false))
    throw std::runtime_error("cannot write '" + path + "': tinygltf failed to serialise the model");
  const std::filesystem::path p(path);
  const std::filesystem::path bin_path = std::filesystem::path(p).replace_extension(".bin");
  nlohmann::json json = nlohmann::json::parse(out.str());
  json["buffers"] = nlohmann::json::array(
      {{{"name", "dance"}, {"byteLength", bin.size()}, {"uri", uri_encode(bin_path.filename().string())}}});
  core::write_files_atomically({{bin_path.string(), std::string(bin.begin(), bin.end())}, {path, json.dump(2) + "\n"}});
}

}  // namespace dancenet::exporter
