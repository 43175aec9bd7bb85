// Random mutations of a character file (.glb and .vrm) fed to the whole retargeting path:
// load, map, retarget, write. Every mutant either comes out as a character with the dance or
// is refused with one std::runtime_error naming it; never a crash, a hang or a half-written file.
#include "dancenet/retarget/dance_file.hpp"

#include "export/export_test_util.hpp"
#include "retarget/character_util.hpp"

#include "common/mutation_fuzz.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace dancenet::retarget {
namespace {

using namespace testing;

void fuzz(const std::string& original, const std::string& path, const std::string& out, unsigned seed) {
  const motion::Motion dance = exporter::testing::smooth_motion(6, 30, 4);
  test::Mutations m;
  m.seed = seed;
  m.files = 250;
  m.max_edits = 6;
  m.alphabet = "{}[]\",:0123456789.-e";
  m.region = split_glb(original).json.dump().size() + 20;  // the JSON chunk, where the parsing is
  const test::FuzzOutcome outcome = test::fuzz_mutations(original, path, m, [&](const std::string& p) {
    std::filesystem::remove(out);
    try {
      write_dance(prepare_character(p, "", out), dance, "dance");
    } catch (const std::runtime_error&) {
      EXPECT_FALSE(std::filesystem::exists(out)) << "a refused mutant left " << out;
      throw;
    }
    EXPECT_TRUE(std::filesystem::exists(out));
  });
  EXPECT_GT(outcome.rejected, 0);
  EXPECT_GT(outcome.parsed, 0);  // mutations that leave a usable character are retargeted
}

TEST(CharacterFuzz, MutatedCharactersNeverCrash) {
  const test::TempDir dir;
  CharacterSpec spec;
  spec.arm_down_deg = 30;
  fuzz(test::read_bytes(write_test_character(dir.file("rig.glb"), spec)), dir.file("mutant.glb"), dir.file("out.glb"), 1);
  spec.vrm = 1;
  fuzz(test::read_bytes(write_test_character(dir.file("rig.vrm"), spec)), dir.file("mutant.vrm"), dir.file("out.vrm"), 2);
}

}  // namespace
}  // namespace dancenet::retarget
