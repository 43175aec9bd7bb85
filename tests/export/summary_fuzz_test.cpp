// Random mutations of our own .glb and .gltf files fed to summarize_gltf (tinygltf's
// parser underneath): every outcome is a summary or a runtime_error, never a crash.
#include "dancenet/export/gltf.hpp"

#include "export/export_test_util.hpp"

#include "common/files.hpp"
#include "common/mutation_fuzz.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

namespace dancenet::exporter {
namespace {

using namespace testing;

// 200 mutants of `original` written to `path`: each parses to a summary or is refused.
void fuzz(const std::string& original, const std::string& path, unsigned seed) {
  test::Mutations m;
  m.seed = seed;
  m.files = 200;
  m.max_edits = 8;
  const test::FuzzOutcome outcome =
      test::fuzz_mutations(original, path, m, [](const std::string& p) { EXPECT_GE(summarize_gltf(p).keys, 0); });
  EXPECT_GT(outcome.rejected, 0) << path;  // the mutations do reach the error paths
}

TEST(GltfSummaryFuzz, MutatedFilesNeverCrash) {
  const auto m = smooth_motion(8, 30, 51);
  const test::TempDir dir;
  write_gltf(dir.file("dance.glb"), m);
  write_gltf(dir.file("dance.gltf"), m);
  fuzz(test::read_bytes(dir.file("dance.glb")), dir.file("mutant.glb"), 1);
  // The .gltf's JSON is mutated; its .bin stays beside it under the name it references.
  fuzz(test::read_bytes(dir.file("dance.gltf")), dir.file("mutant.gltf"), 2);
}

}  // namespace
}  // namespace dancenet::exporter
