// Our files played by a real consumer: three.js (npm package three, pinned in
// tools/consumers/package-lock.json, installed by tools/setup). tools/consumers/
// three-sample.mjs loads a file with three's GLTFLoader or BVHLoader, plays it with three's
// AnimationMixer (LINEAR slerp, GLTFCubicSplineInterpolant, BVH slerp) and prints bones,
// hierarchy, rest offsets, duration, world positions, local rotations and skinned vertices
// at the times asked; these tests compare them with our own forward kinematics of the
// motion (or of the Hermite tracks) at the same times. docs/export.md lists the tolerances.
#include "dancenet/export/body_mesh.hpp"
#include "dancenet/export/gltf.hpp"
#include "dancenet/motion/formats.hpp"

#include "export/consumer_util.hpp"

#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace dancenet::exporter {
namespace {

using namespace testing;

// What three.js made of one file (three-sample.mjs's JSON).
struct ThreeView {
  nlohmann::json json;
  std::vector<std::string> names;
  std::vector<int> parents;
  Eigen::Vector3d rest(int b) const { return vec(json["bones"][b]["rest"]); }
  Eigen::Vector3d position(int i, int b) const { return vec(json["positions"][i][b]); }
  Eigen::Quaterniond rotation(int i, int b) const {
    const auto& q = json["rotations"][i][b];
    return Eigen::Quaterniond(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
  }
  double duration() const { return json["duration"].get<double>(); }
  int bone(const std::string& name) const {
    for (size_t b = 0; b < names.size(); ++b)
      if (names[b] == name) return int(b);
    return -1;
  }
  static Eigen::Vector3d vec(const nlohmann::json& v) {
    return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
  }
};

// Runs three-sample.mjs on `path` at `times` (one node process per file).
ThreeView three(const std::string& path, const std::vector<double>& times, int skin_stride = 0) {
  std::string cmd = std::string("node '") + DANCENET_SOURCE_DIR + "/tools/consumers/three-sample.mjs' '" + path +
                    "' --skin-stride " + std::to_string(skin_stride);
  char buf[4096];
  for (double t : times) {
    std::snprintf(buf, sizeof buf, " %.17g", t);
    cmd += buf;
  }
  const std::string out = run_consumer(cmd, "three-sample.mjs on " + path);
  ThreeView v;
  try {
    v.json = nlohmann::json::parse(out);
  } catch (const std::exception&) {
    throw std::runtime_error("three-sample.mjs gave no result for " + path + ": " + out.substr(0, 2000));
  }
  for (const auto& b : v.json["bones"]) {
    v.names.push_back(b["name"]);
    v.parents.push_back(b["parent"]);
  }
  return v;
}

// The largest differences between three's view and our poses over all times and joints:
// world positions (in metres, after dividing three's numbers by `unit`) and local rotations
// (largest quaternion component, either sign; an angle via acos would drown in float
// rounding). Bones are matched by name.
struct Errors {
  double position = 0, rotation = 0;
};
Errors compare(const ThreeView& v, const motion::Skeleton& s, const std::vector<Pose>& poses, double unit) {
  Errors e;
  for (size_t i = 0; i < poses.size(); ++i)
    for (int j = 0; j < s.joints(); ++j) {
      const int b = v.bone(s.names[j]);
      const Eigen::Vector3d p = v.position(int(i), b) / unit;
      e.position = std::max(e.position, (p - poses[i].positions[j].cast<double>()).norm());
      const Eigen::Vector4d a = v.rotation(int(i), b).normalized().coeffs();
      const Eigen::Vector4d q = poses[i].local[j].cast<double>().normalized().coeffs();
      e.rotation = std::max(e.rotation, std::min((a - q).cwiseAbs().maxCoeff(), (a + q).cwiseAbs().maxCoeff()));
    }
  return e;
}

// Same joints by name, same hierarchy, rest offsets as the skeleton's (three's units:
// `unit` per metre); BVH End Sites (named ENDSITE) are extra leaves.
void expect_skeleton(const ThreeView& v, const motion::Skeleton& s, double unit, const Eigen::Vector3d& root_rest) {
  for (int j = 0; j < s.joints(); ++j) {
    const int b = v.bone(s.names[j]);
    ASSERT_GE(b, 0) << s.names[j];
    const int p = v.parents[b];
    EXPECT_EQ(p < 0 ? std::string("-") : v.names[p], s.parents[j] < 0 ? std::string("-") : s.names[s.parents[j]])
        << s.names[j];
    const Eigen::Vector3d want = j == 0 ? root_rest : Eigen::Vector3d(s.offsets[j].cast<double>() * unit);
    EXPECT_LT((v.rest(b) - want).norm(), 1e-5 * unit) << s.names[j];
  }
  for (size_t b = 0; b < v.names.size(); ++b) {
    if (s.index(v.names[b]) < 0) {
      EXPECT_EQ(v.names[b], "ENDSITE");
    }
  }
}

// Every skinned vertex three reports moves rigidly with its joint as our FK moves it:
// world = R_j(t) · (bind − bind position of j) + p_j(t). This checks the skin (joints,
// inverse bind matrices, bind matrix) as three applies it. Returns (and prints) the largest
// error, m.
double skin_error(const ThreeView& v, const motion::Skeleton& s, const std::vector<Pose>& poses, const std::string& what) {
  const BodyMesh body = make_body_mesh(s);
  double err = 0;
  int checked = 0;
  for (const auto& part : v.json["skin"])
    for (size_t i = 0; i < poses.size(); ++i)
      for (size_t k = 0; k < part["bind"].size(); ++k) {
        const int j = part["joint"][k];
        const Eigen::Vector3f bind = ThreeView::vec(part["bind"][k]).cast<float>();
        const Eigen::Vector3f want = skinned(poses[i], body, j, bind);
        err = std::max(err, (ThreeView::vec(part["positions"][i][k]) - want.cast<double>()).norm());
        ++checked;
      }
  EXPECT_GT(checked, 100);
  std::printf("[three.js] %s: skinned vertices within %.2e m\n", what.c_str(), err);
  return err;
}

void report(const char* what, const Errors& e) {
  std::printf("[three.js] %s: world positions within %.2e m, local rotations within %.2e (quaternion component)\n", what, e.position,
              e.rotation);
}

// Loads `path` in three and checks what every glTF file must give — the
// skin's joints in skeleton order, the duration, and bone poses and skinned vertices
// within `tol` (metres; quaternion components) of `want` at `times`. Returns three's view.
ThreeView expect_three_plays(const std::string& path, const motion::Skeleton& s, const std::vector<double>& times,
                             const std::vector<Pose>& want, int skin_stride, double duration, double tol) {
  const ThreeView v = three(path, times, skin_stride);
  EXPECT_EQ(v.names, s.names) << path;
  EXPECT_EQ(v.parents, s.parents) << path;
  EXPECT_NEAR(v.duration(), duration, 1e-6) << path;
  const Errors e = compare(v, s, want, 1.0);
  report(path.substr(path.rfind('/') + 1).c_str(), e);
  EXPECT_LT(e.position, tol) << path;
  EXPECT_LT(e.rotation, tol) << path;
  EXPECT_LT(skin_error(v, s, want, path), tol) << path;
  return v;
}

TEST(ThreeConsumer, LinearGlbAndGltfPlayTheMotion) {
  const auto m = smooth_motion(90, 30, 61, 1.2f);
  const auto& s = m.skeleton;
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  // Frames, and times between frames (where three slerps).
  std::vector<double> times = frame_times(m, 7);
  for (int k = 3; k + 1 < m.frames(); k += 11) times.push_back((k + 0.37) / m.fps);
  std::vector<Pose> want;
  for (double t : times) want.push_back(motion_pose(m, t));
  for (const std::string name : {"dance.glb", "dance.gltf"}) {
    write_gltf(dir + "/" + name, m);
    const ThreeView v = expect_three_plays(dir + "/" + name, s, times, want, 5, m.duration(), 1e-5);
    expect_skeleton(v, s, 1.0, make_body_mesh(s).bind_root.cast<double>());
  }
}

TEST(ThreeConsumer, CurvesGlbAndGltfFollowTheHermiteTracksBetweenKeys) {
  // CUBICSPLINE: three scales the stored per-second tangents by the key interval and
  // normalises the quaternions; between keys that is where a wrong tangent convention or a
  // mis-ordered quaternion would show, so the times step irregularly, off the frame grid.
  const auto& s = motion::smpl_skeleton();
  const CurvesDance dance(8, 0.5, 62);
  const auto& tracks = dance.tracks;
  const auto& m = dance.motion;
  const GltfOptions& opt = dance.options;
  std::vector<double> times;
  for (double t = 0.0123; t < 4.0; t += 0.0517) times.push_back(t);
  times.push_back(4.0);
  std::vector<Pose> want;
  for (double t : times) want.push_back(track_pose(s, tracks, t));
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  for (const std::string name : {"dance.glb", "dance.gltf"}) {
    write_gltf(dir + "/" + name, m, opt);
    expect_three_plays(dir + "/" + name, s, times, want, 9, 4.0, 1e-4);
  }
}

TEST(ThreeConsumer, BvhPlaysTheMotion) {
  // BVHLoader composes the channels in the listed order and slerps between frames; its
  // units are the file's (cm).
  const auto m = smooth_motion(75, 30, 63, 1.2f);
  const auto& s = m.skeleton;
  std::vector<double> times = frame_times(m, 4);
  for (int k = 2; k + 1 < m.frames(); k += 9) times.push_back((k + 0.5) / m.fps);
  std::vector<Pose> want;
  for (double t : times) want.push_back(motion_pose(m, t));
  const test::TempDir tmp;
  const std::string path = tmp.file("dance.bvh");
  motion::write_bvh(path, m);
  const ThreeView v = three(path, times);
  expect_skeleton(v, s, 100.0, Eigen::Vector3d::Zero());
  EXPECT_NEAR(v.duration(), m.duration(), 1e-5);
  const Errors e = compare(v, s, want, 100.0);
  report("dance.bvh", e);
  EXPECT_LT(e.position, 1e-5);
  EXPECT_LT(e.rotation, 1e-5);
}

TEST(ThreeConsumer, GeneratedGlbBvhAndCurvesLoadAndAgree) {
  // The whole CLI path: `dancenet generate` with the shipped model on a short synthetic song,
  // to .glb (both samplings) and .bvh.
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  const double duration = generate_dances(dir, {"dance.glb", "dance.bvh", "curves.glb --sampling curves"});
  std::vector<double> times;
  for (double t = 0; t < duration; t += 0.5) times.push_back(t);
  times.push_back(duration);
  const ThreeView glb = three(dir + "/dance.glb", times), bvh = three(dir + "/dance.bvh", times),
                  curves = three(dir + "/curves.glb", times);
  EXPECT_NEAR(glb.duration(), duration, 1e-5);
  EXPECT_NEAR(bvh.duration(), duration, 1e-5);
  EXPECT_NEAR(curves.duration(), duration, 1e-5);
  // The files of one dance (same song, same default seed) are the same dance in three, at
  // frames (the times are on the 30 fps grid): BVH, and the model's own curves (CUBICSPLINE).
  const auto& s = motion::smpl_skeleton();
  EXPECT_EQ(glb.names, s.names);
  EXPECT_EQ(curves.names, s.names);
  double err = 0, curves_err = 0;
  for (size_t i = 0; i < times.size(); ++i)
    for (int j = 0; j < s.joints(); ++j) {
      err = std::max(err, (glb.position(int(i), j) - bvh.position(int(i), bvh.bone(s.names[j])) / 100).norm());
      curves_err = std::max(curves_err, (glb.position(int(i), j) - curves.position(int(i), j)).norm());
    }
  std::printf("[three.js] generated .glb vs .bvh: world positions within %.2e m\n", err);
  std::printf("[three.js] generated linear vs curves .glb: world positions within %.2e m\n", curves_err);
  EXPECT_LT(err, 1e-4);
  EXPECT_LT(curves_err, 1e-4);
}

}  // namespace
}  // namespace dancenet::exporter
