// Previews of a dance without a 3D viewer: the procedural body (body_mesh.hpp) posed by
// forward kinematics and drawn by a small software rasteriser (z-buffer, Lambert shading,
// 2×2 supersampling) into a PNG contact sheet of poses.
//
// The camera faces the character's front (the SMPL body faces +z), swung `yaw_degrees`
// toward +x (the character's left) and raised `elevation_degrees`; orthographic, the same
// scale in every tile, each tile centred on the pelvis of its frame, a floor at y = 0. Left body parts are warm red, right ones blue, the centre grey
// (side_colour), so a viewer facing the character sees its left side on the image's right.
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
