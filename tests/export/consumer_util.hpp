// What the consumer tests (three.js, Blender) compare a player's numbers with: our forward
// kinematics of a motion or of Hermite tracks at any time, read the way each player
// interpolates between frames, the rigid skinning of our body, and running a consumer
// process (assimp's scene dump among them) or `dancenet generate`.
#pragma once

#include "dancenet/audio/io.hpp"
#include "dancenet/synth/groove_song.hpp"
#include "dancenet/export/body_mesh.hpp"
#include "dancenet/export/hermite.hpp"
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/quaternion.hpp"

#include "export/export_test_util.hpp"

#include "common/command.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace dancenet::exporter::testing {

// World positions and rotations of a pose, by our forward kinematics.
struct Pose {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Quaternionf> world, local;
};
inline Pose pose_of(const motion::Skeleton& s, const Eigen::Vector3f& root, std::vector<Eigen::Quaternionf> local) {
  Pose p;
  p.local = std::move(local);
  p.positions.resize(s.joints());
  p.world.resize(s.joints());
  motion::forward_kinematics_frame(s, root, p.local.data(), p.positions.data(), p.world.data());
  return p;
}

// How a player turns a joint between two frames' rotations: the glTF spec's (and three's,
// and BVHLoader's) slerp, or Blender's component-wise linear F-curves, normalised when the
// pose is evaluated (nlerp). Both take the short arc.
enum class Between { slerp, nlerp };

inline Eigen::Quaternionf interpolate(const Eigen::Quaternionf& a, Eigen::Quaternionf b, float t, Between how) {
  if (how == Between::slerp) return motion::qslerp(a, b, t);
  if (a.dot(b) < 0) b.coeffs() = -b.coeffs();
  return Eigen::Quaternionf((1 - t) * a.coeffs() + t * b.coeffs()).normalized();
}

// Frame k of the motion at t = k/fps, or its reading between frames (root lerped).
inline Pose motion_pose(const motion::Motion& m, double t, Between how = Between::slerp) {
  const double f = t * m.fps;
  const int k = std::min(int(std::floor(f + 1e-9)), m.frames() - 1), k1 = std::min(k + 1, m.frames() - 1);
  const float a = float(std::clamp(f - k, 0.0, 1.0));
  std::vector<Eigen::Quaternionf> local(m.skeleton.joints());
  for (int j = 0; j < m.skeleton.joints(); ++j) local[j] = interpolate(m.rotation(k, j), m.rotation(k1, j), a, how);
  return pose_of(m.skeleton, (1 - a) * m.root_positions[k] + a * m.root_positions[k1], local);
}

inline Pose track_pose(const motion::Skeleton& s, const MotionTracks& tracks, double t) {
  std::vector<Eigen::Quaternionf> local(s.joints());
  for (int j = 0; j < s.joints(); ++j) local[j] = track_rotation(tracks, j, t);
  const auto& r = tracks.root_position;
  return pose_of(s, Eigen::Vector3f(float(r[0].value(t)), float(r[1].value(t)), float(r[2].value(t))), local);
}

// Where our rigid skin puts a vertex bound (at `bind`, bind pose) to joint j in pose p:
// it moves with its joint, world = R_j · (bind − bind position of j) + p_j.
inline Eigen::Vector3f skinned(const Pose& p, const BodyMesh& body, int j, const Eigen::Vector3f& bind) {
  return p.world[j] * (bind - body.bind_positions[j]) + p.positions[j];
}

// Every `step`-th frame time of the motion and the last.
inline std::vector<double> frame_times(const motion::Motion& m, int step) {
  std::vector<double> t;
  for (int k = 0; k < m.frames(); k += step) t.push_back(k / double(m.fps));
  t.push_back((m.frames() - 1) / double(m.fps));
  return t;
}

// Runs a shell command and returns its stdout + stderr; `what` names the consumer in the
// error when the command cannot start or fails.
inline std::string run_consumer(const std::string& cmd, const std::string& what) {
  const test::CommandResult r = test::run_command(cmd + " 2>&1");
  if (r.status != 0)
    throw std::runtime_error(what + " failed (run tools/setup): " + cmd + "\n" +
                             r.out.substr(r.out.size() > 3000 ? r.out.size() - 3000 : 0));
  return r.out;
}

// assimp's reading of `path` (its assjson dump, `path`.assjson).
inline nlohmann::json assimp(const std::string& path) {
  const std::string out = path + ".assjson";
  run_consumer("assimp export '" + path + "' '" + out + "' -fassjson", "assimp");
  std::ifstream f(out);
  return nlohmann::json::parse(f);
}

// `dancenet generate` with the shipped model on a short synthetic song (6 s, seed default)
// into dir/OUT for each of `outs` ("dance.glb", "curves.glb --sampling curves", ...).
// Returns the dance's duration: generate writes floor(seconds·30) + 1 frames at 30 fps.
inline double generate_dances(const std::string& dir, const std::vector<std::string>& outs) {
  synth::SongSpec spec;
  spec.seconds = 6;
  spec.leading_silence = 0.3;
  const synth::GrooveSong song = synth::make_song(spec);
  audio::write_audio(dir + "/song.wav", song.samples, song.sample_rate);
  for (const std::string& out : outs) {
    const test::CommandResult r = test::run_dancenet("generate '" + dir + "/song.wav' --out " + dir + "/" + out);
    EXPECT_EQ(r.status, 0) << r;
  }
  const double seconds = double(song.samples.size()) / song.sample_rate;
  return std::floor(seconds * 30 + 1e-4) / 30;
}

}  // namespace dancenet::exporter::testing
