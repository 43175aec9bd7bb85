// glTF 2.0 export of a dance (tinygltf, Debian's libtinygltf): a node skeleton with the
// SMPL joint names and rest offsets, a skin, a procedural skinned body (one capsule per
// bone) and one animation; as .glb (one binary file) or .gltf (JSON + a .bin beside it).
//
// What a file holds (docs/export.md has the full layout and the validator's verdict):
//   nodes 0..J-1   the joints, in skeleton order, named as the skeleton names them; each
//                  node's translation is its rest offset (the pelvis: its bind position),
//                  rotation identity. Node J: the body mesh, at the scene root (glTF
//                  ignores a skinned mesh node's own transform).
//   skin 0         joints 0..J-1, inverse bind matrices = inverse rest world transforms.
//   animation 0    the pelvis translation and every joint's local rotation.
//   asset          generator, and `extras` {song, tempo_bpm, fps, beats, sampling}.
#pragma once

#include "dancenet/export/hermite.hpp"
#include "dancenet/motion/motion.hpp"

#include <string>
#include <vector>

namespace dancenet::exporter {

enum class Sampling {
  linear,  // LINEAR keys at the motion's frames: what every importer reads exactly
  curves,  // CUBICSPLINE keys carrying MotionTracks exactly (three.js, Babylon.js honour it)
};

// Parses "linear" or "curves"; throws std::runtime_error naming the value otherwise.
Sampling parse_sampling(const std::string& name);
const char* sampling_name(Sampling sampling);

struct GltfOptions {
  Sampling sampling = Sampling::linear;
  // Required for Sampling::curves: the curves the motion was sampled from (same skeleton).
  const MotionTracks* tracks = nullptr;
  std::string song;          // the song's file name, for asset.extras (empty: omitted)
  double tempo_bpm = 0;      // the song's tempo, for asset.extras (<= 0: omitted)
  std::string generator = "dancenet 0.1.0 (DanceNet3D)";
};

// Writes `motion` to `path` (.glb or .gltf by extension; a .gltf gets <stem>.bin beside it).
// Atomic: the files appear complete or not at all (temp file + rename). Throws
// std::runtime_error with a one-line message naming the path on a missing folder, no
// permission, a full disk, and on a bad motion (no frames, non-finite values, rotations
// off unit length by more than 1e-2 — smaller deviations are normalised —, Hermite tracks
// missing for `curves`, of the wrong joint count, or disagreeing with the frames).
void write_gltf(const std::string& path, const motion::Motion& motion,
                const GltfOptions& options = {});

// The .glb file write_gltf would write, as bytes (the web player embeds it: player.hpp).
// Throws as write_gltf does for a bad motion, naming `what` (the file it is for).
std::string glb_bytes(const motion::Motion& motion, const GltfOptions& options, const std::string& what);

// What `dancenet info` prints about a glTF file: read back with tinygltf.
struct GltfSummary {
  std::string generator;
  std::vector<std::string> joints;     // skin 0's joint node names
  int animations = 0;
  int channels = 0;                    // of animation 0
  int keys = 0;                        // the most keyframes of any channel of animation 0
  double duration_s = 0;               // the largest input time of animation 0
  std::vector<std::string> interpolations;  // distinct sampler interpolations, sorted
  int meshes = 0, vertices = 0, triangles = 0;
  std::string extras_json;             // asset.extras as JSON ("" when absent)
};

// Reads a .glb/.gltf (any producer, not only ours); throws std::runtime_error naming the
// file when tinygltf cannot parse it.
GltfSummary summarize_gltf(const std::string& path);

}  // namespace dancenet::exporter
