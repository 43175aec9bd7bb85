// prepare_character / write_dance: the two steps of putting a dance file on a character.
#include "dancenet/retarget/dance_file.hpp"

#include "dancenet/data/retarget.hpp"
#include "dancenet/retarget/write_character.hpp"

namespace dancenet::retarget {

CharacterTarget prepare_character(const std::string& character, const std::string& bone_map_file, const std::string& out) {
  check_character_output(out);
  CharacterTarget t;
  t.character = load_character(character);
  t.map = map_bones(t.character, bone_map_file);
  t.out = out;
  return t;
}

CharacterAnimation write_dance(const CharacterTarget& target, const motion::Motion& dance, const std::string& what) {
  const motion::Motion smpl = data::retarget_to_smpl(dance, what);
  const CharacterAnimation a = retarget_motion(smpl, target.character, target.map, target.options);
  write_character(target.out, target.character, a, target.animation_name);
  return a;
}

}  // namespace dancenet::retarget
