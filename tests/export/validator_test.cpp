// The Khronos glTF validator (tools/gltf-validate, npm package gltf-validator installed by
// tools/setup) on our files: no errors and no warnings, in both sampling modes and both
// containers. docs/export.md records the verdict.
#include "dancenet/export/gltf.hpp"

#include "export/export_test_util.hpp"

#include "common/command.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>


namespace dancenet::exporter {
namespace {

using namespace testing;

// The validator's issues object for `path` (fails the test when it cannot run).
nlohmann::json validate(const std::string& path) {
  const std::string out =
      test::run_command(std::string("'") + DANCENET_SOURCE_DIR + "/tools/gltf-validate' '" + path + "' 2>&1").out;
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
  const test::TempDir tmp;
  const std::string dir = tmp.path();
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
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  write_gltf(dir + "/dance.glb", m, opt);
  write_gltf(dir + "/dance.gltf", m, opt);
  expect_clean(dir + "/dance.glb");
  expect_clean(dir + "/dance.gltf");
}

TEST(GltfValidator, ReportsErrorsInABrokenFile) {
  // The check above means something only if the validator does flag bad files.
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  FILE* f = std::fopen((dir + "/broken.gltf").c_str(), "w");
  std::fputs(R"({"asset":{"version":"2.0"},"nodes":[{"rotation":[0,0,0,2]}],"scenes":[{"nodes":[0]}]})", f);
  std::fclose(f);
  const auto issues = validate(dir + "/broken.gltf");
  EXPECT_GT(issues["numErrors"].get<int>(), 0) << issues.dump(1);
}

}  // namespace
}  // namespace dancenet::exporter
