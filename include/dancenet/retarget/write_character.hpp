// Writing a character back with a dance added: the user's file, byte for byte in its meshes,
// materials, textures, morph targets, extensions (VRM's) and existing animations, plus one
// new animation on their skeleton (LINEAR keys, one per frame: the mapped nodes' rotations
// and the hips node's translation).
//
// The new keys go in the binary buffer: appended to a GLB's BIN chunk, or into a buffer of
// their own. Out as .glb or .vrm (a GLB container) or .gltf (the JSON, with the BIN chunk and
// keys in <stem>.bin beside it), whatever the input was; relative URIs of external buffers
// and images are rewritten to stay valid from the output's folder.
#pragma once

#include "dancenet/retarget/character.hpp"
#include "dancenet/retarget/retarget.hpp"

#include <string>

namespace dancenet::retarget {

// Throws std::runtime_error naming `path` when its extension is not .glb, .gltf or .vrm or
// its folder does not exist (checked before any work).
void check_character_output(const std::string& path);

// Atomic (temp files + rename; a .gltf and its .bin appear together). Throws
// std::runtime_error naming the path for what check_character_output rejects, an animation
// of that name already in the file, or a failed write.
void write_character(const std::string& path, const Character& character, const CharacterAnimation& animation,
                     const std::string& animation_name);

}  // namespace dancenet::retarget
