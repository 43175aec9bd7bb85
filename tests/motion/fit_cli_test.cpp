// `dancenet fit` end to end: JSON fields (DESIGN.md), methods ordered by error, --beats
// files, and one-line failures.
#include "dancenet/audio/io.hpp"
#include "dancenet/synth/groove_song.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/skeleton.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

namespace dancenet::motion {
namespace {

// Runs the binary; returns its exit status and stdout+stderr.
int run(const std::string& args, std::string& out) {
  FILE* p = popen((std::string(DANCENET_BINARY) + " " + args + " 2>&1").c_str(), "r");
  out.clear();
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(FitCli, ReportsEveryMethodInDesignJson) {
  const std::string dir = testing::temp_dir();
  const Motion m = testing::smooth_motion(smpl_skeleton(), 121, 30, 21, 1.2f);
  write_bvh(dir + "/clip.bvh", m);
  std::string out;
  ASSERT_EQ(run("fit " + dir + "/clip.bvh --interval 0.5 --json", out), 0) << out;
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["frames"], 121);
  EXPECT_EQ(j["fps"], 30.0);
  EXPECT_EQ(j["intervals"], 8);
  EXPECT_EQ(j["moving_joints"], 24);
  for (const char* name : {"paper", "lsq", "continuous", "joint", "thirds"})
    for (const char* k : {"rot_rms_deg", "rot_max_deg", "pos_rms_cm", "pos_max_cm", "seconds"})
      EXPECT_TRUE(j["methods"][name][k].is_number()) << name << " " << k;
  const double paper = j["methods"]["paper"]["rot_rms_deg"], lsq = j["methods"]["lsq"]["rot_rms_deg"];
  EXPECT_GT(paper, 0);
  EXPECT_LT(lsq, paper);
  EXPECT_LE(j["methods"]["continuous"]["rot_rms_deg"].get<double>(), lsq * 1.001);
  EXPECT_LE(j["methods"]["joint"]["rot_rms_deg"].get<double>(),
            j["methods"]["continuous"]["rot_rms_deg"].get<double>() * 1.001);

  // --beats: one time per line; the same keys give the same figures.
  {
    std::ofstream b(dir + "/beats.txt");
    for (int k = 0; k <= 8; ++k) b << k * 0.5 << "\n";
  }
  std::string out2;
  ASSERT_EQ(run("fit " + dir + "/clip.bvh --beats " + dir + "/beats.txt --json", out2), 0) << out2;
  EXPECT_NEAR(nlohmann::json::parse(out2)["methods"]["paper"]["rot_rms_deg"].get<double>(), paper, 1e-9);
}

TEST(FitCli, MusicBeatsBecomeTheKeys) {
  // A 120 BPM synthetic song: its tracked beats, 0.5 s apart, split a 6 s motion into
  // intervals of 15 frames.
  const std::string dir = testing::temp_dir();
  synth::SongSpec spec;
  spec.seconds = 6.5;
  const synth::GrooveSong song = synth::make_song(spec);
  audio::write_audio(dir + "/song.wav", song.samples, song.sample_rate);
  write_bvh(dir + "/dance.bvh", testing::smooth_motion(smpl_skeleton(), 181, 30, 23));
  std::string out;
  ASSERT_EQ(run("fit " + dir + "/dance.bvh --music " + dir + "/song.wav --json", out), 0) << out;
  const auto j = nlohmann::json::parse(out);
  EXPECT_GE(j["intervals"].get<int>(), 8);
  EXPECT_LE(j["intervals"].get<int>(), 12);
  EXPECT_GT(j["methods"]["paper"]["rot_rms_deg"].get<double>(), 0);
  EXPECT_EQ(run("fit " + dir + "/dance.bvh --music " + dir + "/absent.wav", out), 1);
  EXPECT_NE(out.find("absent.wav"), std::string::npos) << out;
}

TEST(FitCli, FailsWithOneLineNamingTheInput) {
  const std::string dir = testing::temp_dir();
  std::string out;
  EXPECT_EQ(run("fit " + dir + "/absent.bvh --interval 0.5", out), 1);
  EXPECT_NE(out.find("absent.bvh"), std::string::npos) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  const Motion m = testing::smooth_motion(smpl_skeleton(), 10, 30, 22);
  write_bvh(dir + "/short.bvh", m);
  EXPECT_EQ(run("fit " + dir + "/short.bvh --interval 5", out), 1);
  EXPECT_NE(out.find("fewer than 2 key times"), std::string::npos) << out;
  std::ofstream(dir + "/bad_beats.txt") << "0.0\nbeat\n";
  EXPECT_EQ(run("fit " + dir + "/short.bvh --beats " + dir + "/bad_beats.txt", out), 1);
  EXPECT_NE(out.find("bad_beats.txt: line 2"), std::string::npos) << out;
}

}  // namespace
}  // namespace dancenet::motion
