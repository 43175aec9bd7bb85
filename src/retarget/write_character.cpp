// write_character: the character's own JSON and binary chunk, with the dance appended.
#include "dancenet/retarget/write_character.hpp"

#include "dancenet/core/atomic_file.hpp"
#include "dancenet/core/text.hpp"

#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace dancenet::retarget {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string extension(const std::string& path) { return core::to_lower(fs::path(path).extension().string()); }

void append_floats(std::string& blob, const float* v, size_t n) {
  const size_t at = blob.size();
  blob.resize(at + n * sizeof(float));
  std::memcpy(blob.data() + at, v, n * sizeof(float));
}

void pad(std::string& s, char with) {
  while (s.size() % 4) s.push_back(with);
}

void put_u32(std::string& s, uint32_t v) {
  char b[4];
  std::memcpy(b, &v, 4);
  s.append(b, 4);
}

// URIs of external files, relative to the character's folder, made relative to the output's.
void rebase_uris(json& doc, const fs::path& from, const fs::path& to) {
  if (fs::weakly_canonical(from) == fs::weakly_canonical(to)) return;
  for (const char* list : {"buffers", "images"}) {
    if (!doc.contains(list) || !doc[list].is_array()) continue;
    for (json& item : doc[list]) {
      if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
      const std::string uri = item["uri"];
      if (uri.rfind("data:", 0) == 0 || uri.find("://") != std::string::npos || fs::path(uri).is_absolute()) continue;
      item["uri"] = fs::weakly_canonical(from / uri).lexically_relative(fs::weakly_canonical(to)).generic_string();
    }
  }
}

// Index of a new accessor over [offset, offset + count·width floats) of bufferView `view`.
int add_accessor(json& doc, int view, size_t offset, int count, const char* type) {
  json a = {{"bufferView", view}, {"byteOffset", offset}, {"componentType", 5126}, {"count", count}, {"type", type}};
  doc["accessors"].push_back(a);
  return static_cast<int>(doc["accessors"].size()) - 1;
}

// The animated nodes must carry TRS, not a matrix (glTF forbids animating a matrix node).
void use_trs(json& node, const RestTransform& r) {
  if (!node.contains("matrix")) return;
  node.erase("matrix");
  node["translation"] = {r.translation.x(), r.translation.y(), r.translation.z()};
  node["rotation"] = {r.rotation.x(), r.rotation.y(), r.rotation.z(), r.rotation.w()};
  node["scale"] = {r.scale, r.scale, r.scale};
}

}  // namespace

void check_character_output(const std::string& path) {
  const std::string ext = extension(path);
  if (ext != ".glb" && ext != ".gltf" && ext != ".vrm")
    throw std::runtime_error(path + ": a character is written as .glb, .gltf or .vrm, not '" + ext + "'");
  const fs::path dir = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
  if (!fs::is_directory(dir)) throw std::runtime_error(path + ": folder " + dir.string() + " does not exist");
}

void write_character(const std::string& path, const Character& c, const CharacterAnimation& a, const std::string& name) {
  check_character_output(path);
  const bool binary = extension(path) != ".gltf";
  json doc = c.document;
  for (const char* list : {"buffers", "bufferViews", "accessors", "animations"})
    if (!doc.contains(list) || !doc[list].is_array()) doc[list] = json::array();
  for (const json& anim : doc["animations"])
    if (anim.is_object() && anim.value("name", "") == name)
      throw std::runtime_error(path + ": " + c.path + " already has an animation named '" + name + "'; choose another name");
  rebase_uris(doc, fs::absolute(c.path).parent_path(), fs::absolute(path).parent_path());

  // The keys: times, then per node its rotations, then the root's translations.
  const int T = a.frames, M = static_cast<int>(a.nodes.size());
  std::string keys;
  std::vector<float> times(T);
  for (int t = 0; t < T; ++t) times[t] = float(t / double(a.fps));
  append_floats(keys, times.data(), T);
  std::vector<float> track(size_t(T) * 4);
  std::vector<size_t> rotation_at(M);
  for (int i = 0; i < M; ++i) {
    for (int t = 0; t < T; ++t) std::memcpy(&track[size_t(t) * 4], a.rotations[size_t(t) * M + i].coeffs().data(), 4 * sizeof(float));
    rotation_at[i] = keys.size();
    append_floats(keys, track.data(), size_t(T) * 4);
  }
  const size_t translation_at = keys.size();
  for (int t = 0; t < T; ++t) append_floats(keys, a.root_translations[t].data(), 3);

  // Which buffer takes them: the GLB's BIN buffer (0, no uri) when there is one, else a new one.
  const bool has_bin = c.binary && !doc["buffers"].empty() && doc["buffers"][0].is_object() && !doc["buffers"][0].contains("uri");
  std::string blob = has_bin ? c.bin : std::string();
  pad(blob, '\0');
  const size_t offset = blob.size();
  blob += keys;
  int buffer = 0;
  if (!has_bin) {
    if (binary) {  // a GLB's BIN chunk must be buffer 0
      doc["buffers"].insert(doc["buffers"].begin(), json::object());
      for (json& view : doc["bufferViews"])
        if (view.is_object() && view.contains("buffer") && view["buffer"].is_number_integer()) view["buffer"] = view["buffer"].get<int>() + 1;
    } else {
      doc["buffers"].push_back(json::object());
      buffer = static_cast<int>(doc["buffers"].size()) - 1;
    }
  }
  // <stem>.bin, unless the file already refers to a file of that name (writing over it would
  // lose that buffer or image): then <stem>_dance.bin, <stem>_dance2.bin, ...
  auto referenced = [&](const std::string& name) {
    for (const char* list : {"buffers", "images"})
      if (doc.contains(list) && doc[list].is_array())
        for (const json& item : doc[list])
          if (item.is_object() && item.value("uri", "") == name) return true;
    return false;
  };
  std::string bin_name = fs::path(path).stem().string() + ".bin";
  for (int k = 1; referenced(bin_name); ++k)
    bin_name = fs::path(path).stem().string() + "_dance" + (k > 1 ? std::to_string(k) : "") + ".bin";
  doc["buffers"][buffer]["byteLength"] = blob.size();
  if (!binary) doc["buffers"][buffer]["uri"] = bin_name;

  doc["bufferViews"].push_back({{"buffer", buffer}, {"byteOffset", offset}, {"byteLength", keys.size()}});
  const int view = static_cast<int>(doc["bufferViews"].size()) - 1;
  const int input = add_accessor(doc, view, 0, T, "SCALAR");
  doc["accessors"][input]["min"] = {times.front()};
  doc["accessors"][input]["max"] = {times.back()};
  json anim = {{"name", name}, {"channels", json::array()}, {"samplers", json::array()}};
  auto channel = [&](int node, const char* target, int output) {
    anim["samplers"].push_back({{"input", input}, {"output", output}, {"interpolation", "LINEAR"}});
    anim["channels"].push_back({{"sampler", anim["samplers"].size() - 1}, {"target", {{"node", node}, {"path", target}}}});
    use_trs(doc["nodes"][node], c.rest[node]);
  };
  for (int i = 0; i < M; ++i) channel(a.nodes[i], "rotation", add_accessor(doc, view, rotation_at[i], T, "VEC4"));
  channel(a.root_node, "translation", add_accessor(doc, view, translation_at, T, "VEC3"));
  doc["animations"].push_back(anim);

  std::string text = doc.dump();
  if (!binary) {
    core::write_files_atomically({{(fs::path(path).parent_path() / bin_name).string(), blob}, {path, text}});
    return;
  }
  pad(text, ' ');
  pad(blob, '\0');
  std::string glb = "glTF";
  put_u32(glb, 2);
  put_u32(glb, static_cast<uint32_t>(12 + 8 + text.size() + 8 + blob.size()));
  put_u32(glb, static_cast<uint32_t>(text.size()));
  put_u32(glb, 0x4E4F534Au);
  glb += text;
  put_u32(glb, static_cast<uint32_t>(blob.size()));
  put_u32(glb, 0x004E4942u);
  glb += blob;
  core::write_file_atomically(path, glb);
}

}  // namespace dancenet::retarget
