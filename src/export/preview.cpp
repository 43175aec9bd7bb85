// The preview rasteriser: pose the capsule body by forward kinematics, project it
// orthographically, fill triangles with a z-buffer and Lambert shading, tile the poses.
#include "dancenet/export/preview.hpp"

#include "dancenet/core/atomic_file.hpp"
#include "dancenet/export/body_mesh.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dancenet::exporter {
namespace {

constexpr int kSuper = 2;  // supersampling factor per axis

struct Camera {
  Eigen::Vector3f target, right, up, towards;  // towards: from the target to the camera
  float scale;                                 // pixels per metre
  float cx, cy;                                // pixel position of the target
  Eigen::Vector3f project(const Eigen::Vector3f& p) const {  // x, y pixels; z depth (larger = nearer)
    const Eigen::Vector3f d = p - target;
    return {cx + scale * d.dot(right), cy - scale * d.dot(up), d.dot(towards)};
  }
};

struct Canvas {
  int w, h;
  std::vector<Eigen::Vector3f> colour;
  std::vector<float> depth;
  Canvas(int w_, int h_) : w(w_), h(h_), colour(size_t(w_) * h_), depth(size_t(w_) * h_, -std::numeric_limits<float>::infinity()) {
    for (int y = 0; y < h; ++y)  // a soft vertical gradient behind everything
      for (int x = 0; x < w; ++x) colour[size_t(y) * w + x] = Eigen::Vector3f(0.93f, 0.94f, 0.97f) * (1.0f - 0.12f * y / h);
  }
};

// Fills one triangle (screen-space vertices with depth), shading per pixel from the
// interpolated normal.
void fill(Canvas& c, const Eigen::Vector3f (&v)[3], const Eigen::Vector3f (&n)[3], const Eigen::Vector3f& base,
          const Eigen::Vector3f& light) {
  const float area = (v[1].x() - v[0].x()) * (v[2].y() - v[0].y()) - (v[2].x() - v[0].x()) * (v[1].y() - v[0].y());
  if (std::abs(area) < 1e-9f) return;
  const int x0 = std::max(0, int(std::floor(std::min({v[0].x(), v[1].x(), v[2].x()}))));
  const int x1 = std::min(c.w - 1, int(std::ceil(std::max({v[0].x(), v[1].x(), v[2].x()}))));
  const int y0 = std::max(0, int(std::floor(std::min({v[0].y(), v[1].y(), v[2].y()}))));
  const int y1 = std::min(c.h - 1, int(std::ceil(std::max({v[0].y(), v[1].y(), v[2].y()}))));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const float px = x + 0.5f, py = y + 0.5f;
      float b[3];
      for (int i = 0; i < 3; ++i) {
        const auto& p = v[(i + 1) % 3];
        const auto& q = v[(i + 2) % 3];
        b[i] = ((q.x() - p.x()) * (py - p.y()) - (px - p.x()) * (q.y() - p.y())) / area;
      }
      if (b[0] < 0 || b[1] < 0 || b[2] < 0) continue;
      const float z = b[0] * v[0].z() + b[1] * v[1].z() + b[2] * v[2].z();
      const size_t at = size_t(y) * c.w + x;
      if (z <= c.depth[at]) continue;
      c.depth[at] = z;
      const Eigen::Vector3f normal = (b[0] * n[0] + b[1] * n[1] + b[2] * n[2]).normalized();
      c.colour[at] = base * (0.35f + 0.65f * std::max(0.0f, normal.dot(light)));
    }
}

void draw_pose(Canvas& canvas, const motion::Motion& m, const BodyMesh& body, int frame, const PreviewOptions& o) {
  const int J = m.skeleton.joints();
  std::vector<Eigen::Vector3f> pos(J);
  std::vector<Eigen::Quaternionf> rot(J), local(J);
  for (int j = 0; j < J; ++j) local[j] = m.rotation(frame, j).normalized();
  motion::forward_kinematics_frame(m.skeleton, m.root_positions[frame], local.data(), pos.data(), rot.data());

  const float yaw = o.yaw_degrees * float(M_PI) / 180, el = o.elevation_degrees * float(M_PI) / 180;
  Camera cam;
  cam.towards = Eigen::Vector3f(std::sin(yaw) * std::cos(el), std::sin(el), std::cos(yaw) * std::cos(el));
  cam.right = Eigen::Vector3f::UnitY().cross(cam.towards).normalized();
  cam.up = cam.towards.cross(cam.right);
  cam.target = Eigen::Vector3f(pos[0].x(), 0.95f, pos[0].z());
  cam.scale = canvas.h / o.metres_high;
  cam.cx = canvas.w * 0.5f;
  cam.cy = canvas.h * 0.5f;
  const Eigen::Vector3f light = (0.5f * cam.right + 0.8f * cam.up + 0.6f * cam.towards).normalized();

  // The floor: a square around the pelvis, drawn first so the body covers it.
  const Eigen::Vector3f f0(pos[0].x(), 0, pos[0].z());
  const Eigen::Vector3f corners[4] = {f0 + Eigen::Vector3f(-1.5f, 0, -1.5f), f0 + Eigen::Vector3f(1.5f, 0, -1.5f),
                                      f0 + Eigen::Vector3f(1.5f, 0, 1.5f), f0 + Eigen::Vector3f(-1.5f, 0, 1.5f)};
  const Eigen::Vector3f up_n[3] = {Eigen::Vector3f::UnitY(), Eigen::Vector3f::UnitY(), Eigen::Vector3f::UnitY()};
  const Eigen::Vector3f floor_colour(0.62f, 0.64f, 0.60f);
  for (const auto& tri : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
    const Eigen::Vector3f v[3] = {cam.project(corners[tri[0]]), cam.project(corners[tri[1]]), cam.project(corners[tri[2]])};
    fill(canvas, v, up_n, floor_colour, light);
  }

  for (const BodyPart& part : body.parts) {
    const auto rgb = side_colour(part.side);
    const Eigen::Vector3f base(rgb[0], rgb[1], rgb[2]);
    std::vector<Eigen::Vector3f> sv(part.positions.size()), wn(part.normals.size());
    for (size_t i = 0; i < part.positions.size(); ++i) {  // rigid skinning: joint × inverse bind
      const int j = part.joints[i];
      sv[i] = cam.project(pos[j] + rot[j] * (part.positions[i] - body.bind_positions[j]));
      wn[i] = rot[j] * part.normals[i];
    }
    for (size_t t = 0; t + 2 < part.indices.size(); t += 3) {
      const auto a = part.indices[t], b = part.indices[t + 1], c = part.indices[t + 2];
      const Eigen::Vector3f v[3] = {sv[a], sv[b], sv[c]};
      const Eigen::Vector3f n[3] = {wn[a], wn[b], wn[c]};
      fill(canvas, v, n, base, light);
    }
  }
}

std::uint8_t to_byte(float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

}  // namespace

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
  const BodyMesh body = make_body_mesh(m.skeleton);
  Image img;
  img.width = columns * o.tile_width;
  img.height = rows * o.tile_height;
  img.rgb.assign(size_t(img.width) * img.height * 3, 255);
  for (size_t i = 0; i < frames.size(); ++i) {
    Canvas canvas(o.tile_width * kSuper, o.tile_height * kSuper);
    draw_pose(canvas, m, body, frames[i], o);
    const int ox = int(i % columns) * o.tile_width, oy = int(i / columns) * o.tile_height;
    for (int y = 0; y < o.tile_height; ++y)
      for (int x = 0; x < o.tile_width; ++x) {
        Eigen::Vector3f sum = Eigen::Vector3f::Zero();
        for (int dy = 0; dy < kSuper; ++dy)
          for (int dx = 0; dx < kSuper; ++dx) sum += canvas.colour[size_t(y * kSuper + dy) * canvas.w + x * kSuper + dx];
        sum /= kSuper * kSuper;
        const bool border = x == 0 || y == 0;  // thin separators between tiles
        std::uint8_t* px = &img.rgb[(size_t(oy + y) * img.width + ox + x) * 3];
        for (int c = 0; c < 3; ++c) px[c] = border ? 200 : to_byte(sum[c]);
      }
  }
  return img;
}

void write_preview_png(const std::string& path, const motion::Motion& motion, const PreviewOptions& options) {
  core::write_files_atomically({{path, encode_png(render_preview(motion, options))}});
}

}  // namespace dancenet::exporter
