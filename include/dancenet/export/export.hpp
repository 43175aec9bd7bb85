// One entry point for writing a dance to any output format, chosen by the file extension:
//   .glb / .gltf  glTF 2.0 (gltf.hpp: skeleton, skin, capsule body, animation)
//   .bvh          BVH of the motion's skeleton (motion::write_bvh)
//   .json         docs/design.md's JSON motion (motion::write_motion_json)
//   .png          a contact sheet of poses (preview.hpp)
// Every writer is atomic (temp file + rename) and throws std::runtime_error with a one-line
// message naming the path on failure.
#pragma once

#include "dancenet/export/gltf.hpp"
#include "dancenet/export/preview.hpp"
#include "dancenet/motion/motion.hpp"

#include <string>

namespace dancenet::exporter {

struct ExportOptions {
  GltfOptions gltf;        // .glb / .gltf only
  PreviewOptions preview;  // .png only
};

// The formats export_motion accepts, for help texts: ".glb, .gltf, .bvh, .json, .png".
const char* export_formats();

// Writes `motion` to `path` in the format its extension names (case-insensitive). Throws
// std::runtime_error for an unknown extension (listing the known ones) or a failed write.
void export_motion(const std::string& path, const motion::Motion& motion, const ExportOptions& options = {});

}  // namespace dancenet::exporter
