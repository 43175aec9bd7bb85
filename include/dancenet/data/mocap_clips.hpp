// Real dance clips as the repository ships them: a folder of BVH files with a `clips.json`
// catalogue that says what each file needs before use (data/mocap/README.md). Some files
// declare a wrong frame rate (the CMU salsa takes say 120 fps, were captured at 60), some
// open with a converter's T-pose or a blend-in from rest; the catalogue records the true
// rate, the frames to drop and the licence, so every reader (the synthetic corpus's move
// library, the evaluation, the tests) corrects them the same way.
//
//   clips.json: {"format": "dancenet-mocap-clips", "version": 1,
//                "clips": [{"file", "fps", "first_frame", "licence", "dance", "defects",
//                           "styles": {"<style>": weight 0..1}}]}
// `styles` (optional) says how well the clip's moves suit each style of the synthetic corpus.
#pragma once

#include "dancenet/motion/motion.hpp"

#include <map>
#include <string>
#include <vector>

namespace dancenet::data {

struct ClipInfo {
  std::string file;      // BVH file name, relative to the catalogue's folder
  float fps = 0;         // the true capture rate (overrides the file's Frame Time)
  int first_frame = 0;   // leading frames to drop
  std::string licence;   // "CMU" (free for any use) or e.g. "CC BY-NC 4.0"
  std::string dance;     // what is danced
  std::string defects;   // known defects, for people
  std::map<std::string, float> styles;  // style name → suitability 0..1 (may be empty)

  // True when the motion may be trained on and shipped (CMU terms; not non-commercial).
  bool free_use() const { return licence == "CMU"; }
};

// The catalogue `dir`/clips.json; an empty list when the folder has none. Throws
// std::runtime_error naming the file on unreadable JSON, a wrong format, a missing field,
// a clip whose file is missing, or an impossible rate or frame count.
std::vector<ClipInfo> read_clip_catalogue(const std::string& dir);

// The clip on the SMPL skeleton: read, played at its true rate, leading frames dropped,
// retargeted (retarget_to_smpl). Throws std::runtime_error naming the file.
motion::Motion load_clip(const std::string& dir, const ClipInfo& clip);

// The folder of clips the project ships (data/mocap, core::resource_path).
std::string shipped_clip_dir();

}  // namespace dancenet::data
