// load_character: tinygltf checks the file; the node tree, rest transforms and skin come
// from its model, the JSON and BIN chunk are kept for writing the file back.
#include "dancenet/retarget/character.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace dancenet::retarget {
namespace {

// Images are never decoded: retargeting does not look at them and writes their bytes back
// as they were.
bool keep_image_undecoded(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                          void*) {
  return true;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the character file");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty()) throw std::runtime_error(path + ": empty file");
  if (bytes.size() > (size_t(1) << 31)) throw std::runtime_error(path + ": larger than 2 GiB");
  return bytes;
}

uint32_t u32(const std::string& b, size_t at) {
  uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

// The JSON and BIN chunks of a GLB container (tinygltf has accepted it, so they are there;
// the bounds are checked again all the same).
void split_glb(const std::string& bytes, const std::string& path, std::string& json, std::string& bin) {
  auto bad = [&] { return std::runtime_error(path + ": truncated or corrupt GLB container"); };
  if (bytes.size() < 20) throw bad();
  const size_t length = std::min<size_t>(u32(bytes, 8), bytes.size());
  const size_t json_len = u32(bytes, 12);
  if (u32(bytes, 16) != 0x4E4F534Au || 20 + json_len > length) throw bad();
  json = bytes.substr(20, json_len);
  const size_t at = (20 + json_len + 3) & ~size_t(3);
  if (at + 8 <= length && u32(bytes, at + 4) == 0x004E4942u) {
    const size_t bin_len = u32(bytes, at);
    if (at + 8 + bin_len > length) throw bad();
    bin = bytes.substr(at + 8, bin_len);
  }
}

RestTransform rest_of(const tinygltf::Node& n, const std::string& path) {
  RestTransform r;
  Eigen::Vector3d s(1, 1, 1);
  if (n.matrix.size() == 16) {
    Eigen::Matrix4d m;
    for (int i = 0; i < 16; ++i) m(i % 4, i / 4) = n.matrix[i];  // column-major
    const Eigen::Matrix3d a = m.block<3, 3>(0, 0);
    s = Eigen::Vector3d(a.col(0).norm(), a.col(1).norm(), a.col(2).norm());
    Eigen::Matrix3d rot = a;
    for (int c = 0; c < 3; ++c) rot.col(c) /= std::max(s[c], 1e-12);
    if (rot.determinant() < 0) throw std::runtime_error(path + ": node '" + n.name + "' has a mirroring matrix, which cannot be animated");
    r.translation = m.block<3, 1>(0, 3).cast<float>();
    r.rotation = Eigen::Quaternionf(Eigen::Matrix3f(rot.cast<float>())).normalized();
  } else {
    if (n.translation.size() == 3) r.translation = Eigen::Vector3d(n.translation[0], n.translation[1], n.translation[2]).cast<float>();
    if (n.rotation.size() == 4) r.rotation = Eigen::Quaternionf(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]), float(n.rotation[2]));
    if (n.scale.size() == 3) s = Eigen::Vector3d(n.scale[0], n.scale[1], n.scale[2]);
  }
  r.scale = float((s[0] + s[1] + s[2]) / 3);
  const float qn = r.rotation.norm();
  if (!r.translation.allFinite() || !std::isfinite(qn) || qn < 1e-6f || !std::isfinite(r.scale) || r.scale <= 1e-9f)
    throw std::runtime_error(path + ": node '" + n.name + "' has a non-finite or degenerate transform");
  r.rotation.normalize();
  return r;
}

}  // namespace

Character load_character(const std::string& path) {
  const std::string bytes = read_all(path);
  Character c;
  c.path = path;
  c.binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;

  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(keep_image_undecoded, nullptr);
  std::string err, warn;
  const std::string base = std::filesystem::absolute(path).parent_path().string();
  const bool ok = c.binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                         static_cast<unsigned>(bytes.size()), base)
                           : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned>(bytes.size()), base);
  if (!ok) {
    std::replace(err.begin(), err.end(), '\n', ' ');
    throw std::runtime_error(path + ": not a valid glTF file: " + (err.empty() ? "parse error" : err));
  }
  std::string json_text = bytes;
  if (c.binary) split_glb(bytes, path, json_text, c.bin);
  try {
    c.document = nlohmann::json::parse(json_text);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
  if (!c.document.is_object()) throw std::runtime_error(path + ": the glTF JSON is not an object");

  const int N = static_cast<int>(model.nodes.size());
  c.animations = static_cast<int>(model.animations.size());
  c.names.resize(N);
  c.parents.assign(N, -1);
  c.rest.resize(N);
  for (int n = 0; n < N; ++n) {
    c.names[n] = model.nodes[n].name.empty() ? "node" + std::to_string(n) : model.nodes[n].name;
    c.rest[n] = rest_of(model.nodes[n], path);
    for (int child : model.nodes[n].children) {
      if (child < 0 || child >= N || child == n || c.parents[child] >= 0)
        throw std::runtime_error(path + ": node '" + c.names[n] + "' has an invalid or shared child");
      c.parents[child] = n;
    }
  }
  // Parents before children; a cycle leaves nodes unvisited.
  std::vector<std::vector<int>> kids(N);
  for (int n = 0; n < N; ++n)
    if (c.parents[n] >= 0) kids[c.parents[n]].push_back(n);
  for (int n = 0; n < N; ++n)
    if (c.parents[n] < 0) c.order.push_back(n);
  for (size_t i = 0; i < c.order.size(); ++i)
    for (int k : kids[c.order[i]]) c.order.push_back(k);
  if (int(c.order.size()) != N) throw std::runtime_error(path + ": the node tree has a cycle");

  c.world_position.resize(N);
  c.world_rotation.resize(N);
  c.world_scale.resize(N);
  for (int n : c.order) {
    const RestTransform& r = c.rest[n];
    const int p = c.parents[n];
    c.world_rotation[n] = p < 0 ? r.rotation : (c.world_rotation[p] * r.rotation).normalized();
    c.world_scale[n] = p < 0 ? r.scale : c.world_scale[p] * r.scale;
    c.world_position[n] = p < 0 ? r.translation : Eigen::Vector3f(c.world_position[p] + c.world_scale[p] * (c.world_rotation[p] * r.translation));
  }

  if (model.skins.empty()) throw std::runtime_error(path + ": has no skin: the character must be a rigged (skinned) mesh");
  const auto skin = std::max_element(model.skins.begin(), model.skins.end(),
                                     [](const tinygltf::Skin& a, const tinygltf::Skin& b) { return a.joints.size() < b.joints.size(); });
  for (int j : skin->joints) {
    if (j < 0 || j >= N) throw std::runtime_error(path + ": the skin names a node that does not exist");
    c.joints.push_back(j);
  }
  if (c.joints.empty()) throw std::runtime_error(path + ": has no skin: its skin has no joints");
  return c;
}

}  // namespace dancenet::retarget
