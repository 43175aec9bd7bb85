// `dancenet fit` end to end: JSON fields (DESIGN.md), methods ordered by error, --beats
// files, and one-line failures.
#include "dancenet/audio/io.hpp"
#include "dancenet/synth/groove_song.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/skeleton.hpp"
#include "test_util.hpp"

#include "common/command.hpp"
#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace dancenet::motion {
namespace {

using test::run_dancenet;

TEST(FitCli, ReportsEveryMethodInDesignJson) {
  const test::TempDir dir;
  const Motion m = testing::smooth_motion(smpl_skeleton(), 121, 30, 21, 1.2f);
  write_bvh(dir.file("clip.bvh"), m);
  const test::CommandResult r = run_dancenet("fit " + dir.file("clip.bvh") + " --interval 0.5 --json");
  ASSERT_EQ(r.status, 0) << r;
  const auto j = nlohmann::json::parse(r.out);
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
    std::ofstream b(dir.file("beats.txt"));
    for (int k = 0; k <= 8; ++k) b << k * 0.5 << "\n";
  }
  const test::CommandResult r2 = run_dancenet("fit " + dir.file("clip.bvh") + " --beats " + dir.file("beats.txt") + " --json");
  ASSERT_EQ(r2.status, 0) << r2;
  EXPECT_NEAR(nlohmann::json::parse(r2.out)["methods"]["paper"]["rot_rms_deg"].get<double>(), paper, 1e-9);
}

TEST(FitCli, MusicBeatsBecomeTheKeys) {
  // A 120 BPM synthetic song: its tracked beats, 0.5 s apart, split a 6 s motion into
  // intervals of 15 frames.
  const test::TempDir dir;
  synth::SongSpec spec;
  spec.seconds = 6.5;
  const synth::GrooveSong song = synth::make_song(spec);
  audio::write_audio(dir.file("song.wav"), song.samples, song.sample_rate);
  write_bvh(dir.file("dance.bvh"), testing::smooth_motion(smpl_skeleton(), 181, 30, 23));
  const test::CommandResult r = run_dancenet("fit " + dir.file("dance.bvh") + " --music " + dir.file("song.wav") + " --json");
  ASSERT_EQ(r.status, 0) << r;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GE(j["intervals"].get<int>(), 8);
  EXPECT_LE(j["intervals"].get<int>(), 12);
  EXPECT_GT(j["methods"]["paper"]["rot_rms_deg"].get<double>(), 0);
  EXPECT_TRUE(test::fails_with_one_clear_line(
      run_dancenet("fit " + dir.file("dance.bvh") + " --music " + dir.file("absent.wav")), dir.file("absent.wav")));
}

TEST(FitCli, FailsWithOneLineNamingTheInput) {
  const test::TempDir dir;
  EXPECT_TRUE(test::fails_with_one_clear_line(run_dancenet("fit " + dir.file("absent.bvh") + " --interval 0.5"),
                                              dir.file("absent.bvh")));
  write_bvh(dir.file("short.bvh"), testing::smooth_motion(smpl_skeleton(), 10, 30, 22));
  EXPECT_TRUE(test::fails_with_one_clear_line(run_dancenet("fit " + dir.file("short.bvh") + " --interval 5"),
                                              dir.file("short.bvh"), "fewer than 2 key times"));
  const std::string beats = dir.write("bad_beats.txt", "0.0\nbeat\n");
  EXPECT_TRUE(test::fails_with_one_clear_line(run_dancenet("fit " + dir.file("short.bvh") + " --beats " + beats),
                                              beats + ": line 2"));
}

}  // namespace
}  // namespace dancenet::motion
