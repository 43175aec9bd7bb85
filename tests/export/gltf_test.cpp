// glTF export: the file's animation, evaluated per the spec by the tests' own reader,
// reproduces the motion (LINEAR and CUBICSPLINE), joint world positions match forward
// kinematics, the skin and body are well formed, metadata and errors behave.
#include "dancenet/export/gltf.hpp"

#include "dancenet/motion/kinematics.hpp"
#include "export/export_test_util.hpp"
#include "export/gltf_eval.hpp"

#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace dancenet::exporter {
namespace {

using namespace testing;
using test::throws_one_clear_line;
namespace fs = std::filesystem;

// Largest component difference between two quaternions, q and −q being the same rotation.
double quat_error(const Eigen::Vector4d& a, const Eigen::Quaternionf& q) {
  const Eigen::Vector4d b = q.coeffs().cast<double>();
  return std::min((a - b).cwiseAbs().maxCoeff(), (a + b).cwiseAbs().maxCoeff());
}

// Max error of every animated channel of `file` against `m` at the motion's frame times.
struct ChannelErrors {
  double translation = 0, rotation = 0;
  int channels = 0;
};

ChannelErrors compare_with_motion(const tinygltf::Model& g, const motion::Motion& m) {
  ChannelErrors e;
  const auto& anim = g.animations.at(0);
  for (const auto& ch : anim.channels) {
    const auto& s = anim.samplers.at(ch.sampler);
    ++e.channels;
    for (int t = 0; t < m.frames(); ++t) {
      const double time = t / double(m.fps);
      if (ch.target_path == "translation") {
        EXPECT_EQ(ch.target_node, 0);
        const Eigen::VectorXd v = sample(g, s, false, time);
        e.translation = std::max(e.translation, (v - m.root_positions[t].cast<double>()).cwiseAbs().maxCoeff());
      } else {
        EXPECT_EQ(ch.target_path, "rotation");
        const Eigen::Vector4d v = sample(g, s, true, time);
        e.rotation = std::max(e.rotation, quat_error(v, m.rotation(t, ch.target_node).normalized()));
      }
    }
  }
  return e;
}

TEST(GltfExport, LinearKeysReproduceTheMotionAtEveryFrame) {
  const auto m = smooth_motion(61, 30, 1);
  const test::TempDir tmp;
  const std::string path = tmp.file("dance.glb");
  write_gltf(path, m);
  const auto g = load_gltf(path);
  const auto e = compare_with_motion(g, m);
  EXPECT_EQ(e.channels, 1 + m.skeleton.joints());
  EXPECT_LT(e.translation, 1e-5);
  EXPECT_LT(e.rotation, 1e-5);
  for (const auto& s : g.animations[0].samplers) {
    EXPECT_EQ(s.interpolation, "LINEAR");
    EXPECT_EQ(g.accessors[s.input].count, size_t(m.frames()));
  }
}

TEST(GltfExport, LinearRotationBetweenFramesIsTheSlerpOfTheFrames) {
  const auto m = smooth_motion(31, 30, 2);
  const test::TempDir tmp;
  const std::string path = tmp.file("dance.glb");
  write_gltf(path, m);
  const auto g = load_gltf(path);
  const auto& anim = g.animations[0];
  double worst = 0;
  for (const auto& ch : anim.channels) {
    if (ch.target_path != "rotation") continue;
    for (int t = 0; t + 1 < m.frames(); ++t) {
      const double time = (t + 0.3) / m.fps;
      const Eigen::Quaternionf expect = motion::qslerp(m.rotation(t, ch.target_node), m.rotation(t + 1, ch.target_node), 0.3f);
      worst = std::max(worst, quat_error(sample(g, anim.samplers[ch.sampler], true, time), expect));
    }
  }
  EXPECT_LT(worst, 1e-4);
}

TEST(GltfExport, SignFlippedInputStillSlerpsTheShortWay) {
  // q and −q are one rotation; a motion may store either. The file's keys are aligned so a
  // viewer's slerp between frames does not spin the long way round.
  auto m = smooth_motion(20, 30, 6);
  const auto reference = m;
  for (int t = 1; t < m.frames(); t += 2)
    for (int j = 0; j < m.skeleton.joints(); ++j) m.rotation(t, j).coeffs() *= -1;
  const test::TempDir tmp;
  const std::string path = tmp.file("dance.glb");
  write_gltf(path, m);
  const auto g = load_gltf(path);
  double worst = 0;
  for (const auto& ch : g.animations[0].channels) {
    if (ch.target_path != "rotation") continue;
    const auto& s = g.animations[0].samplers[ch.sampler];
    const auto out = floats(g, s.output);
    for (size_t k = 1; k < out.size() / 4; ++k) {
      double dot = 0;
      for (int c = 0; c < 4; ++c) dot += double(out[4 * k + c]) * out[4 * (k - 1) + c];
      EXPECT_GT(dot, 0.0);
    }
    for (int t = 0; t + 1 < m.frames(); ++t) {
      const Eigen::Quaternionf want =
          motion::qslerp(reference.rotation(t, ch.target_node), reference.rotation(t + 1, ch.target_node), 0.5f);
      worst = std::max(worst, quat_error(sample(g, s, true, (t + 0.5) / m.fps), want));
    }
  }
  EXPECT_LT(worst, 1e-4);
}

TEST(GltfExport, JointWorldPositionsMatchForwardKinematics) {
  const auto m = smooth_motion(40, 30, 3);
  const test::TempDir tmp;
  const std::string path = tmp.file("dance.gltf");
  write_gltf(path, m);
  const auto g = load_gltf(path);
  const auto fk = motion::forward_kinematics(m);
  const int J = m.skeleton.joints();
  double worst = 0;
  for (int t = 0; t < m.frames(); ++t) {
    const auto world = world_matrices(g, t / double(m.fps));
    for (int j = 0; j < J; ++j) {
      EXPECT_EQ(g.nodes[j].name, m.skeleton.names[j]);
      const Eigen::Vector3d p = world[j].topRightCorner<3, 1>();
      worst = std::max(worst, (p - fk.positions[size_t(t) * J + j].cast<double>()).norm());
    }
  }
  EXPECT_LT(worst, 1e-4);
}

TEST(GltfExport, InverseBindMatricesInvertTheRestPose) {
  const auto m = smooth_motion(5, 30, 4);
  const test::TempDir tmp;
  const std::string path = tmp.file("dance.glb");
  write_gltf(path, m);
  const auto g = load_gltf(path);
  ASSERT_EQ(g.skins.size(), 1u);
  const auto& skin = g.skins[0];
  const std::vector<float> ibm = floats(g, skin.inverseBindMatrices);
  ASSERT_EQ(ibm.size(), 16 * skin.joints.size());
  const auto rest = world_matrices(g, -1);  // the nodes' own TRS: the bind pose
  for (size_t i = 0; i < skin.joints.size(); ++i) {
    Eigen::Matrix4d inv;
    for (int k = 0; k < 16; ++k) inv(k % 4, k / 4) = ibm[16 * i + k];  // column-major
    EXPECT_LT((inv * rest[skin.joints[i]] - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(), 1e-5) << "joint " << i;
  }
  // The bind pose stands on the floor: the lowest vertex is at y ≈ 0.
  double lowest = 1e9;
  for (const auto& prim : g.meshes[0].primitives) lowest = std::min(lowest, g.accessors[prim.attributes.at("POSITION")].minValues[1]);
  EXPECT_NEAR(lowest, 0.0, 0.02);
}

TEST(GltfExport, SkinnedBodyIsAtTheSceneRootWithUnitWeightsAndOutwardNormals) {
  const auto m = smooth_motion(5, 30, 5);
  const test::TempDir tmp;
  const std::string path = tmp.file("dance.glb");
  write_gltf(path, m);
  const auto g = load_gltf(path);
  const int J = m.skeleton.joints();
  int mesh_node = -1;
  for (size_t i = 0; i < g.nodes.size(); ++i)
    if (g.nodes[i].mesh >= 0) mesh_node = static_cast<int>(i);
  ASSERT_GE(mesh_node, 0);
  EXPECT_EQ(g.nodes[mesh_node].skin, 0);
  for (const auto& n : g.nodes)
    for (int c : n.children) EXPECT_NE(c, mesh_node) << "the skinned mesh node must not have a parent";
  const auto& roots = g.scenes.at(g.defaultScene).nodes;
  EXPECT_NE(std::find(roots.begin(), roots.end(), mesh_node), roots.end());
  EXPECT_NE(std::find(roots.begin(), roots.end(), 0), roots.end());
  ASSERT_EQ(g.meshes.size(), 1u);
  EXPECT_EQ(g.meshes[0].primitives.size(), 3u);  // left, centre, right
  int vertices = 0;
  for (const auto& prim : g.meshes[0].primitives) {
    const auto pos = floats(g, prim.attributes.at("POSITION"));
    const auto nrm = floats(g, prim.attributes.at("NORMAL"));
    const auto w = floats(g, prim.attributes.at("WEIGHTS_0"));
    const auto jt = integers(g, prim.attributes.at("JOINTS_0"));
    const auto idx = integers(g, prim.indices);
    const size_t V = pos.size() / 3;
    vertices += int(V);
    for (size_t v = 0; v < V; ++v) {
      EXPECT_NEAR(w[4 * v] + w[4 * v + 1] + w[4 * v + 2] + w[4 * v + 3], 1.0, 1e-6);
      for (int c = 0; c < 4; ++c) EXPECT_LT(jt[4 * v + c], unsigned(J));
      EXPECT_NEAR(Eigen::Vector3f(nrm[3 * v], nrm[3 * v + 1], nrm[3 * v + 2]).norm(), 1.0f, 1e-5f);
    }
    ASSERT_EQ(idx.size() % 3, 0u);
    for (size_t i = 0; i < idx.size(); i += 3) {
      auto P = [&](unsigned k) { return Eigen::Vector3f(pos[3 * k], pos[3 * k + 1], pos[3 * k + 2]); };
      auto N = [&](unsigned k) { return Eigen::Vector3f(nrm[3 * k], nrm[3 * k + 1], nrm[3 * k + 2]); };
      const Eigen::Vector3f face = (P(idx[i + 1]) - P(idx[i])).cross(P(idx[i + 2]) - P(idx[i]));
      ASSERT_GT(face.norm(), 0.0f) << "degenerate triangle";
      EXPECT_GT(face.dot(N(idx[i]) + N(idx[i + 1]) + N(idx[i + 2])), 0.0f) << "triangle wound inwards";
    }
  }
  EXPECT_GT(vertices, 1000);
}

TEST(GltfExport, CurvesCarryTheHermiteTracksExactly) {
  const CurvesDance dance(6, 0.45, 7);
  const auto& tracks = dance.tracks;
  const auto& m = dance.motion;
  const GltfOptions& opt = dance.options;
  const test::TempDir tmp;
  const std::string path = tmp.file("dance.gltf");
  write_gltf(path, m, opt);
  const auto g = load_gltf(path);
  for (const auto& s : g.animations[0].samplers) EXPECT_EQ(s.interpolation, "CUBICSPLINE");
  const auto e = compare_with_motion(g, m);
  EXPECT_LT(e.translation, 1e-4);
  EXPECT_LT(e.rotation, 1e-4);
  // Between frames too: the curve is the tracks', not a resampling of the frames.
  double worst = 0;
  for (const auto& ch : g.animations[0].channels) {
    const auto& s = g.animations[0].samplers[ch.sampler];
    for (double t = 0.003; t < 6 * 0.45; t += 0.0071) {
      if (ch.target_path == "translation") {
        for (int c = 0; c < 3; ++c)
          worst = std::max(worst, std::abs(sample(g, s, false, t)[c] - tracks.root_position[c].value(t)));
      } else {
        worst = std::max(worst, quat_error(sample(g, s, true, t), track_rotation(tracks, ch.target_node, t)));
      }
    }
  }
  EXPECT_LT(worst, 1e-4);
  // The translation keys the union of its components' knots: 6 intervals × 3 to 9 segments;
  // rotations key at least as many (their normalised curves get split where needed).
  for (const auto& ch : g.animations[0].channels) {
    const size_t keys = g.accessors[g.animations[0].samplers[ch.sampler].input].count;
    EXPECT_GE(keys, 6u * 3 + 1);
    if (ch.target_path == "translation") {
      EXPECT_LE(keys, 6u * 9 + 1);
    }
  }
}

TEST(GltfExport, GltfReferencesItsBinBesideItAndHoldsTheSameAnimation) {
  const auto m = smooth_motion(20, 60, 8);
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  write_gltf(dir + "/my dance.gltf", m);
  write_gltf(dir + "/my dance.glb", m);
  ASSERT_TRUE(fs::exists(dir + "/my dance.bin"));
  std::ifstream in(dir + "/my dance.gltf");
  const auto json = nlohmann::json::parse(in);
  EXPECT_EQ(json["buffers"][0]["uri"], "my%20dance.bin");
  EXPECT_EQ(json["buffers"][0]["byteLength"], fs::file_size(dir + "/my dance.bin"));
  const auto a = load_gltf(dir + "/my dance.gltf"), b = load_gltf(dir + "/my dance.glb");
  EXPECT_EQ(a.buffers[0].data, b.buffers[0].data);
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << "left a temporary file";
}

TEST(GltfExport, AssetCarriesGeneratorSongTempoAndBeats) {
  auto m = smooth_motion(31, 30, 9);
  GltfOptions opt;
  opt.song = "song.wav";
  opt.tempo_bpm = 120;
  const test::TempDir tmp;
  const std::string path = tmp.file("dance.glb");
  write_gltf(path, m, opt);
  const GltfSummary s = summarize_gltf(path);
  EXPECT_NE(s.generator.find("dancenet"), std::string::npos);
  EXPECT_EQ(s.joints, m.skeleton.names);
  EXPECT_EQ(s.animations, 1);
  EXPECT_EQ(s.channels, 25);
  EXPECT_EQ(s.keys, 31);
  EXPECT_NEAR(s.duration_s, 1.0, 1e-6);
  EXPECT_EQ(s.interpolations, std::vector<std::string>{"LINEAR"});
  const auto extras = nlohmann::json::parse(s.extras_json);
  EXPECT_EQ(extras["song"], "song.wav");
  EXPECT_EQ(extras["tempo_bpm"], 120.0);
  EXPECT_EQ(extras["fps"], 30.0);
  EXPECT_EQ(extras["beats"].size(), m.beats.size());
  EXPECT_EQ(extras["sampling"], "linear");
}

TEST(GltfExport, OneFrameHoldsItsPoseForOneFrame) {
  const auto m = smooth_motion(1, 30, 10);
  const test::TempDir tmp;
  const std::string path = tmp.file("pose.glb");
  write_gltf(path, m);
  const auto g = load_gltf(path);
  const auto e = compare_with_motion(g, m);
  EXPECT_LT(e.rotation, 1e-5);
  EXPECT_EQ(summarize_gltf(path).keys, 2);
}

TEST(GltfExport, UnwritableOutputsGiveAClearMessageAndNoFile) {
  const auto m = smooth_motion(5, 30, 11);
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  EXPECT_TRUE(throws_one_clear_line([&] { write_gltf(dir + "/missing/dance.glb", m); }, dir + "/missing/dance.glb",
                                    "does not exist"));
  EXPECT_TRUE(throws_one_clear_line([&] { write_gltf(dir + "/missing/dance.gltf", m); }, dir + "/missing",
                                    "does not exist"));  // the .bin's folder
  EXPECT_FALSE(fs::exists(dir + "/missing"));
  std::ofstream(dir + "/plain") << "x";
  EXPECT_TRUE(throws_one_clear_line([&] { write_gltf(dir + "/plain/dance.glb", m); }, dir + "/plain/dance.glb",
                                    "not a folder"));
  EXPECT_TRUE(throws_one_clear_line([&] { write_gltf(dir + "/dance.fbx", m); }, dir + "/dance.fbx", ".glb or .gltf"));
  // A folder we may not write to: root ignores permission bits, but not sysfs's.
  std::string locked = dir + "/locked";
  if (::geteuid() == 0) {
    locked = "/sys";
  } else {
    fs::create_directory(locked);
    fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  }
  // The reason is the OS's own words (permission denied, read-only file system, …), so only
  // the form is checked: the message starts by naming the file, then gives a reason.
  const std::string head = "cannot write '" + locked + "/dance.glb': ";
  const std::string msg = test::error_message([&] { write_gltf(locked + "/dance.glb", m); });
  EXPECT_TRUE(test::is_one_clear_line(msg, head));
  EXPECT_EQ(msg.rfind(head, 0), 0u) << msg;
  EXPECT_GT(msg.size(), head.size()) << msg;
  EXPECT_FALSE(fs::exists(locked + "/dance.glb"));
  if (locked != "/sys") fs::permissions(locked, fs::perms::owner_all);
}

TEST(GltfExport, AFailedWriteKeepsTheOldFile) {
  const auto m = smooth_motion(5, 30, 12);
  const test::TempDir tmp;
  const std::string path = tmp.file("dance.glb");
  write_gltf(path, m);
  const auto size = fs::file_size(path);
  auto bad = m;
  bad.root_positions[2].x() = std::nanf("");
  EXPECT_TRUE(throws_one_clear_line([&] { write_gltf(path, bad); }, "glTF export", "not finite"));
  EXPECT_EQ(fs::file_size(path), size);
}

TEST(GltfExport, BadMotionsAreRejected) {
  const test::TempDir tmp;
  const std::string path = tmp.file("dance.glb");
  auto m = smooth_motion(5, 30, 13);
  auto empty = m;
  empty.root_positions.clear();
  empty.local_rotations.clear();
  EXPECT_TRUE(throws_one_clear_line([&] { write_gltf(path, empty); }, "glTF export", "no frames"));
  auto short_rot = m;
  short_rot.local_rotations.pop_back();
  EXPECT_TRUE(throws_one_clear_line([&] { write_gltf(path, short_rot); }, "glTF export", "rotations"));
  auto zero = m;
  zero.rotation(1, 3) = Eigen::Quaternionf(0, 0, 0, 0);
  EXPECT_TRUE(throws_one_clear_line([&] { write_gltf(path, zero); }, "glTF export", "unit"));
  GltfOptions curves;
  curves.sampling = Sampling::curves;
  EXPECT_TRUE(throws_one_clear_line([&] { write_gltf(path, m, curves); }, "glTF export",
                                    "'curves' needs the motion's Hermite tracks"));
  const auto tracks = random_tracks(m.skeleton.joints(), 2, 0.5, 1);
  curves.tracks = &tracks;
  EXPECT_TRUE(throws_one_clear_line([&] { write_gltf(path, m, curves); }, "glTF export", "differs from the motion"));
  EXPECT_FALSE(fs::exists(path));
}

TEST(GltfSummary, UnreadableFilesNameTheFile) {
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  EXPECT_TRUE(throws_one_clear_line([&] { summarize_gltf(dir + "/none.glb"); }, dir + "/none.glb"));
  std::ofstream(dir + "/junk.gltf") << "{ not json";
  EXPECT_TRUE(throws_one_clear_line([&] { summarize_gltf(dir + "/junk.gltf"); }, dir + "/junk.gltf"));
  std::ofstream(dir + "/trunc.glb") << "glTF\x02";
  EXPECT_TRUE(throws_one_clear_line([&] { summarize_gltf(dir + "/trunc.glb"); }, dir + "/trunc.glb"));
}

}  // namespace
}  // namespace dancenet::exporter
