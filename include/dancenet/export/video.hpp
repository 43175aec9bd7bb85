// A dance as a video with its song: `.mp4` (H.264 video, AAC audio, 30 fps) or `.gif` (a
// short silent loop), every frame drawn by the software renderer (render.hpp) with a camera
// that follows the dancer, encoded by FFmpeg's libraries (libavcodec: libx264, or another
// H.264 encoder it has, and its native AAC encoder; libavformat's mp4 muxer).
//
// Video frame k shows the dance at k / fps seconds (the motion's nearest frame) and lasts
// to the next; an .mp4 has round(song duration × 30) frames, so its duration is the song's
// within one frame. The camera (camera_path) looks at the pelvis's floor position smoothed
// forward and backward in time, so it follows travel without lag and without shaking
// with every step.
//
// A build without FFmpeg's -dev packages has the renderer (VideoFrames) but no encoder:
// write_video and check_video then throw "this build lacks FFmpeg".
#pragma once

#include "dancenet/export/png.hpp"
#include "dancenet/export/render.hpp"
#include "dancenet/motion/motion.hpp"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace dancenet::exporter {

inline constexpr int kVideoFps = 30;     // .mp4 frame rate
inline constexpr int kGifFps = 25;       // .gif frame rate (GIF delays are whole 1/100 s)
inline constexpr double kGifSeconds = 4;  // .gif length when VideoOptions::seconds is 0

struct VideoOptions {
  int width = 1280, height = 720;  // pixels, even, 64..3840 × 64..2160 (.gif: at most 1280×720)
  // The song: any file audio::load_audio reads. Required for .mp4 (its sound), unused by .gif.
  std::string music;
  // > 0: only the first `seconds` of the dance (and song). 0: .mp4 the whole song, .gif kGifSeconds.
  double seconds = 0;
  // Called from the writing thread with (frames encoded, frames in all), for a progress bar.
  std::function<void(int done, int total)> progress;
};

// Parses "WxH" (e.g. "1280x720") into options.width/height. Throws std::runtime_error with
// a one-line message for anything else or a size outside the ranges above.
void parse_video_size(const std::string& text, VideoOptions& options);

// Whether this build can encode video (it was built with FFmpeg's libraries).
bool video_supported();

// Checks, before any work, that `path` (.mp4 or .gif) can be written with `options`: the
// build has FFmpeg and the encoders, the size is in range, an .mp4 has a song that exists,
// seconds is finite and >= 0. Throws std::runtime_error naming the path and the problem.
void check_video(const std::string& path, const VideoOptions& options);

// The camera targets of `frames` video frames at `fps`: the pelvis's (x, z) at each frame's
// time, smoothed by a zero-phase low-pass (exponential forward then backward, time constant
// 0.4 s), at a fixed height of 0.95 m.
std::vector<Eigen::Vector3f> camera_path(const motion::Motion& motion, int frames, double fps);

// The pictures of a video: frame k of `frames` at `fps`, `width` × `height`, the camera on
// camera_path. frame() is const and thread-safe.
class VideoFrames {
 public:
  VideoFrames(const motion::Motion& motion, int frames, double fps, int width, int height);
  int frames() const { return int(targets_.size()); }
  // The motion frame shown at video frame k (nearest in time, held at the last).
  int motion_frame(int k) const;
  Image frame(int k) const;

 private:
  const motion::Motion& motion_;
  double fps_;
  int width_, height_;
  PoseRenderer renderer_;
  std::vector<Eigen::Vector3f> targets_;
};

// Writes `motion` to `path` as .mp4 or .gif (by extension), atomically (core::atomic_file.hpp:
// nothing appears on failure). Frames are rendered in parallel (OpenMP) and encoded in order.
// Throws std::runtime_error for what check_video rejects, an unreadable song, a bad motion,
// or a failed encode or write.
void write_video(const std::string& path, const motion::Motion& motion, const VideoOptions& options);

}  // namespace dancenet::exporter
