// The software renderer: the body posed and projected once, then band by band of rows:
// floor pass (per output pixel, analytic and filtered), body pass (z-buffered Lambert), shadow pass (the body's
// triangles flattened onto the floor), and the supersampled band averaged down to the image.
#include "dancenet/export/render.hpp"

#include "dancenet/motion/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace dancenet::exporter {
namespace {

constexpr float kTile = 0.5f;                 // floor checker tile, metres
constexpr float kFogNear = 3.0f, kFogFar = 7.0f;  // the floor fades out between these distances from the target
constexpr float kShadow = 0.6f;               // floor brightness under the body

struct Camera {
  Eigen::Vector3f target, right, up, towards;  // towards: from the target to the camera
  float scale;                                 // pixels per metre
  float cx, cy;                                // pixel position of the target
  Eigen::Vector3f project(const Eigen::Vector3f& p) const {  // x, y pixels; z depth (larger = nearer)
    const Eigen::Vector3f d = p - target;
    return {cx + scale * d.dot(right), cy - scale * d.dot(up), d.dot(towards)};
  }
};

// A band of rows of the supersampled image: rows top .. top + h − 1 of a full_h-row
// picture. The image is drawn band by band so the working pixels (16 bytes each) stay in
// the cache; a whole 720p frame at 2×2 would be 59 MB. One per thread, reused.
struct Canvas {
  int w = 0, h = 0, top = 0, full_h = 0;
  std::vector<Eigen::Vector3f> colour;
  std::vector<float> depth;
  std::vector<std::uint8_t> floor;  // the pixel shows the floor (not the body, not yet shadowed)
  void reset(int w_, int h_, int top_, int full_h_) {  // draw_floor then sets every pixel
    w = w_;
    h = h_;
    top = top_;
    full_h = full_h_;
    const size_t n = size_t(w) * h;
    colour.resize(n);
    depth.resize(n);
    floor.resize(n);
  }
};

Eigen::Vector3f background(float y, float h) { return Eigen::Vector3f(0.93f, 0.94f, 0.97f) * (1.0f - 0.12f * y / h); }

// Calls `pixel(index, barycentrics, depth)` for every pixel centre of the band inside the
// triangle of screen-space vertices `v` (either winding).
template <class Pixel>
void raster(const Canvas& c, const Eigen::Vector3f (&v)[3], Pixel&& pixel) {
  const float area = (v[1].x() - v[0].x()) * (v[2].y() - v[0].y()) - (v[2].x() - v[0].x()) * (v[1].y() - v[0].y());
  if (std::abs(area) < 1e-9f) return;
  const int x0 = std::max(0, int(std::floor(std::min({v[0].x(), v[1].x(), v[2].x()}))));
  const int x1 = std::min(c.w - 1, int(std::ceil(std::max({v[0].x(), v[1].x(), v[2].x()}))));
  const int y0 = std::max(c.top, int(std::floor(std::min({v[0].y(), v[1].y(), v[2].y()}))));
  const int y1 = std::min(c.top + c.h - 1, int(std::ceil(std::max({v[0].y(), v[1].y(), v[2].y()}))));
  if (y0 > y1 || x0 > x1) return;
  // Edge functions (barycentrics) are linear in x: evaluated at each row's first pixel and
  // stepped along it.
  const float inv = 1.0f / area;
  float step[3], at_row[3];
  for (int i = 0; i < 3; ++i) step[i] = -(v[(i + 2) % 3].y() - v[(i + 1) % 3].y()) * inv;
  for (int y = y0; y <= y1; ++y) {
    const float px = x0 + 0.5f, py = y + 0.5f;
    for (int i = 0; i < 3; ++i) {
      const auto& p = v[(i + 1) % 3];
      const auto& q = v[(i + 2) % 3];
      at_row[i] = ((q.x() - p.x()) * (py - p.y()) - (px - p.x()) * (q.y() - p.y())) * inv;
    }
    float b[3] = {at_row[0], at_row[1], at_row[2]};
    for (int x = x0; x <= x1; ++x, b[0] += step[0], b[1] += step[1], b[2] += step[2]) {
      if (b[0] < 0 || b[1] < 0 || b[2] < 0) continue;
      pixel(size_t(y - c.top) * c.w + x, b, b[0] * v[0].z() + b[1] * v[1].z() + b[2] * v[2].z());
    }
  }
}

// A checkerboard of unit tiles at `p` (tile units), box-filtered over a footprint of `w`
// tiles (per axis): 0 or 1 on a tile, blending toward 0.5 where tiles get smaller than a
// pixel, so the floor is smooth without supersampling it.
float filtered_checker(float px, float pz, float wx, float wz) {
  auto side = [](float p, float w) {  // the integral of a ±1 square wave of period 2, averaged over w
    auto tri = [](float x) { return std::abs(x * 0.5f - std::floor(x * 0.5f) - 0.5f); };
    return 2 * (tri(p - 0.5f * w) - tri(p + 0.5f * w)) / w;
  };
  return 0.5f - 0.5f * side(px, std::max(wx, 1e-4f)) * side(pz, std::max(wz, 1e-4f));
}

// The floor y = 0 under an orthographic camera, over the background: each row meets the
// floor at one depth along the view direction, so the hit point moves linearly along the
// row. The colour is computed once per output pixel (filtered_checker, fog) and given to
// its ss × ss samples; the depth per sample row. Sets every sample of the band.
void draw_floor(Canvas& c, const Camera& cam, float lambert, int ss) {
  const Eigen::Vector3f tile_a = Eigen::Vector3f(0.66f, 0.68f, 0.64f) * lambert;
  const Eigen::Vector3f tile_b = Eigen::Vector3f(0.57f, 0.59f, 0.55f) * lambert;
  const bool seen = cam.towards.y() >= 1e-3f;  // looking level or from below: no floor in view
  // Raw pointers: a store through the byte flags may alias anything, so through the vectors
  // every store would reload their data pointers.
  Eigen::Vector3f* colour = c.colour.data();
  float* depth = c.depth.data();
  std::uint8_t* floor = c.floor.data();
  const int width = c.w / ss;
  std::vector<Eigen::Vector3f> row_colour(width);
  std::vector<std::uint8_t> row_floor(width);
  // Where the sight line through sample position (sx, sy) meets the floor, and how far it
  // is from the image plane (along -towards).
  auto hit = [&](float sx, float sy, float& t) {
    const Eigen::Vector3f on_plane = cam.target + ((sx - cam.cx) / cam.scale) * cam.right + ((cam.cy - sy) / cam.scale) * cam.up;
    t = seen ? on_plane.y() / cam.towards.y() : 0;
    return Eigen::Vector3f(on_plane - t * cam.towards);
  };
  for (int top = c.top; top < c.top + c.h; top += ss) {
    const float centre_y = top + 0.5f * ss;  // the output row's centre, in samples
    float t;
    const Eigen::Vector3f start = hit(0.5f * ss, centre_y, t);
    const Eigen::Vector3f along = hit(1.5f * ss, centre_y, t) - start;  // one output pixel right
    const Eigen::Vector3f down = hit(0.5f * ss, centre_y + ss, t) - start;  // one output pixel down
    const float wx = (std::abs(along.x()) + std::abs(down.x())) / kTile, wz = (std::abs(along.z()) + std::abs(down.z())) / kTile;
    const Eigen::Vector3f bg = background(centre_y, float(c.full_h));
    for (int x = 0; x < width; ++x) {
      const float hx = start.x() + x * along.x(), hz = start.z() + x * along.z();
      const float dx = hx - cam.target.x(), dz = hz - cam.target.z(), d2 = dx * dx + dz * dz;
      row_floor[x] = seen && d2 < kFogFar * kFogFar;
      if (!row_floor[x]) {
        row_colour[x] = bg;
        continue;
      }
      const float fog = d2 <= kFogNear * kFogNear ? 0 : (std::sqrt(d2) - kFogNear) / (kFogFar - kFogNear);
      const float k = filtered_checker(hx / kTile, hz / kTile, wx, wz);
      row_colour[x] = (1 - fog) * (k * tile_a + (1 - k) * tile_b) + fog * bg;
    }
    for (int y = top; y < top + ss; ++y) {
      hit(0, y + 0.5f, t);
      const size_t first = size_t(y - c.top) * c.w;
      for (int x = 0; x < width; ++x)
        for (int dx = 0; dx < ss; ++dx) {
          const size_t at = first + size_t(x) * ss + dx;
          colour[at] = row_colour[x];
          depth[at] = row_floor[x] ? -t : -std::numeric_limits<float>::infinity();
          floor[at] = row_floor[x];
        }
    }
  }
}

}  // namespace

PoseRenderer::PoseRenderer(const motion::Skeleton& skeleton) : body_(make_body_mesh(skeleton)) {}

Image PoseRenderer::render(const motion::Motion& m, int frame, const View& view, int width, int height) const {
  if (width < 16 || height < 16 || width > 4096 || height > 4096)
    throw std::runtime_error("render: image size must be 16..4096 pixels each way, not " + std::to_string(width) +
                             "×" + std::to_string(height));
  if (frame < 0 || frame >= m.frames())
    throw std::runtime_error("render: frame " + std::to_string(frame) + " is outside the motion's " +
                             std::to_string(m.frames()) + " frames");
  const int ss = std::clamp(view.supersample, 1, 4);
  const int J = m.skeleton.joints();
  std::vector<Eigen::Vector3f> pos(J);
  std::vector<Eigen::Quaternionf> rot(J), local(J);
  for (int j = 0; j < J; ++j) local[j] = m.rotation(frame, j).normalized();
  motion::forward_kinematics_frame(m.skeleton, m.root_positions[frame], local.data(), pos.data(), rot.data());

  const int W = width * ss, H = height * ss;  // the supersampled picture
  const float yaw = view.yaw_degrees * float(M_PI) / 180, el = view.elevation_degrees * float(M_PI) / 180;
  Camera cam;
  cam.towards = Eigen::Vector3f(std::sin(yaw) * std::cos(el), std::sin(el), std::cos(yaw) * std::cos(el));
  cam.right = Eigen::Vector3f::UnitY().cross(cam.towards).normalized();
  cam.up = cam.towards.cross(cam.right);
  cam.target = view.target;
  cam.scale = H / view.metres_high;
  cam.cx = W * 0.5f;
  cam.cy = H * 0.5f;
  const Eigen::Vector3f light = (0.5f * cam.right + 0.8f * cam.up + 0.6f * cam.towards).normalized();
  auto lambert = [&](const Eigen::Vector3f& n) { return 0.35f + 0.65f * std::max(0.0f, n.dot(light)); };

  // Every part's vertices on screen, their shadows' (the world position flattened straight
  // down onto the floor) and world normals (rigid skinning: joint × inverse bind).
  struct Projected {
    std::vector<Eigen::Vector3f> body, shadow, normal;
  };
  std::vector<Projected> parts(body_.parts.size());
  for (size_t p = 0; p < body_.parts.size(); ++p) {
    const BodyPart& part = body_.parts[p];
    Projected& out = parts[p];
    for (size_t i = 0; i < part.positions.size(); ++i) {
      const int j = part.joints[i];
      const Eigen::Vector3f w = pos[j] + rot[j] * (part.positions[i] - body_.bind_positions[j]);
      out.body.push_back(cam.project(w));
      out.shadow.push_back(cam.project(Eigen::Vector3f(w.x(), 0, w.z())));
      out.normal.push_back(rot[j] * part.normals[i]);
    }
  }

  Image img;
  img.width = width;
  img.height = height;
  img.rgb.resize(size_t(width) * height * 3);
  const float norm = 255.0f / float(ss * ss);
  std::vector<Eigen::Vector3f> row(width);
  constexpr int kBandRows = 16;  // output rows per band
  thread_local Canvas canvas;
  for (int band = 0; band < height; band += kBandRows) {
    const int rows = std::min(kBandRows, height - band);
    canvas.reset(W, rows * ss, band * ss, H);
    draw_floor(canvas, cam, lambert(Eigen::Vector3f::UnitY()), ss);
    Eigen::Vector3f* colour = canvas.colour.data();  // raw, as in draw_floor
    float* depth = canvas.depth.data();
    std::uint8_t* floor = canvas.floor.data();
    for (size_t p = 0; p < body_.parts.size(); ++p) {
      const BodyPart& part = body_.parts[p];
      const auto rgb = side_colour(part.side);
      const Eigen::Vector3f base(rgb[0], rgb[1], rgb[2]);
      const Projected& pr = parts[p];
      for (size_t t = 0; t + 2 < part.indices.size(); t += 3) {
        const auto a = part.indices[t], b = part.indices[t + 1], c = part.indices[t + 2];
        const Eigen::Vector3f v[3] = {pr.body[a], pr.body[b], pr.body[c]};
        raster(canvas, v, [&](size_t at, const float* w, float z) {
          if (z <= depth[at]) return;
          depth[at] = z;
          floor[at] = 0;
          colour[at] = base * lambert((w[0] * pr.normal[a] + w[1] * pr.normal[b] + w[2] * pr.normal[c]).normalized());
        });
      }
    }
    // The shadow, after the body: each flattened triangle darkens the floor pixels it covers
    // that the body does not hide, each once however many triangles cover it.
    for (size_t p = 0; p < body_.parts.size(); ++p) {
      const auto& idx = body_.parts[p].indices;
      for (size_t t = 0; t + 2 < idx.size(); t += 3) {
        const Eigen::Vector3f v[3] = {parts[p].shadow[idx[t]], parts[p].shadow[idx[t + 1]], parts[p].shadow[idx[t + 2]]};
        raster(canvas, v, [&](size_t at, const float*, float) {
          if (!floor[at]) return;
          colour[at] *= kShadow;
          floor[at] = 0;
        });
      }
    }
    for (int y = 0; y < rows; ++y) {  // average ss × ss samples per pixel
      std::fill(row.begin(), row.end(), Eigen::Vector3f::Zero());
      for (int dy = 0; dy < ss; ++dy) {
        const Eigen::Vector3f* from = colour + size_t(y * ss + dy) * W;
        for (int x = 0; x < width; ++x)
          for (int dx = 0; dx < ss; ++dx) row[x] += *from++;
      }
      std::uint8_t* px = &img.rgb[size_t(band + y) * width * 3];
      for (int x = 0; x < width; ++x)
        for (int c = 0; c < 3; ++c) *px++ = static_cast<std::uint8_t>(std::clamp(row[x][c] * norm, 0.0f, 255.0f) + 0.5f);
    }
  }
  return img;
}

}  // namespace dancenet::exporter
