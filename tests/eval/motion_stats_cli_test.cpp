// `dancenet eval --motions DIR` alone: the motion statistics of a folder of dances (text and
// JSON), and one clear error line for a missing folder, an empty folder and a corrupt file.
#include "dancenet/eval/motion_stats.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace dancenet::eval {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    char tmpl[] = "/tmp/dancenet-stats-XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~TempDir() { fs::remove_all(path); }
};

// Runs the binary, returns (exit status, stdout + stderr).
std::pair<int, std::string> run(const std::string& args) {
  const std::string cmd = std::string(DANCENET_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WEXITSTATUS(status), out};
}

// A SMPL dance: the arms swing at `hz`, the body drifts forward at `speed` m/s; beats every
// 0.5 s when `beats`.
motion::Motion dance(double hz, float speed, bool beats) {
  motion::Motion m;
  m.skeleton = motion::smpl_skeleton();
  m.fps = 30;
  for (int t = 0; t < 120; ++t) {
    m.root_positions.emplace_back(0, 0.9f, speed * t / 30.0f);
    for (int j = 0; j < 24; ++j) {
      const float a = j == 16 || j == 17 ? 0.7f * std::sin(float(2 * M_PI * hz * t / 30.0 + 0.3)) : 0.0f;
      m.local_rotations.emplace_back(Eigen::AngleAxisf(a, Eigen::Vector3f::UnitZ()));
    }
  }
  if (beats)
    for (double b = 0.25; b < 4; b += 0.5) m.beats.push_back(b);
  return m;
}

int lines(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }

TEST(MotionStatsCommand, ReportsEveryDanceOfAFolderAndTheSet) {
  TempDir dir;
  const std::string a = (dir.path / "a.json").string(), b = (dir.path / "b.json").string();
  motion::write_motion_json(a, dance(1.0, 0.2f, true));
  motion::write_motion_json(b, dance(2.0, 0.0f, false));  // no beats: no key-pose figure

  auto [status, out] = run("eval --motions " + dir.path.string() + " --json");
  ASSERT_EQ(status, 0) << out;
  const nlohmann::json j = nlohmann::json::parse(out)["motion_stats"];
  EXPECT_EQ(j["count"], 2);
  // The figures are the library's of the files as read back.
  const MotionStats sa = motion_stats(motion::read_motion(a)), sb = motion_stats(motion::read_motion(b));
  for (const std::string& name : {"speed_mps", "stops_per_s", "pose_var_m2", "planted_ankle_speed_mps"}) {
    EXPECT_NEAR(j["dances"]["a.json"][name].get<double>(), *sa.at(name), 1e-12) << name;
    EXPECT_NEAR(j["dances"]["b.json"][name].get<double>(), *sb.at(name), 1e-12) << name;
    EXPECT_NEAR(j["median"][name].get<double>(), (*sa.at(name) + *sb.at(name)) / 2, 1e-12) << name;
  }
  EXPECT_NEAR(sb.stops_per_s, 4.0, 0.6) << "the 2 Hz swing stops about 4 times a second";
  EXPECT_NEAR(j["dances"]["a.json"]["distinct_key_poses"].get<double>(), *sa.distinct_key_poses, 1e-12);
  EXPECT_TRUE(j["dances"]["b.json"]["distinct_key_poses"].is_null());
  EXPECT_DOUBLE_EQ(j["median"]["distinct_key_poses"].get<double>(), *sa.distinct_key_poses);
  EXPECT_TRUE(j["between_dance_distance_m"].is_number());

  auto [status2, text] = run("eval --motions " + dir.path.string());
  ASSERT_EQ(status2, 0) << text;
  for (const char* row : {"a.json", "b.json", "median", "between-dance distance"})
    EXPECT_NE(text.find(row), std::string::npos) << row << "\n" << text;
  EXPECT_EQ(text.find("NPSS"), std::string::npos) << "no scoring without ground truth\n" << text;
}

TEST(MotionStatsCommand, ScoringAlsoReportsTheStatisticsOfBothSets) {
  TempDir gen, ref;
  for (int i = 0; i < 2; ++i) {
    const std::string name = "song" + std::to_string(i) + ".json";
    motion::write_motion_json((ref.path / name).string(), dance(1.0 + i, 0.1f, true));
    motion::write_motion_json((gen.path / name).string(), dance(1.5 + i, 0.3f, false));  // beats from the truth
  }
  auto [status, out] = run("eval --motions " + gen.path.string() + " --reference " + ref.path.string() + " --json");
  ASSERT_EQ(status, 0) << out;
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_TRUE(j["metrics"]["NPSS"].is_number());
  motion::Motion made = motion::read_motion((gen.path / "song1.json").string());
  made.beats = motion::read_motion((ref.path / "song1.json").string()).beats;
  const MotionStats expected = motion_stats(made);
  const nlohmann::json& g = j["motion_stats"]["generated"]["dances"]["song1"];
  EXPECT_NEAR(g["speed_mps"].get<double>(), expected.speed_mps, 1e-12);
  EXPECT_NEAR(g["distinct_key_poses"].get<double>(), *expected.distinct_key_poses, 1e-12);
  EXPECT_EQ(j["motion_stats"]["ground_truth"]["count"], 2);
  EXPECT_TRUE(j["motion_stats"]["ground_truth"]["median"]["speed_mps"].is_number());

  auto [status2, text] = run("eval --motions " + gen.path.string() + " --reference " + ref.path.string());
  ASSERT_EQ(status2, 0) << text;
  EXPECT_NE(text.find("motion statistics: generated"), std::string::npos) << text;
  EXPECT_NE(text.find("motion statistics: ground truth"), std::string::npos) << text;
}

TEST(MotionStatsCommand, MissingEmptyAndCorruptFoldersAreOneLineErrors) {
  TempDir empty, corrupt;
  motion::write_motion_json((corrupt.path / "good.json").string(), dance(1.0, 0.1f, true));
  std::ofstream((corrupt.path / "bad.json").string()) << "{\"fps\": 30, \"root_positions\": [[0, 1";
  const std::pair<std::string, std::string> cases[] = {
      {"/nonexistent-dancenet-folder", "not a directory"},
      {empty.path.string(), "no motion files"},
      {corrupt.path.string(), "bad.json"},
  };
  for (const auto& [folder, message] : cases) {
    auto [status, out] = run("eval --motions " + folder);
    EXPECT_NE(status, 0) << folder;
    EXPECT_NE(out.find(message), std::string::npos) << out;
    EXPECT_EQ(lines(out), 1) << out;
  }
  auto [status, out] = run("eval --motions " + empty.path.string() + " --baselines");
  EXPECT_NE(status, 0) << "--baselines needs ground truth";
  EXPECT_NE(out.find("--baselines"), std::string::npos) << out;
}

}  // namespace
}  // namespace dancenet::eval
