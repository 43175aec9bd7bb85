// The pictures of a video, independent of the encoder: the size option, the smoothed
// follow camera and the frame → motion frame mapping.
#include "dancenet/export/video.hpp"

#include "dancenet/motion/formats.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace dancenet::exporter {
namespace {

constexpr double kCameraTau = 0.4;         // seconds: the follow camera's smoothing time constant
constexpr float kCameraHeight = 0.95f;     // metres: the point the camera looks at, above the floor
constexpr float kMetresHigh = 2.6f;        // world height the frame shows (room for the arms and a jump)
constexpr int kSupersample = 2;            // per axis, as the contact sheet

int motion_frame_at(const motion::Motion& m, int k, double fps) {
  return std::clamp(int(std::lround(k / fps * m.fps)), 0, m.frames() - 1);
}

}  // namespace

void parse_video_size(const std::string& text, VideoOptions& o) {
  std::string shown = text;  // the message stays one line whatever the option held
  for (char& c : shown)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  int w = 0, h = 0;
  const char* end = text.data() + text.size();
  const auto [after_w, ew] = std::from_chars(text.data(), end, w);
  const bool sep = ew == std::errc() && after_w != end && (*after_w == 'x' || *after_w == 'X');
  const auto [after_h, eh] = sep ? std::from_chars(after_w + 1, end, h) : std::from_chars_result{end, std::errc::invalid_argument};
  if (!sep || eh != std::errc() || after_h != end || w < 0 || h < 0)
    throw std::runtime_error("--size '" + shown + "': want WIDTHxHEIGHT, e.g. 1280x720");
  if (w < 64 || h < 64 || w > 3840 || h > 2160 || w % 2 || h % 2)
    throw std::runtime_error("--size '" + shown + "': width and height must be even, 64..3840 × 64..2160");
  o.width = w;
  o.height = h;
}

std::vector<Eigen::Vector3f> camera_path(const motion::Motion& m, int frames, double fps) {
  std::vector<Eigen::Vector3f> path(std::max(0, frames));
  if (path.empty()) return path;
  const float alpha = float(1 - std::exp(-1 / (fps * kCameraTau)));
  for (int k = 0; k < frames; ++k) {
    const Eigen::Vector3f& p = m.root_positions[motion_frame_at(m, k, fps)];
    path[k] = Eigen::Vector3f(p.x(), kCameraHeight, p.z());
  }
  for (int k = 1; k < frames; ++k) path[k] = path[k - 1] + alpha * (path[k] - path[k - 1]);       // forward: lags
  for (int k = frames - 2; k >= 0; --k) path[k] = path[k + 1] + alpha * (path[k] - path[k + 1]);  // backward: cancels the lag
  return path;
}

VideoFrames::VideoFrames(const motion::Motion& motion, int frames, double fps, int width, int height)
    : motion_(motion), fps_(fps), width_(width), height_(height), renderer_(motion.skeleton) {
  motion::validate_motion(motion, "video", 1e-2f);
  if (motion.frames() == 0) throw std::runtime_error("video: the motion has no frames");
  targets_ = camera_path(motion, frames, fps);
}

int VideoFrames::motion_frame(int k) const { return motion_frame_at(motion_, k, fps_); }

Image VideoFrames::frame(int k) const {
  if (k < 0 || k >= frames())
    throw std::runtime_error("video: frame " + std::to_string(k) + " is outside its " + std::to_string(frames()) + " frames");
  View view;
  view.target = targets_[k];
  view.metres_high = kMetresHigh;
  view.supersample = kSupersample;
  return renderer_.render(motion_, motion_frame(k), view, width_, height_);
}

}  // namespace dancenet::exporter
