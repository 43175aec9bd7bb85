// The contact sheet: one render.hpp image per pose, centred on its pelvis, tiled.
#include "dancenet/export/preview.hpp"

#include "dancenet/core/atomic_file.hpp"
#include "dancenet/export/render.hpp"
#include "dancenet/motion/formats.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dancenet::exporter {

Image render_preview(const motion::Motion& m, const PreviewOptions& o) {
  motion::validate_motion(m, "preview", 1e-2f);
  if (m.frames() == 0) throw std::runtime_error("preview: the motion has no frames");
  if (o.tile_width < 16 || o.tile_height < 16 || o.tile_width > 4096 || o.tile_height > 4096)
    throw std::runtime_error("preview: tile size must be 16..4096 pixels");
  std::vector<int> frames = o.frames;
  if (frames.empty()) {
    const int n = std::clamp(o.poses, 1, 64);
    for (int i = 0; i < n; ++i) frames.push_back(n == 1 ? 0 : int(std::lround(double(i) * (m.frames() - 1) / (n - 1))));
  }
  for (int f : frames)
    if (f < 0 || f >= m.frames())
      throw std::runtime_error("preview: frame " + std::to_string(f) + " is outside the motion's " +
                               std::to_string(m.frames()) + " frames");
  const int columns = std::clamp(o.columns, 1, int(frames.size()));
  const int rows = (int(frames.size()) + columns - 1) / columns;
  if (size_t(columns) * o.tile_width * rows * o.tile_height > (size_t(1) << 26))
    throw std::runtime_error("preview: the sheet would exceed 64 megapixels");
  const PoseRenderer renderer(m.skeleton);
  Image img;
  img.width = columns * o.tile_width;
  img.height = rows * o.tile_height;
  img.rgb.assign(size_t(img.width) * img.height * 3, 255);
  View view;
  view.yaw_degrees = o.yaw_degrees;
  view.elevation_degrees = o.elevation_degrees;
  view.metres_high = o.metres_high;
  for (size_t i = 0; i < frames.size(); ++i) {
    const Eigen::Vector3f& pelvis = m.root_positions[frames[i]];
    view.target = Eigen::Vector3f(pelvis.x(), 0.95f, pelvis.z());
    const Image tile = renderer.render(m, frames[i], view, o.tile_width, o.tile_height);
    const int ox = int(i % columns) * o.tile_width, oy = int(i / columns) * o.tile_height;
    for (int y = 0; y < o.tile_height; ++y)
      for (int x = 0; x < o.tile_width; ++x) {
        const bool border = x == 0 || y == 0;  // thin separators between tiles
        std::uint8_t* px = &img.rgb[(size_t(oy + y) * img.width + ox + x) * 3];
        const std::uint8_t* from = &tile.rgb[(size_t(y) * o.tile_width + x) * 3];
        for (int c = 0; c < 3; ++c) px[c] = border ? 200 : from[c];
      }
  }
  return img;
}

void write_preview_png(const std::string& path, const motion::Motion& motion, const PreviewOptions& options) {
  core::write_files_atomically({{path, encode_png(render_preview(motion, options))}});
}

}  // namespace dancenet::exporter
