// retarget_to_smpl: exact recovery of a SMPL dance from a rig with another rest pose (A-pose,
// rotated, scaled), and on five real clips (four CMU ones of data/mocap, Bandai's of
// tests/fixtures/mocap): upright at every
// frame, SMPL bone directions following the source's, and prepare's upright check passing.
#include "dancenet/audio/io.hpp"
#include "dancenet/data/prepare.hpp"
#include "dancenet/data/retarget.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/skeleton.hpp"

#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

namespace dancenet::data {
namespace {

namespace fs = std::filesystem;
using Eigen::AngleAxisf;
using Eigen::Quaternionf;
using Eigen::Vector3f;

float angle_deg(const Vector3f& a, const Vector3f& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0f / float(M_PI);
}

// SMPL's topology under Mixamo names (smpl_joint_map must pair them back).
const std::vector<std::string> kMixamo = {
    "Hips", "LeftUpLeg", "RightUpLeg", "Spine", "LeftLeg", "RightLeg", "Spine1", "LeftFoot",
    "RightFoot", "Spine2", "LeftToeBase", "RightToeBase", "Neck", "LeftShoulder", "RightShoulder", "Head",
    "LeftArm", "RightArm", "LeftForeArm", "RightForeArm", "LeftHand", "RightHand", "LeftHandMiddle1", "RightHandMiddle1"};

// A rig whose rest pose is SMPL in pose `rest` (local rotations), scaled by `k`, and the
// source motion that puts it exactly where `dance` puts SMPL (times k).
motion::Motion rig_playing(const motion::Motion& dance, const std::vector<Quaternionf>& rest, float k) {
  const motion::Skeleton& smpl = motion::smpl_skeleton();
  const int J = smpl.joints(), T = dance.frames();
  std::vector<Quaternionf> rest_world(J);
  std::vector<Vector3f> rest_pos(J);
  motion::forward_kinematics_frame(smpl, Vector3f::Zero(), rest.data(), rest_pos.data(), rest_world.data());
  motion::Motion src;
  src.skeleton.names = kMixamo;
  src.skeleton.parents = smpl.parents;
  src.skeleton.offsets.assign(J, Vector3f::Zero());
  for (int j = 1; j < J; ++j) src.skeleton.offsets[j] = k * (rest_pos[j] - rest_pos[smpl.parents[j]]);
  src.fps = dance.fps;
  const motion::WorldPose w = motion::forward_kinematics(dance);
  std::vector<Quaternionf> world(size_t(T) * J);
  for (int t = 0; t < T; ++t)
    for (int j = 0; j < J; ++j) world[size_t(t) * J + j] = w.rotations[size_t(t) * J + j] * rest_world[j].conjugate();
  src.local_rotations = motion::world_to_local(src.skeleton, world);
  for (int t = 0; t < T; ++t) src.root_positions.push_back(k * dance.root_positions[t]);
  return src;
}

TEST(Retarget, RecoversTheDanceFromARigWithAnotherRestPose) {
  const motion::Skeleton& smpl = motion::smpl_skeleton();
  const int J = smpl.joints(), T = 12;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  motion::Motion dance;
  dance.skeleton = smpl;
  for (int t = 0; t < T; ++t) {
    dance.root_positions.push_back(Vector3f(u(rng), 0.9f + 0.1f * u(rng), u(rng)));
    for (int j = 0; j < J; ++j)
      dance.local_rotations.push_back(Quaternionf(AngleAxisf(1.0f * u(rng), Vector3f(u(rng), u(rng), u(rng)).normalized())));
  }
  // Rest: lying on its back facing up (the whole rig turned 90° about x), arms down in an
  // A-pose, knees and elbows a little bent, every limb twisted about its own bone.
  std::vector<Quaternionf> rest(J, Quaternionf::Identity());
  rest[0] = AngleAxisf(-float(M_PI) / 2, Vector3f::UnitX());
  rest[16] = AngleAxisf(-0.8f, Vector3f::UnitZ()) * AngleAxisf(0.5f, Vector3f::UnitX());
  rest[17] = AngleAxisf(0.8f, Vector3f::UnitZ()) * AngleAxisf(-0.4f, Vector3f::UnitX());
  rest[4] = AngleAxisf(0.3f, Vector3f::UnitX()) * AngleAxisf(0.7f, Vector3f::UnitY());
  rest[5] = AngleAxisf(0.2f, Vector3f::UnitX());
  rest[18] = AngleAxisf(0.4f, Vector3f::UnitY());
  rest[1] = AngleAxisf(0.6f, Vector3f::UnitY());
  const float k = 1.3f;
  const motion::Motion rig = rig_playing(dance, rest, k);
  // The pelvis's two directions are rigid in it, so its correction is its rest rotation.
  std::vector<Quaternionf> rest_world(J);
  std::vector<Vector3f> rest_pos(J);
  motion::forward_kinematics_frame(smpl, Vector3f::Zero(), rest.data(), rest_pos.data(), rest_world.data());
  const std::vector<Quaternionf> corr = rest_corrections(rig.skeleton, motion::smpl_joint_map(rig.skeleton));
  EXPECT_LT(corr[0].angularDistance(rest_world[0]), 1e-4f);
  const motion::Motion out = retarget_to_smpl(rig, "rig");
  ASSERT_EQ(out.skeleton.names, smpl.names);
  ASSERT_EQ(out.frames(), T);
  const motion::WorldPose a = motion::forward_kinematics(dance), b = motion::forward_kinematics(out);
  float worst = 0;
  for (size_t i = 0; i < a.positions.size(); ++i) worst = std::max(worst, (a.positions[i] - b.positions[i]).norm());
  EXPECT_LT(worst, 1e-4f) << "the SMPL joints should land where the dance put them (root scaled back by 1/k)";
  // Without the rest correction the same rig lies down: the head would not be above the pelvis.
  EXPECT_GT(b.positions[15].y() - b.positions[0].y(), 0.0f);
}

TEST(Retarget, SmplNamedMotionIsUnchangedAndTooFewJointsIsAnError) {
  motion::Motion m;
  m.skeleton = motion::smpl_skeleton();
  m.root_positions.assign(2, Vector3f(0, 1, 0));
  m.local_rotations.assign(2 * 24, Quaternionf(AngleAxisf(0.3f, Vector3f::UnitY())));
  const motion::Motion out = retarget_to_smpl(m, "x");
  EXPECT_TRUE(out.local_rotations[5].isApprox(m.local_rotations[5]));
  motion::Motion odd;
  odd.skeleton.names = {"Hips", "foo", "bar"};
  odd.skeleton.parents = {-1, 0, 1};
  odd.skeleton.offsets.assign(3, Vector3f(0, 0.1f, 0));
  odd.root_positions.assign(1, Vector3f::Zero());
  odd.local_rotations.assign(3, Quaternionf::Identity());
  try {
    retarget_to_smpl(odd, "odd.bvh");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("odd.bvh"), std::string::npos);
  }
}

struct Clip {
  const char* dir;  // the shipped CMU clips, or the non-commercial Bandai clip kept for tests
  const char* file;
  int first_frame;  // the pirouette's frame 0 is a T-pose the converter added
};
constexpr const char* kCmu = DANCENET_SOURCE_DIR "/data/mocap/";
constexpr const char* kBandai = DANCENET_TEST_DATA "/mocap/";
const Clip kClips[] = {{kCmu, "cmu_threejs_pirouette.bvh", 1}, {kCmu, "cmu05_04_iclone.bvh", 0},
                       {kCmu, "cmu05_07_iclone.bvh", 0},       {kCmu, "cmu05_12_iclone.bvh", 0},
                       {kBandai, "bandai1_dance-short_normal_001.bvh", 0}};

std::string clip_path(const Clip& c) { return std::string(c.dir) + c.file; }

// Every SMPL bone p→j whose ends are both mapped, compared with the source bone between the
// mapped joints, frame by frame. Chain bones (j continues p's chain) are aligned by the
// retarget; the branch bones pelvis→hips and Spine3→collars keep SMPL's rest angles, so
// their error must be a constant offset (small spread about its per-bone mean).
TEST(Retarget, RealClipsStandAndFollowTheSourceBones) {
  const motion::Skeleton& smpl = motion::smpl_skeleton();
  const int J = smpl.joints();
  for (const Clip& c : kClips) {
    motion::Motion src = motion::read_bvh(clip_path(c));
    const int Js = src.skeleton.joints();
    src.root_positions.erase(src.root_positions.begin(), src.root_positions.begin() + c.first_frame);
    src.local_rotations.erase(src.local_rotations.begin(), src.local_rotations.begin() + size_t(c.first_frame) * Js);
    const std::vector<int> map = motion::smpl_joint_map(src.skeleton);
    const motion::Motion out = retarget_to_smpl(src, c.file);
    const int T = out.frames();
    ASSERT_EQ(T, src.frames());
    const motion::WorldPose ws = motion::forward_kinematics(src), wo = motion::forward_kinematics(out);
    int head_up = 0, feet_down = 0, src_head_up = 0, src_feet_down = 0, chain_n = 0;
    double pelvis_height = 0, src_pelvis_height = 0;
    float src_head_when_down = -1;  // highest source head (over its pelvis, m) where SMPL's is not above
    double chain_sq = 0;
    float chain_max = 0;
    std::vector<double> branch_sum(J, 0), branch_sq(J, 0);
    for (int t = 0; t < T; ++t) {
      auto p = [&](int j) { return wo.positions[size_t(t) * J + j]; };
      auto s = [&](int j) { return ws.positions[size_t(t) * Js + map[j]]; };
      head_up += p(15).y() > p(0).y();
      pelvis_height += p(0).y() / T, src_pelvis_height += s(0).y() / T;
      if (p(15).y() <= p(0).y()) src_head_when_down = std::max(src_head_when_down, s(15).y() - s(0).y());
      feet_down += p(10).y() < p(0).y() && p(11).y() < p(0).y();
      src_head_up += s(15).y() > s(0).y();
      src_feet_down += s(10).y() < s(0).y() && s(11).y() < s(0).y();
      for (int j = 1; j < J; ++j) {
        const int q = smpl.parents[j];
        if (map[j] < 0 || map[q] < 0) continue;
        const float e = angle_deg(p(j) - p(q), s(j) - s(q));
        if ((q == 0 && j != 3) || (q == 9 && j != 12)) {
          branch_sum[j] += e, branch_sq[j] += double(e) * e;
        } else {
          chain_sq += double(e) * e, ++chain_n, chain_max = std::max(chain_max, e);
        }
      }
    }
    const double chain_rms = std::sqrt(chain_sq / chain_n);
    double branch_spread = 0, branch_mean = 0;
    for (int j = 0; j < J; ++j) {
      const double m = branch_sum[j] / T;
      branch_mean = std::max(branch_mean, m);
      branch_spread = std::max(branch_spread, std::sqrt(std::max(0.0, branch_sq[j] / T - m * m)));
    }
    std::printf("[retarget] %-36s %4d frames: head above pelvis %5.1f%% (source %5.1f%%), feet below %5.1f%% "
                "(source %5.1f%%), chain bones RMS %.2f° max %.1f°, branch bones offset <= %.1f° spread <= %.2f°, source head where SMPL's is down <= %.2f m, mean pelvis height %.2f m (source %.2f m)\n",
                c.file, T, 100.0 * head_up / T, 100.0 * src_head_up / T, 100.0 * feet_down / T,
                100.0 * src_feet_down / T, chain_rms, chain_max, branch_mean, branch_spread, src_head_when_down,
                pelvis_height, src_pelvis_height);
    EXPECT_GE(head_up, src_head_up - T / 50) << c.file;
    EXPECT_LT(src_head_when_down, 0.2f) << c.file << ": SMPL's head dropped where the source's was well above the pelvis";
    EXPECT_GE(head_up, 0.95 * T) << c.file;
    EXPECT_GE(feet_down, src_feet_down - T / 50) << c.file;
    EXPECT_GE(feet_down, 0.9 * T) << c.file;
    EXPECT_LT(chain_rms, 8.0) << c.file;
    EXPECT_LT(branch_spread, 5.0) << c.file;
  }
}

// prepare's BVH pair code (with its upright check) takes every clip, given music that
// lasts as long as the dance (a 120 BPM click track).
TEST(Retarget, PrepareAcceptsTheRealClips) {
  const test::TempDir dir;
  const fs::path root = dir.path();
  PrepareOptions o;
  o.format = Format::kBvh;
  o.root = root.string();
  for (const Clip& c : kClips) {
    const fs::path bvh = root / c.file;
    fs::copy_file(clip_path(c), bvh, fs::copy_options::overwrite_existing);
    const motion::Motion m = motion::read_bvh(bvh.string());
    const int rate = 22050, n = int((m.duration() + 1.0) * rate);
    std::vector<float> click(n, 0.0f);
    for (int i = 0; i < n; ++i) {
      const double t = std::fmod(double(i) / rate, 0.5);
      click[i] = float(0.8 * std::exp(-t * 60.0) * std::sin(2 * M_PI * 880.0 * t));
    }
    const std::string wav = bvh.stem().string() + ".wav";
    audio::write_audio((root / wav).string(), click, rate);
    PairSource pair;
    pair.name = bvh.stem().string();
    pair.music = wav;
    pair.motion = c.file;
    const SongData s = prepare_pair(pair, o);  // throws "is not upright" when the retarget fails
    EXPECT_GE(s.num_beats(), 8) << c.file;
  }
}

}  // namespace
}  // namespace dancenet::data
