// `dancenet retarget MOTION --character FILE.(glb|gltf|vrm) --out FILE.(glb|gltf|vrm)
// [--bone-map FILE.json] [--name NAME] [--feet planted|free]`: any motion file the program
// reads (our JSON, PhantomDance JSON, AIST++ .pkl, BVH) as a new animation of the user's
// character. Option parsing and the summary line only; the work is retarget/dance_file.hpp.
#include "cli/command.hpp"

#include "dancenet/motion/formats.hpp"
#include "dancenet/retarget/dance_file.hpp"

#include <cstdio>
#include <memory>
#include <string>

namespace dancenet::cli {
namespace {

struct RetargetArgs {
  std::string motion, character, bone_map, out, name = "dance", feet = "planted";
};

int run_retarget(const RetargetArgs& a) {
  retarget::CharacterTarget target = retarget::prepare_character(a.character, a.bone_map, a.out);
  target.animation_name = a.name;
  target.options.plant_feet = a.feet == "planted";
  const motion::Motion dance = motion::read_motion(a.motion);
  const retarget::CharacterAnimation anim = retarget::write_dance(target, dance, a.motion);
  std::fprintf(stderr, "dancenet: %s: %d frames at %g fps onto %s (%zu bones, %s, scale %.3f) -> %s\n", a.motion.c_str(),
               anim.frames, anim.fps, a.character.c_str(), anim.nodes.size(), target.map.source.c_str(), anim.scale,
               a.out.c_str());
  return 0;
}

const Command command{
    "retarget", "Put a dance (JSON, PhantomDance, AIST++ .pkl, BVH) on your own rigged character (glTF, VRM)", kGenerate + 5,
    [](CLI::App& sub) -> Runner {
      auto a = std::make_shared<RetargetArgs>();
      sub.add_option("motion", a->motion, "Motion file (.json, .pkl, .bvh)")->required();
      sub.add_option("--character", a->character, "Rigged character (.glb, .gltf, .vrm)")->required();
      sub.add_option("--out", a->out, "Output: the character with the dance added (.glb, .gltf, .vrm)")->required();
      sub.add_option("--bone-map", a->bone_map, "JSON {\"SMPL or VRM joint\": \"bone name\"} overriding the automatic mapping");
      sub.add_option("--name", a->name, "Name of the new animation")->capture_default_str();
      sub.add_option("--feet", a->feet, "Feet: planted (held by leg IK where SMPL's bear weight) or free")
          ->capture_default_str()
          ->check(CLI::IsMember({"planted", "free"}));
      return [a] { return run_retarget(*a); };
    }};

}  // namespace
}  // namespace dancenet::cli
