// Where the files the project ships are read from at run time (data/smpl_skeleton.json,
// data/default_model.safetensors, data/mocap/, configs/): an installed tree's
// share/dancenet when this code runs from one, else the source tree it was built from.
//
// The installed layout mirrors the source tree's (PREFIX/share/dancenet/data/...,
// PREFIX/share/dancenet/configs/...), so a path is named the same way in both. An install
// is found relative to the program (/proc/self/exe, from PREFIX/bin) or to the shared
// library holding this code (from PREFIX/lib), so a tree moved as a whole keeps working and
// the build tree may be deleted after `cmake --install`.
#pragma once

#include <string>

namespace dancenet::core {

// The absolute path of `relative` (e.g. "data/smpl_skeleton.json") in the first of these
// that has it: $DANCENET_DATA_DIR when set (for a static libdancenet linked into another
// program, or a relocated share folder), the share/dancenet folder beside the shared
// library holding this code, the one beside the running program, the source tree. When none
// has it: the source tree's path, so the caller's "no such file" names where in-tree use
// looks.
std::string resource_path(const std::string& relative);

}  // namespace dancenet::core
