// export_motion: the extension picks the writer.
#include "dancenet/export/export.hpp"

#include "dancenet/core/text.hpp"
#include "dancenet/motion/formats.hpp"

#include <filesystem>
#include <stdexcept>

namespace dancenet::exporter {

const char* export_formats() { return ".glb, .gltf, .bvh, .json, .png"; }

void export_motion(const std::string& path, const motion::Motion& motion, const ExportOptions& options) {
  const std::string ext = core::lower_extension(path);
  if (ext == ".glb" || ext == ".gltf") return write_gltf(path, motion, options.gltf);
  if (ext == ".bvh") return motion::write_bvh(path, motion);
  if (ext == ".json") return motion::write_motion_json(path, motion);
  if (ext == ".png") return write_preview_png(path, motion, options.preview);
  throw std::runtime_error("cannot write '" + path + "': unknown output format '" + ext + "' (want one of " +
                           export_formats() + ")");
}

}  // namespace dancenet::exporter
