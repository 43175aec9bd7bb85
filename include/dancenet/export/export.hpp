// One entry point for writing a dance to any output format, chosen by the file extension:
//   .glb / .gltf  glTF 2.0 (gltf.hpp: skeleton, skin, capsule body, animation)
//   .fbx          FBX 7.4 binary (fbx.hpp: the same scene, Euler-angle curves)
//   .bvh          BVH of the motion's skeleton (motion::write_bvh)
//   .json         docs/design.md's JSON motion (motion::write_motion_json)
//   .png          a contact sheet of poses (preview.hpp)
//   .html         the web player: the dance with its song, one self-contained page (player.hpp)
//   .mp4 / .gif   a video with the song / a short silent loop (video.hpp; needs FFmpeg)
// Every writer is atomic (temp file + rename) and throws std::runtime_error with a one-line
// message naming the path on failure. Export owns the choice of what each format carries:
// an option that the chosen format cannot honour is an error, never silently dropped.
#pragma once

#include "dancenet/export/gltf.hpp"
#include "dancenet/export/player.hpp"
#include "dancenet/export/preview.hpp"
#include "dancenet/export/video.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/hermite.hpp"
#include "dancenet/motion/motion.hpp"

#include <string>

namespace dancenet::exporter {

struct ExportOptions {
  GltfOptions gltf;        // .glb / .gltf, and .fbx (write_fbx takes the same options); song: also .json
  PreviewOptions preview;  // .png only
  PlayerOptions player;    // .html only: player.music (the song) is required (check_export)
  VideoOptions video;      // .mp4 / .gif only (an .mp4 needs video.music)
  motion::MusicBars bars;  // .json only: the song's bars, written as "bars" and "phrases"
  // The curves `motion` was sampled from (motion::curves_to_motion, same skeleton), or null.
  // With gltf.sampling = curves and no gltf.tracks, the glTF/FBX curve tracks are built from
  // them (tracks_from_curves); .json stores them beside the frames (motion::write_motion_json);
  // the other formats write the motion's frames.
  const motion::CurveFit* curves = nullptr;
};

// The formats export_motion accepts, for help texts: ".glb, .gltf, .fbx, .bvh, .json, .png, .html, .mp4, .gif".
const char* export_formats();

// Checks, before any work, that `path`'s extension names a known format and that `options`
// apply to it: gltf.sampling = curves is for .glb / .gltf / .fbx only; .html needs three.js
// installed (check_player); a video passes check_video (video.hpp: FFmpeg in the build, size,
// the song). Throws std::runtime_error
// with a one-line message naming the path and the problem.
void check_export(const std::string& path, const ExportOptions& options = {});

// Writes `motion` to `path` in the format its extension names (case-insensitive). Throws
// std::runtime_error for what check_export rejects, for `curves` sampling with neither
// gltf.tracks nor curves, or for a failed write.
void export_motion(const std::string& path, const motion::Motion& motion, const ExportOptions& options = {});

}  // namespace dancenet::exporter
