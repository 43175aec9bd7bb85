// The Khronos glTF validator (tools/gltf-validate, npm package gltf-validator installed by
// tools/setup) on our files: no errors and no warnings, in both sampling modes and both
// containers. docs/export.md records the verdict.
#include "dancenet/export/gltf.hpp"

#include "export/export_test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>

namespace dancenet::exporter {
namespace {

using namespace testing;

// The validator's issues object for `path` (fails the test when it cannot run).
nlohmann::json validate(const std::string& path) {
  const std::string cmd = std::string("'") + DANCENET_SOURCE_DIR + "/tools/gltf-validate' '" + path + "' 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + cmd);
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  pclose(pipe);
  try {
    return nlohmann::json::parse(out);
  } catch (const std::exception&) {
    throw std::runtime_error("gltf-validate did not give a report (run tools/setup): " + out);
  }
}

void expect_clean(const std::string& path) {
  const auto issues = validate(path);
  EXPECT_EQ(issues["numErrors"], 0) << path << "\n" << issues.dump(1);
  EXPECT_EQ(issues["numWarnings"], 0) << path << "\n" << issues.dump(1);
  EXPECT_EQ(issues["numInfos"], 0) << path << "\n" << issues.dump(1);
}

TEST(GltfValidator, LinearGlbAndGltfHaveNoErrorsOrWarnings) {
  const auto m = smooth_motion(90, 30, 21);
  const std::string dir = temp_dir("validator_linear");
  GltfOptions opt;
  opt.song = "demo.wav";
  opt.tempo_bpm = 118;
  write_gltf(dir + "/dance.glb", m, opt);
  write_gltf(dir + "/dance.gltf", m, opt);
  expect_clean(dir + "/dance.glb");
  expect_clean(dir + "/dance.gltf");
}

TEST(GltfValidator, CurvesGlbAndGltfHaveNoErrorsOrWarnings) {
  const CurvesDance dance(8, 0.5, 22, 60);
  const auto& m = dance.motion;
  const GltfOptions& opt = dance.options;
  const std::string dir = temp_dir("validator_curves");
  write_gltf(dir + "/dance.glb", m, opt);
  write_gltf(dir + "/dance.gltf", m, opt);
  expect_clean(dir + "/dance.glb");
  expect_clean(dir + "/dance.gltf");
}

TEST(GltfValidator, ReportsErrorsInABrokenFile) {
  // The check above means something only if the validator does flag bad files.
  const std::string dir = temp_dir("validator_broken");
  FILE* f = std::fopen((dir + "/broken.gltf").c_str(), "w");
  std::fputs(R"({"asset":{"version":"2.0"},"nodes":[{"rotation":[0,0,0,2]}],"scenes":[{"nodes":[0]}]})", f);
  std::fclose(f);
  const auto issues = validate(dir + "/broken.gltf");
  EXPECT_GT(issues["numErrors"].get<int>(), 0) << issues.dump(1);
}

}  // namespace
}  // namespace dancenet::exporter
