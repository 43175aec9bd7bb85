// Any dance onto a character file: what `dancenet retarget` and `dancenet generate
// --character` do. The character is loaded and mapped first, so a file without a skin or a
// rig that is not humanoid fails before a song is decoded or a motion read.
#pragma once

#include "dancenet/motion/motion.hpp"
#include "dancenet/retarget/bone_map.hpp"
#include "dancenet/retarget/character.hpp"
#include "dancenet/retarget/retarget.hpp"

#include <string>

namespace dancenet::retarget {

struct CharacterTarget {
  Character character;
  BoneMap map;
  std::string out;                       // .glb, .gltf or .vrm
  std::string animation_name = "dance";
  RetargetOptions options;
};

// Checks `out` (check_character_output), loads the character and maps its bones. Throws
// std::runtime_error with one line naming the file at fault.
CharacterTarget prepare_character(const std::string& character, const std::string& bone_map_file, const std::string& out);

// Puts `dance` on the character and writes target.out. A dance on another skeleton than SMPL's
// (a BVH) is first brought onto SMPL (data::retarget_to_smpl; `what` names it in errors).
// Returns the animation written.
CharacterAnimation write_dance(const CharacterTarget& target, const motion::Motion& dance, const std::string& what);

}  // namespace dancenet::retarget
