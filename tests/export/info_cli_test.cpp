// `dancenet info` on our glTF files and motion files, and its one-line errors.
#include "dancenet/export/export.hpp"

#include "export/export_test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cstdio>

namespace dancenet::exporter {
namespace {

using namespace testing;

struct CliRun {
  int status;
  std::string out;
};

CliRun run(const std::string& args) {
  const std::string cmd = std::string(DANCENET_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(InfoCommand, DescribesAGltfFile) {
  const auto m = smooth_motion(61, 30, 41);
  const std::string path = temp_dir("info") + "/dance.glb";
  ExportOptions opt;
  opt.gltf.song = "song.ogg";
  opt.gltf.tempo_bpm = 125;
  export_motion(path, m, opt);
  const CliRun r = run("info '" + path + "' --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["kind"], "gltf");
  EXPECT_EQ(j["joints"].size(), 24u);
  EXPECT_EQ(j["joints"][0], "Pelvis");
  EXPECT_EQ(j["keys"], 61);
  EXPECT_NEAR(j["duration_s"].get<double>(), 2.0, 1e-6);
  EXPECT_EQ(j["interpolation"], nlohmann::json::array({"LINEAR"}));
  EXPECT_EQ(j["extras"]["song"], "song.ogg");
  const CliRun text = run("info '" + path + "'");
  ASSERT_EQ(text.status, 0);
  EXPECT_NE(text.out.find("61 keys"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("L_Shoulder"), std::string::npos) << text.out;
}

TEST(InfoCommand, DescribesAMotionFile) {
  const auto m = smooth_motion(45, 30, 42);
  const std::string path = temp_dir("info_motion") + "/dance.bvh";
  export_motion(path, m);
  const CliRun r = run("info '" + path + "' --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["kind"], "motion");
  EXPECT_EQ(j["frames"], 45);
  EXPECT_EQ(j["fps"], 30.0);
}

TEST(InfoCommand, BadFilesGiveOneLine) {
  const std::string dir = temp_dir("info_bad");
  for (const std::string& f : {dir + "/missing.glb", dir + "/x.txt"}) {
    const CliRun r = run("info '" + f + "'");
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_EQ(r.out.rfind("dancenet: ", 0), 0u) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
}

}  // namespace
}  // namespace dancenet::exporter
