// `dancenet info` on our glTF files and motion files, and its one-line errors.
#include "dancenet/export/export.hpp"

#include "export/export_test_util.hpp"

#include "common/command.hpp"
#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace dancenet::exporter {
namespace {

using namespace testing;
using test::run_dancenet;

TEST(InfoCommand, DescribesAGltfFile) {
  const auto m = smooth_motion(61, 30, 41);
  const test::TempDir tmp;
  const std::string path = tmp.file("dance.glb");
  ExportOptions opt;
  opt.gltf.song = "song.ogg";
  opt.gltf.tempo_bpm = 125;
  export_motion(path, m, opt);
  const test::CommandResult r = run_dancenet("info '" + path + "' --json");
  ASSERT_EQ(r.status, 0) << r;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["kind"], "gltf");
  EXPECT_EQ(j["joints"].size(), 24u);
  EXPECT_EQ(j["joints"][0], "Pelvis");
  EXPECT_EQ(j["keys"], 61);
  EXPECT_NEAR(j["duration_s"].get<double>(), 2.0, 1e-6);
  EXPECT_EQ(j["interpolation"], nlohmann::json::array({"LINEAR"}));
  EXPECT_EQ(j["extras"]["song"], "song.ogg");
  const test::CommandResult text = run_dancenet("info '" + path + "'");
  ASSERT_EQ(text.status, 0) << text;
  EXPECT_NE(text.out.find("61 keys"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("L_Shoulder"), std::string::npos) << text.out;
}

TEST(InfoCommand, DescribesAMotionFile) {
  const auto m = smooth_motion(45, 30, 42);
  const test::TempDir tmp;
  const std::string path = tmp.file("dance.bvh");
  export_motion(path, m);
  const test::CommandResult r = run_dancenet("info '" + path + "' --json");
  ASSERT_EQ(r.status, 0) << r;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["kind"], "motion");
  EXPECT_EQ(j["frames"], 45);
  EXPECT_EQ(j["fps"], 30.0);
}

TEST(InfoCommand, BadFilesGiveOneLine) {
  const test::TempDir tmp;
  for (const std::string& f : {tmp.file("missing.glb"), tmp.file("x.txt")})
    EXPECT_TRUE(test::fails_with_one_clear_line(run_dancenet("info '" + f + "'"), f));
}

}  // namespace
}  // namespace dancenet::exporter
