// Reading the clip catalogue and loading a clip corrected by it (see mocap_clips.hpp).
#include "dancenet/data/mocap_clips.hpp"

#include "dancenet/core/json_file.hpp"
#include "dancenet/core/resources.hpp"
#include "dancenet/data/retarget.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/pose.hpp"

#include <filesystem>
#include <stdexcept>

namespace dancenet::data {

namespace fs = std::filesystem;

std::vector<ClipInfo> read_clip_catalogue(const std::string& dir) {
  const fs::path path = fs::path(dir) / "clips.json";
  if (!fs::exists(path)) return {};
  const nlohmann::json j = core::read_json_file(path.string(), "clip catalogue");
  const std::string where = path.string() + ": ";
  if (!j.is_object() || j.value("format", "") != "dancenet-mocap-clips")
    throw std::runtime_error(where + "not a dancenet-mocap-clips catalogue");
  if (!j.contains("clips") || !j["clips"].is_array()) throw std::runtime_error(where + "missing 'clips' list");
  std::vector<ClipInfo> out;
  for (const auto& c : j["clips"]) {
    ClipInfo info;
    try {
      info.file = c.at("file").get<std::string>();
      info.fps = c.at("fps").get<float>();
      info.first_frame = c.value("first_frame", 0);
      info.licence = c.at("licence").get<std::string>();
      info.dance = c.value("dance", "");
      info.defects = c.value("defects", "");
      if (c.contains("styles")) info.styles = c.at("styles").get<std::map<std::string, float>>();
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(where + "clip " + std::to_string(out.size()) + ": " + e.what());
    }
    if (!(info.fps >= 1 && info.fps <= 1000))
      throw std::runtime_error(where + info.file + ": fps " + std::to_string(info.fps) + " is outside 1..1000");
    for (const auto& [style, w] : info.styles)
      if (!(w >= 0 && w <= 1)) throw std::runtime_error(where + info.file + ": style weight of '" + style + "' is outside 0..1");
    if (info.first_frame < 0) throw std::runtime_error(where + info.file + ": negative first_frame");
    if (!fs::is_regular_file(fs::path(dir) / info.file)) throw std::runtime_error(where + info.file + ": file missing");
    out.push_back(info);
  }
  return out;
}

motion::Motion load_clip(const std::string& dir, const ClipInfo& clip) {
  const std::string path = (fs::path(dir) / clip.file).string();
  motion::Motion m = motion::read_motion(path);
  if (clip.first_frame >= m.frames())
    throw std::runtime_error(path + ": first_frame " + std::to_string(clip.first_frame) + " leaves no frames");
  m = motion::slice_frames(m, clip.first_frame, m.frames() - clip.first_frame);
  m.fps = clip.fps;
  return retarget_to_smpl(m, path);
}

std::string shipped_clip_dir() { return core::resource_path("data/mocap"); }

}  // namespace dancenet::data
