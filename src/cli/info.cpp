// `dancenet info FILE`: what a file holds. glTF (.glb/.gltf): joints, animation length,
// keys, interpolation, mesh size and asset extras; motion files (.bvh/.json/.pkl): joints,
// frames, fps, duration, beats. Checkpoints join at integration.
#include "cli/command.hpp"
#include "dancenet/core/text.hpp"

#include "dancenet/export/gltf.hpp"
#include "dancenet/motion/formats.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace dancenet::cli {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

nlohmann::json gltf_info(const std::string& path) {
  const exporter::GltfSummary s = exporter::summarize_gltf(path);
  nlohmann::json j = {{"file", path},
                      {"kind", "gltf"},
                      {"generator", s.generator},
                      {"joints", s.joints},
                      {"animations", s.animations},
                      {"channels", s.channels},
                      {"keys", s.keys},
                      {"duration_s", s.duration_s},
                      {"interpolation", s.interpolations},
                      {"meshes", s.meshes},
                      {"vertices", s.vertices},
                      {"triangles", s.triangles}};
  j["extras"] = s.extras_json.empty() ? nlohmann::json(nullptr) : nlohmann::json::parse(s.extras_json);
  return j;
}

nlohmann::json motion_info(const std::string& path) {
  const motion::Motion m = motion::read_motion(path);
  return {{"file", path},          {"kind", "motion"},        {"joints", m.skeleton.names},
          {"frames", m.frames()},  {"fps", m.fps},            {"duration_s", m.duration()},
          {"beats", m.beats.size()}};
}

void print_text(const nlohmann::json& j) {
  std::printf("%-12s %s\n", "file", j["file"].get<std::string>().c_str());
  const auto joints = j["joints"].get<std::vector<std::string>>();
  if (j["kind"] == "gltf") {
    std::printf("%-12s glTF 2.0, generator '%s'\n", "format", j["generator"].get<std::string>().c_str());
    std::printf("%-12s %zu: %s\n", "joints", joints.size(), joined(joints).c_str());
    std::printf("%-12s %d animation(s); the first: %d channels, %d keys (most per channel), %.3f s, %s\n", "animation",
                j["animations"].get<int>(), j["channels"].get<int>(), j["keys"].get<int>(), j["duration_s"].get<double>(),
                joined(j["interpolation"].get<std::vector<std::string>>()).c_str());
    std::printf("%-12s %d mesh(es), %d vertices, %d triangles\n", "mesh", j["meshes"].get<int>(), j["vertices"].get<int>(),
                j["triangles"].get<int>());
    if (!j["extras"].is_null()) std::printf("%-12s %s\n", "extras", j["extras"].dump().c_str());
  } else {
    std::printf("%-12s motion\n", "format");
    std::printf("%-12s %zu: %s\n", "joints", joints.size(), joined(joints).c_str());
    std::printf("%-12s %d at %g fps, %.3f s, %zu beats\n", "frames", j["frames"].get<int>(), j["fps"].get<double>(),
                j["duration_s"].get<double>(), j["beats"].get<size_t>());
  }
}

const Command command{
    "info", "Print what a file holds (glTF, motion)", kInfo, [](CLI::App& sub) -> Runner {
      auto file = std::make_shared<std::string>();
      auto json = std::make_shared<bool>(false);
      sub.add_option("file", *file, "A .glb/.gltf, or a motion file (.bvh, .json, .pkl)")->required();
      sub.add_flag("--json", *json, "Print one JSON object");
      return [=] {
        const std::string ext = core::lower_extension(*file);
        nlohmann::json j;
        if (ext == ".glb" || ext == ".gltf") {
          j = gltf_info(*file);
        } else if (ext == ".bvh" || ext == ".json" || ext == ".pkl") {
          j = motion_info(*file);
        } else {
          throw std::runtime_error("info: cannot tell what '" + *file + "' is (want .glb, .gltf, .bvh, .json or .pkl)");
        }
        if (*json) {
          std::printf("%s\n", j.dump().c_str());
        } else {
          print_text(j);
        }
        return 0;
      };
    }};

}  // namespace
}  // namespace dancenet::cli
