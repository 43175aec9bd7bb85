// The moves cut from the shipped real dance clips: how many, how long, how they move.
#include "dancenet/synth/real_moves.hpp"

#include "dancenet/data/mocap_clips.hpp"

#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

namespace dancenet::synth {
namespace {

TEST(RealMoves, ShippedClipsGiveHundredsOfBeatSizedMoves) {
  const std::vector<Move>& moves = shipped_real_moves();
  std::map<std::string, int> per_clip;
  std::vector<float> bpm, energy;
  for (const Move& m : moves) {
    EXPECT_EQ(m.family, MoveFamily::Real);
    EXPECT_TRUE(m.beats == 1 || m.beats == 2) << m.name;
    ++per_clip[m.name.substr(5, m.name.rfind('/') - 5)];
    if (m.beats == 1) bpm.push_back(m.natural_bpm), energy.push_back(m.energy);
  }
  std::sort(bpm.begin(), bpm.end());
  std::sort(energy.begin(), energy.end());
  const size_t n = bpm.size();
  std::printf("%zu moves (%zu one-beat) from %zu clips; natural BPM p10 %.0f median %.0f p90 %.0f; "
              "energy (m/beat) p10 %.3f median %.3f p90 %.3f\n",
              moves.size(), n, per_clip.size(), bpm[n / 10], bpm[n / 2], bpm[9 * n / 10], energy[n / 10], energy[n / 2],
              energy[9 * n / 10]);
  for (const auto& [clip, count] : per_clip) std::printf("  %-24s %d\n", clip.c_str(), count);
  EXPECT_GE(n, 300u);
  EXPECT_EQ(per_clip.size(), 14u);  // every free clip contributes; the non-free one is not there
  // Kinematic beats of real dance fall at dance tempi.
  EXPECT_GT(bpm[n / 2], 70);
  EXPECT_LT(bpm[n / 2], 160);
  // Real dance moves: a median main joint travels a few decimetres per beat.
  EXPECT_GT(energy[n / 2], 0.1);
  EXPECT_LT(energy[n / 2], 1.0);
}

TEST(RealMoves, MovesStartFacingForwardAtTheOrigin) {
  for (const Move& m : shipped_real_moves()) {
    const Eigen::Vector3f f = m.rotations[0][0] * Eigen::Vector3f::UnitZ();
    ASSERT_NEAR(std::atan2(f.x(), f.z()), 0, 1e-3) << m.name;
    ASSERT_EQ(m.root[0].x(), 0);
    ASSERT_EQ(m.root[0].z(), 0);
  }
}

TEST(RealMoves, DefectiveFramesAreLeftOut) {
  // The Indian dance clip's left wrist flips by ~180° between frames: no unit of it may
  // hold a joint turning faster than the cut-off.
  for (const Move& m : shipped_real_moves()) {
    if (m.name.find("indian") == std::string::npos) continue;
    for (int s = 1; s < m.samples(); ++s)
      for (int j = 0; j < kMoveJoints; ++j)
        ASSERT_LT(m.rotations[s][j].angularDistance(m.rotations[s - 1][j]), 1.2f) << m.name << " joint " << j;
  }
}

TEST(RealMoves, AFolderWithoutFreeClipsIsRefused) {
  namespace fs = std::filesystem;
  const test::TempDir dir;
  EXPECT_TRUE(test::throws_one_clear_line([&] { real_moves(dir.path()); }, dir.path()));
  // Only a non-commercial clip: nothing may be learnt from it.
  fs::copy_file(std::string(DANCENET_TEST_DATA) + "/mocap/clips.json", dir.file("clips.json"));
  fs::copy_file(std::string(DANCENET_TEST_DATA) + "/mocap/bandai1_dance-short_normal_001.bvh",
                dir.file("bandai1_dance-short_normal_001.bvh"));
  EXPECT_THROW(real_moves(dir.path()), std::runtime_error);
}

}  // namespace
}  // namespace dancenet::synth
