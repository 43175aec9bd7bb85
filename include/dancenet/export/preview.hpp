// Previews of a dance without a 3D viewer: a PNG contact sheet of poses drawn by the
// software renderer (render.hpp: capsule body, floor, shadow, 2×2 supersampling).
//
// Orthographic, the camera of render.hpp's View (front, swung `yaw_degrees` toward the
// character's left, raised `elevation_degrees`), the same scale in every tile, each tile
// centred on the pelvis of its frame, so a viewer facing the character sees its left side
// (red) on the image's right.
#pragma once

#include "dancenet/export/png.hpp"
#include "dancenet/motion/motion.hpp"

#include <string>
#include <vector>

namespace dancenet::exporter {

struct PreviewOptions {
  int tile_width = 240, tile_height = 320;  // pixels per pose
  int columns = 4;                          // tiles per row
  int poses = 8;                            // evenly spaced frames, first and last included
  std::vector<int> frames;                  // explicit frame indices instead of `poses`
  float yaw_degrees = 25;                   // camera azimuth from the front
  float elevation_degrees = 10;             // camera height angle
  float metres_high = 2.3f;                 // world height a tile shows
};

// Renders the sheet. Throws std::runtime_error on a bad motion (motion::validate_motion),
// sizes outside 16..4096 pixels, or frame indices outside the motion.
Image render_preview(const motion::Motion& motion, const PreviewOptions& options = {});

// render_preview, written as PNG to `path`, atomically (core::write_files_atomically).
void write_preview_png(const std::string& path, const motion::Motion& motion, const PreviewOptions& options = {});

}  // namespace dancenet::exporter
