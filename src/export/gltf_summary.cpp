// Reading a glTF file back (any producer) for `dancenet info`: joints, animation length,
// keys, interpolation, mesh size and the asset's extras.
#include "dancenet/export/gltf.hpp"

#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <set>
#include <stdexcept>

namespace dancenet::exporter {
namespace {

nlohmann::json to_json(const tinygltf::Value& v) {
  if (v.IsBool()) return v.Get<bool>();
  if (v.IsInt()) return v.GetNumberAsInt();
  if (v.IsNumber()) return v.GetNumberAsDouble();
  if (v.IsString()) return v.Get<std::string>();
  if (v.IsArray()) {
    nlohmann::json a = nlohmann::json::array();
    for (size_t i = 0; i < v.ArrayLen(); ++i) a.push_back(to_json(v.Get(static_cast<int>(i))));
    return a;
  }
  if (v.IsObject()) {
    nlohmann::json o = nlohmann::json::object();
    for (const auto& key : v.Keys()) o[key] = to_json(v.Get(key));
    return o;
  }
  return nullptr;
}

bool is_glb(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path + "': no such file or no permission");
  char magic[4] = {};
  in.read(magic, 4);
  return in.gcount() == 4 && std::string(magic, 4) == "glTF";
}

}  // namespace

GltfSummary summarize_gltf(const std::string& path) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  const bool ok = is_glb(path) ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                               : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  if (!ok) {
    err.erase(std::remove(err.begin(), err.end(), '\n'), err.end());
    throw std::runtime_error("cannot read '" + path + "' as glTF: " + (err.empty() ? "parse error" : err));
  }
  GltfSummary s;
  s.generator = model.asset.generator;
  if (!model.skins.empty())
    for (int node : model.skins[0].joints)
      s.joints.push_back(node >= 0 && node < int(model.nodes.size()) ? model.nodes[node].name : "?");
  s.animations = static_cast<int>(model.animations.size());
  std::set<std::string> interpolations;
  if (!model.animations.empty()) {
    const auto& anim = model.animations[0];
    s.channels = static_cast<int>(anim.channels.size());
    for (const auto& sampler : anim.samplers) {
      interpolations.insert(sampler.interpolation.empty() ? "LINEAR" : sampler.interpolation);
      if (sampler.input < 0 || sampler.input >= int(model.accessors.size())) continue;
      const auto& input = model.accessors[sampler.input];
      s.keys = std::max(s.keys, static_cast<int>(input.count));
      if (!input.maxValues.empty()) s.duration_s = std::max(s.duration_s, input.maxValues[0]);
    }
  }
  s.interpolations.assign(interpolations.begin(), interpolations.end());
  s.meshes = static_cast<int>(model.meshes.size());
  for (const auto& mesh : model.meshes)
    for (const auto& prim : mesh.primitives) {
      auto pos = prim.attributes.find("POSITION");
      if (pos != prim.attributes.end() && pos->second >= 0 && pos->second < int(model.accessors.size()))
        s.vertices += static_cast<int>(model.accessors[pos->second].count);
      if (prim.indices >= 0 && prim.indices < int(model.accessors.size()))
        s.triangles += static_cast<int>(model.accessors[prim.indices].count / 3);
    }
  if (model.asset.extras.IsObject()) s.extras_json = to_json(model.asset.extras).dump();
  return s;
}

}  // namespace dancenet::exporter
