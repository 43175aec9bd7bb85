// `dancenet eval --motions DIR` alone: the motion statistics of a folder of dances (text and
// JSON), and one clear error line for a missing folder, an empty folder and a corrupt file.
#include "dancenet/eval/motion_stats.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/skeleton.hpp"

#include "common/command.hpp"
#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace dancenet::eval {
namespace {

using test::run_dancenet;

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

TEST(MotionStatsCommand, ReportsEveryDanceOfAFolderAndTheSet) {
  const test::TempDir dir;
  const std::string a = dir.file("a.json"), b = dir.file("b.json");
  motion::write_motion_json(a, dance(1.0, 0.2f, true));
  motion::write_motion_json(b, dance(2.0, 0.0f, false));  // no beats: no key-pose figure

  const test::CommandResult r = run_dancenet("eval --motions " + dir.path() + " --json");
  ASSERT_EQ(r.status, 0) << r;
  const nlohmann::json j = nlohmann::json::parse(r.out)["motion_stats"];
  EXPECT_EQ(j["count"], 2);
  // The figures are the library's of the files as read back.
  const MotionStats sa = motion_stats(motion::read_motion(a)), sb = motion_stats(motion::read_motion(b));
  for (const char* name : {"speed_mps", "stops_per_s", "pose_var_m2", "planted_ankle_speed_mps"}) {
    EXPECT_NEAR(j["dances"]["a.json"][name].get<double>(), *sa.at(name), 1e-12) << name;
    EXPECT_NEAR(j["dances"]["b.json"][name].get<double>(), *sb.at(name), 1e-12) << name;
    EXPECT_NEAR(j["median"][name].get<double>(), (*sa.at(name) + *sb.at(name)) / 2, 1e-12) << name;
  }
  EXPECT_NEAR(sb.stops_per_s, 4.0, 0.6) << "the 2 Hz swing stops about 4 times a second";
  EXPECT_NEAR(j["dances"]["a.json"]["distinct_key_poses"].get<double>(), *sa.distinct_key_poses, 1e-12);
  EXPECT_TRUE(j["dances"]["b.json"]["distinct_key_poses"].is_null());
  EXPECT_DOUBLE_EQ(j["median"]["distinct_key_poses"].get<double>(), *sa.distinct_key_poses);
  EXPECT_TRUE(j["between_dance_distance_m"].is_number());

  const test::CommandResult text = run_dancenet("eval --motions " + dir.path());
  ASSERT_EQ(text.status, 0) << text;
  for (const char* row : {"a.json", "b.json", "median", "between-dance distance"})
    EXPECT_NE(text.out.find(row), std::string::npos) << row << "\n" << text;
  EXPECT_EQ(text.out.find("NPSS"), std::string::npos) << "no scoring without ground truth\n" << text;
}

TEST(MotionStatsCommand, ScoringAlsoReportsTheStatisticsOfBothSets) {
  const test::TempDir gen, ref;
  for (int i = 0; i < 2; ++i) {
    const std::string name = "song" + std::to_string(i) + ".json";
    motion::write_motion_json(ref.file(name), dance(1.0 + i, 0.1f, true));
    motion::write_motion_json(gen.file(name), dance(1.5 + i, 0.3f, false));  // beats from the truth
  }
  const test::CommandResult r = run_dancenet("eval --motions " + gen.path() + " --reference " + ref.path() + " --json");
  ASSERT_EQ(r.status, 0) << r;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["metrics"]["NPSS"].is_number());
  motion::Motion made = motion::read_motion(gen.file("song1.json"));
  made.beats = motion::read_motion(ref.file("song1.json")).beats;
  const MotionStats expected = motion_stats(made);
  const nlohmann::json& g = j["motion_stats"]["generated"]["dances"]["song1"];
  EXPECT_NEAR(g["speed_mps"].get<double>(), expected.speed_mps, 1e-12);
  EXPECT_NEAR(g["distinct_key_poses"].get<double>(), *expected.distinct_key_poses, 1e-12);
  EXPECT_EQ(j["motion_stats"]["ground_truth"]["count"], 2);
  EXPECT_TRUE(j["motion_stats"]["ground_truth"]["median"]["speed_mps"].is_number());

  const test::CommandResult text = run_dancenet("eval --motions " + gen.path() + " --reference " + ref.path());
  ASSERT_EQ(text.status, 0) << text;
  EXPECT_NE(text.out.find("motion statistics: generated"), std::string::npos) << text;
  EXPECT_NE(text.out.find("motion statistics: ground truth"), std::string::npos) << text;
}

TEST(MotionStatsCommand, MissingEmptyAndCorruptFoldersAreOneLineErrors) {
  const test::TempDir empty, corrupt;
  motion::write_motion_json(corrupt.file("good.json"), dance(1.0, 0.1f, true));
  const std::string bad = corrupt.write("bad.json", "{\"fps\": 30, \"root_positions\": [[0, 1");
  const std::string missing = "/nonexistent-dancenet-folder";
  EXPECT_TRUE(test::fails_with_one_clear_line(run_dancenet("eval --motions " + missing), missing, "not a directory"));
  EXPECT_TRUE(test::fails_with_one_clear_line(run_dancenet("eval --motions " + empty.path()), empty.path(),
                                              "no motion files"));
  EXPECT_TRUE(test::fails_with_one_clear_line(run_dancenet("eval --motions " + corrupt.path()), bad));
  // An option error (CLI11's: exit status 105, a second line pointing to --help).
  const test::CommandResult r = run_dancenet("eval --motions " + empty.path() + " --baselines");
  EXPECT_NE(r.status, 0) << "--baselines needs ground truth";
  EXPECT_NE(r.err.find("--baselines"), std::string::npos) << r;
}

}  // namespace
}  // namespace dancenet::eval
