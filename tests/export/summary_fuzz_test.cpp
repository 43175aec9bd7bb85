// Random mutations of our own .glb and .gltf files fed to summarize_gltf (tinygltf's
// parser underneath): every outcome is a summary or a runtime_error, never a crash or a
// hang. Bounded by iterations and by time.
#include "dancenet/export/gltf.hpp"

#include "export/export_test_util.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <random>
#include <sstream>

namespace dancenet::exporter {
namespace {

using namespace testing;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void fuzz(const std::string& original, const std::string& path, unsigned seed) {
  std::mt19937 rng(seed);
  const auto start = std::chrono::steady_clock::now();
  int parsed = 0, rejected = 0;
  for (int i = 0; i < 200 && std::chrono::steady_clock::now() - start < std::chrono::seconds(3); ++i) {
    std::string bytes = original;
    const int kind = static_cast<int>(rng() % 3);
    if (kind == 0) {
      bytes.resize(rng() % bytes.size());  // truncation
    } else {
      const int flips = 1 + static_cast<int>(rng() % 8);
      for (int f = 0; f < flips; ++f) bytes[rng() % bytes.size()] = static_cast<char>(rng());
    }
    std::ofstream(path, std::ios::binary) << bytes;
    try {
      const GltfSummary s = summarize_gltf(path);
      EXPECT_GE(s.keys, 0);
      ++parsed;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      ++rejected;
    }
  }
  EXPECT_GT(parsed + rejected, 20);
}

TEST(GltfSummaryFuzz, MutatedFilesNeverCrash) {
  const auto m = smooth_motion(8, 30, 51);
  const std::string dir = temp_dir("fuzz");
  write_gltf(dir + "/dance.glb", m);
  write_gltf(dir + "/dance.gltf", m);
  fuzz(slurp(dir + "/dance.glb"), dir + "/mutant.glb", 1);
  // The .gltf's JSON is mutated; its .bin stays beside it under the name it references.
  fuzz(slurp(dir + "/dance.gltf"), dir + "/mutant.gltf", 2);
}

}  // namespace
}  // namespace dancenet::exporter
