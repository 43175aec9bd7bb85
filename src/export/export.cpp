// export_motion: the extension picks the writer.
#include "dancenet/export/export.hpp"

#include "dancenet/core/text.hpp"
#include "dancenet/export/fbx.hpp"
#include "dancenet/export/player.hpp"
#include "dancenet/motion/formats.hpp"

#include <filesystem>
#include <stdexcept>

namespace dancenet::exporter {

const char* export_formats() { return ".glb, .gltf, .fbx, .bvh, .json, .png, .html, .mp4, .gif"; }

namespace {

bool is_gltf(const std::string& ext) { return ext == ".glb" || ext == ".gltf"; }
// The formats that carry animation curves (gltf.sampling applies to them).
bool has_curves(const std::string& ext) { return is_gltf(ext) || ext == ".fbx"; }
bool is_video(const std::string& ext) { return ext == ".mp4" || ext == ".gif"; }

}  // namespace

void check_export(const std::string& path, const ExportOptions& options) {
  const std::string ext = core::lower_extension(path);
  if (!has_curves(ext) && !is_video(ext) && ext != ".bvh" && ext != ".json" && ext != ".png" && ext != ".html")
    throw std::runtime_error("cannot write '" + path + "': unknown output format '" + ext + "' (want one of " +
                             export_formats() + ")");
  if (ext == ".html") {
    if (options.player.music.empty())
      throw std::runtime_error("cannot write '" + path + "': the web player needs the song (the music file the dance is for)");
    check_player(path);
  }
  if (is_video(ext)) check_video(path, options.video);
  // BVH, JSON, PNG, the web player and video hold frames only; writing them would quietly drop the curves asked for.
  if (!has_curves(ext) && options.gltf.sampling != Sampling::linear)
    throw std::runtime_error("cannot write '" + path + "': sampling '" + sampling_name(options.gltf.sampling) +
                             "' applies to .glb, .gltf and .fbx only, not to " + ext);
}

void export_motion(const std::string& path, const motion::Motion& motion, const ExportOptions& options) {
  check_export(path, options);
  const std::string ext = core::lower_extension(path);
  if (has_curves(ext)) {
    auto write = [&](const GltfOptions& o) { return is_gltf(ext) ? write_gltf(path, motion, o) : write_fbx(path, motion, o); };
    if (options.gltf.sampling != Sampling::curves || options.gltf.tracks || !options.curves) return write(options.gltf);
    const MotionTracks tracks = tracks_from_curves(*options.curves, motion.skeleton.joints());
    GltfOptions gltf = options.gltf;
    gltf.tracks = &tracks;
    return write(gltf);
  }
  if (ext == ".bvh") return motion::write_bvh(path, motion);
  if (ext == ".json") return motion::write_motion_json(path, motion, options.curves, options.gltf.song, options.bars);
  if (ext == ".html") return write_player(path, {{"dance", &motion}}, options.player);
  if (is_video(ext)) return write_video(path, motion, options.video);
  write_preview_png(path, motion, options.preview);
}

}  // namespace dancenet::exporter
