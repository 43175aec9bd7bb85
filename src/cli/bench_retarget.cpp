// `dancenet bench retarget`: a 3-minute 30 fps dance onto a character of ~50 k vertices — the
// whole of `dancenet retarget` after the motion is read: load and check the character, map
// its bones, retarget (with leg IK on the contacts), write it back with the dance. The
// character is exporter::write_gltf's capsule body on SMPL's skeleton plus chains of extra
// bones (hair, cloth: they keep their rest pose) until it has 50 k vertices; the dance turns
// every joint by sinusoids with the feet at the floor, so the leg IK works in many frames.
// Target: under 1 s.
#include "cli/bench.hpp"
#include "dancenet/export/gltf.hpp"
#include "dancenet/motion/foot_plant.hpp"
#include "dancenet/motion/skeleton.hpp"
#include "dancenet/retarget/dance_file.hpp"
#include "dancenet/retarget/write_character.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>


namespace dancenet::cli {
namespace {

using namespace dancenet::motion;

Motion three_minute_dance() {
  Motion m = bench_dance(30, 0.25f, 0.0f, 0.03f);
  const int T = m.frames();
  // Feet to the floor: the root lowered by the median height of the lowest sole.
  std::vector<float> soles = sole_heights(m);
  std::nth_element(soles.begin(), soles.begin() + T / 2, soles.end());
  for (auto& p : m.root_positions) p.y() -= soles[T / 2];
  return m;
}

// SMPL's skeleton with `extra` bones in chains of 8 hanging from the head and the spine.
Skeleton character_skeleton(int extra) {
  Skeleton s = smpl_skeleton();
  for (int i = 0; i < extra; ++i) {
    const bool start = i % 8 == 0;
    s.parents.push_back(start ? (i % 16 ? 15 : 9) : s.joints() - 1);
    const float a = 0.37f * float(i / 8);
    s.offsets.emplace_back(start ? Eigen::Vector3f(0.05f * std::cos(a), 0.05f, 0.05f * std::sin(a)) : Eigen::Vector3f(0, -0.03f, -0.01f));
    s.names.push_back("hair_" + std::to_string(i / 8) + "_" + std::to_string(i % 8));
  }
  return s;
}

const BenchKind kind{"retarget", "A 3-minute 30 fps dance onto a 50k-vertex character (load, map, retarget, write)",
                     [](const BenchOptions& opts) {
                       const Motion dance = three_minute_dance();
                       const BenchDir scratch("retarget");
                       const std::string dir = scratch.path.string();
                       const std::string character = dir + "/character.glb", out = dir + "/dance.glb";
                       Motion idle;
                       int extra = 0;
                       exporter::GltfSummary summary;
                       for (extra = 0;; extra += 40) {  // grow the rig until the body has 50 k vertices
                         idle.skeleton = character_skeleton(extra);
                         idle.root_positions = {Eigen::Vector3f(0, 0.95f, 0)};
                         idle.local_rotations.assign(idle.skeleton.joints(), Eigen::Quaternionf::Identity());
                         exporter::write_gltf(character, idle);
                         summary = exporter::summarize_gltf(character);
                         if (summary.vertices >= 50000) break;
                       }
                       retarget::CharacterAnimation a;
                       BenchResult r;
                       r.cpp_ms = time_median_ms(opts.repeats, [&] {
                         retarget::CharacterTarget target = retarget::prepare_character(character, "", out);
                         target.animation_name = "retargeted";  // write_gltf's own is "dance"
                         a = retarget::write_dance(target, dance, "bench");
                       });
                       int ik_frames = 0;
                       const FootTargets feet = foot_targets(dance);
                       for (int t = 0; t < dance.frames(); ++t) ik_frames += feet.weight[0][t] > 0 || feet.weight[1][t] > 0;
                       r.details = {{"frames", dance.frames()},
                                    {"vertices", summary.vertices},
                                    {"bones", idle.skeleton.joints()},
                                    {"animated_bones", a.nodes.size()},
                                    {"frames_with_leg_ik", ik_frames},
                                    {"output_mb", std::filesystem::file_size(out) / 1e6}};
                       return r;
                     }};

}  // namespace
}  // namespace dancenet::cli
