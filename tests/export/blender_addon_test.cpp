// The Blender add-on tools/blender/dancenet_import.py, installed and run headless in Debian's
// Blender 3.4 (tools/consumers/blender_addon_sample.py installs it as Preferences > Add-ons >
// Install does, imports a dance and reports the result): its quaternion F-curves, evaluated
// by Blender between keys, are our Hermite curves (1e-4 per component); the posed armature's
// joints are where our forward kinematics puts them (1 mm); the beat markers (a generated
// dance's named for its bars and phrases) and the song's sound strip exist; a broken file is refused; a `dancenet generate` JSON, and an older one
// without curves, import to their own frames. One Blender start.
#include "dancenet/audio/io.hpp"
#include "dancenet/export/export.hpp"
#include "dancenet/export/hermite.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/hermite.hpp"
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/pose.hpp"

#include "export/consumer_util.hpp"
#include "export/export_test_util.hpp"

#include "common/files.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>

namespace dancenet::exporter {
namespace {

using namespace testing;

// Blender orders bones its own way: element j is joint j's place in the result's lists; the
// parents must be the skeleton's.
std::vector<int> bone_places(const nlohmann::json& r, const motion::Skeleton& s) {
  EXPECT_EQ(r["bones"].size(), size_t(s.joints()));
  std::vector<int> at(s.joints(), 0);
  for (size_t i = 0; i < r["bones"].size(); ++i) {
    const int j = s.index(r["bones"][i]["name"]);
    EXPECT_GE(j, 0) << r["bones"][i]["name"];
    if (j >= 0) at[j] = int(i);
  }
  for (int j = 1; j < s.joints(); ++j)
    EXPECT_EQ(r["bones"][r["bones"][at[j]]["parent"].get<int>()]["name"], s.names[s.parents[j]]) << s.names[j];
  return at;
}

TEST(BlenderAddon, ImportsTheCurvesExactlyWithMarkersAndSong) {
  // A dance as generate makes one: curves per beat interval (fitted to a smooth motion,
  // knots off the frame grid at thirds), the motion sampled from them.
  const motion::Motion src = smooth_motion(91, 30, 33, 1.0f);
  const motion::CurveFit fit =
      motion::fit_curves(motion::to_pose_vectors(src), 30, {0, 15, 30, 45, 60, 75, 90}, motion::FitMethod::kThirds);
  motion::Motion m = motion::curves_to_motion(fit, src.skeleton, 30);
  m.beats = {0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0};
  const auto& s = m.skeleton;
  const MotionTracks tracks = tracks_from_curves(fit, s.joints());

  const test::TempDir tmp;
  const std::string dir = tmp.path();
  ExportOptions o;
  o.curves = &fit;
  o.gltf.song = "song.wav";
  export_motion(dir + "/dance.json", m, o);
  // The curves are an addition the motion reader does not need: the file still reads as before.
  EXPECT_EQ(motion::read_motion_json(dir + "/dance.json").frames(), m.frames());
  std::vector<float> tone(22050);
  for (size_t i = 0; i < tone.size(); ++i) tone[i] = 0.2f * std::sin(0.05f * float(i));
  audio::write_audio(dir + "/song.wav", tone, 22050);
  std::ofstream(dir + "/bad.json") << R"({"fps": 30})";
  motion::write_motion_json(dir + "/frames.json", m);  // an older file: frames, no curves

  // And the whole CLI path: `dancenet generate` to JSON (its curves and song written by
  // generate_song_file), sampled at every 5th frame.
  const std::string gen_dir = dir + "/gen";
  std::filesystem::create_directory(gen_dir);
  const double gen_duration = generate_dances(gen_dir, {"dance.json"});
  const motion::Motion gen = motion::read_motion_json(gen_dir + "/dance.json");
  std::vector<double> times, gen_times;
  for (double t = 0.013; t < 3.0; t += 0.0371) times.push_back(t);  // between keys, off the frames
  for (int k = 0; k / 30.0 <= gen_duration + 1e-9; k += 5) gen_times.push_back(k / 30.0);
  const nlohmann::json jobs = {{"addon", DANCENET_SOURCE_DIR "/tools/blender/dancenet_import.py"},
                               {"bad", dir + "/bad.json"},
                               {"dances", {{{"file", dir + "/dance.json"}, {"times", times}},
                                           {{"file", gen_dir + "/dance.json"}, {"times", gen_times}},
                                           {{"file", dir + "/frames.json"}, {"times", frame_times(m, 4)}}}}};
  std::ofstream(dir + "/jobs.json") << jobs.dump();
  run_consumer("BLENDER_USER_SCRIPTS='" + dir + "/scripts' blender -b --factory-startup --python-exit-code 3 --python '"
               DANCENET_SOURCE_DIR "/tools/consumers/blender_addon_sample.py' -- '" + dir + "/jobs.json' '" + dir + "/out.json'",
               "blender_addon_sample.py");
  std::ifstream f(dir + "/out.json");
  const nlohmann::json out = nlohmann::json::parse(f);
  EXPECT_EQ(out["bad_result"], nlohmann::json::array({"CANCELLED"}));
  EXPECT_NE(out.value("bad_error", "").find("bad.json' is no dancenet motion: no 'bone_name'"), std::string::npos)
      << out.value("bad_error", "");
  const nlohmann::json& b = out["dances"][0];

  EXPECT_EQ(b["result"], nlohmann::json::array({"FINISHED"}));
  const std::vector<int> at = bone_places(b, s);
  // Keys at the curves' knots, Bezier with free handles on every quaternion F-curve.
  for (int j = 0; j < s.joints(); ++j)
    for (int c = 0; c < 4; ++c) {
      const auto& k = b["keys"]["pose.bones[\"" + s.names[j] + "\"].rotation_quaternion[" + std::to_string(c) + "]"];
      EXPECT_GE(k["keys"].get<int>(), tracks.local_rotation[j][0].knots()) << s.names[j];
      EXPECT_EQ(k["interpolation"], nlohmann::json::array({"BEZIER"}));
      EXPECT_EQ(k["handles"], nlohmann::json::array({"FREE"}));
    }

  double rot_err = 0, loc_err = 0, pos_err = 0;
  for (size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    for (int j = 0; j < s.joints(); ++j)
      for (int c = 0; c < 4; ++c)
        rot_err = std::max(rot_err, std::abs(b["rotation"][i][at[j]][c].get<double>() - tracks.local_rotation[j][c].value(t)));
    for (int c = 0; c < 3; ++c)
      loc_err = std::max(loc_err, std::abs(b["location"][i][c].get<double>() - tracks.root_position[c].value(t)));
    const Pose want = track_pose(s, tracks, t);
    // The add-on stands the rest pose with its feet on the floor; the pelvis path is the file's.
    for (int j = 0; j < s.joints(); ++j) {
      const auto& p = b["positions"][i][at[j]];
      const Eigen::Vector3d got(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
      pos_err = std::max(pos_err, (got - want.positions[j].cast<double>()).norm());
    }
  }
  std::printf("[blender add-on] %zu times between keys: quaternion F-curves within %.2e of the Hermite curves, pelvis "
              "location %.2e m, joints %.2e m from our forward kinematics\n",
              times.size(), rot_err, loc_err, pos_err);
  EXPECT_LT(rot_err, 1e-4);
  EXPECT_LT(loc_err, 1e-4);
  EXPECT_LT(pos_err, 1e-3);

  ASSERT_EQ(b["markers"].size(), m.beats.size());
  for (size_t i = 0; i < m.beats.size(); ++i) {
    EXPECT_EQ(b["markers"][i][0], "beat " + std::to_string(i + 1));
    EXPECT_EQ(b["markers"][i][1].get<int>(), int(std::lround(1 + m.beats[i] * 30)));
  }
  ASSERT_EQ(b["sounds"].size(), 1u);
  EXPECT_EQ(b["sounds"][0][1], dir + "/song.wav");
  EXPECT_EQ(b["sounds"][0][2].get<int>(), 1);

  // The generated dance: at its frames the F-curves' rotations are the file's frames (either
  // sign, normalised as Blender poses them) and the joints its joint positions.
  const nlohmann::json& g = out["dances"][1];
  EXPECT_EQ(g["result"], nlohmann::json::array({"FINISHED"}));
  const std::vector<int> gat = bone_places(g, gen.skeleton);
  const motion::WorldPose world = motion::forward_kinematics(gen);
  double gen_rot = 0, gen_pos = 0;
  for (size_t i = 0; i < gen_times.size(); ++i) {
    const int k = int(std::lround(gen_times[i] * 30));
    for (int j = 0; j < gen.skeleton.joints(); ++j) {
      const auto& q = g["rotation"][i][gat[j]];
      const Eigen::Vector4d got = Eigen::Vector4d(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>()).normalized();
      const Eigen::Vector4d want = gen.rotation(k, j).cast<double>().coeffs();
      gen_rot = std::max(gen_rot, std::min((got - want).cwiseAbs().maxCoeff(), (got + want).cwiseAbs().maxCoeff()));
      const auto& p = g["positions"][i][gat[j]];
      const Eigen::Vector3d at_frame(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
      gen_pos = std::max(gen_pos, (at_frame - world.positions[size_t(k) * gen.skeleton.joints() + j].cast<double>()).norm());
    }
  }
  std::printf("[blender add-on] generated dance.json: %zu frames, rotations within %.2e of its frames, joints %.2e m of its "
              "joint positions; %zu beat markers (bars and phrases named), %zu sound strips\n",
              gen_times.size(), gen_rot, gen_pos, g["markers"].size(), g["sounds"].size());
  EXPECT_LT(gen_rot, 1e-4);
  EXPECT_LT(gen_pos, 1e-3);
  // Its markers: one per beat, named by the largest unit the file lists starting there (a
  // phrase, else a bar, else the beat; `generate` writes all three).
  const nlohmann::json file = nlohmann::json::parse(test::read_bytes(gen_dir + "/dance.json"));
  ASSERT_FALSE(file["bars"].empty());
  ASSERT_FALSE(file["phrases"].empty());
  std::map<int, std::string> want_markers;
  for (const auto& [key, name] : {std::pair{"beats", "beat"}, {"bars", "bar"}, {"phrases", "phrase"}})
    for (size_t i = 0; i < file[key].size(); ++i)
      want_markers[int(std::lround(1 + file[key][i].get<double>() * 30))] = std::string(name) + " " + std::to_string(i + 1);
  EXPECT_EQ(want_markers.size(), file["beats"].size());
  ASSERT_EQ(g["markers"].size(), want_markers.size());
  size_t i = 0;
  for (const auto& [frame, name] : want_markers) {
    EXPECT_EQ(g["markers"][i][0], name) << i;
    EXPECT_EQ(g["markers"][i][1].get<int>(), frame) << i;
    ++i;
  }
  ASSERT_EQ(g["sounds"].size(), 1u);
  EXPECT_EQ(g["sounds"][0][1], gen_dir + "/song.wav");

  // A file without curves: one linear key per frame, the frames exactly.
  const nlohmann::json& fr = out["dances"][2];
  EXPECT_EQ(fr["result"], nlohmann::json::array({"FINISHED"}));
  const std::vector<int> fat = bone_places(fr, s);
  const std::vector<double> ft = frame_times(m, 4);
  double frame_err = 0;
  for (size_t i = 0; i < ft.size(); ++i) {
    const Pose want = motion_pose(m, ft[i]);
    for (int j = 0; j < s.joints(); ++j) {
      const auto& p = fr["positions"][i][fat[j]];
      frame_err = std::max(frame_err, (Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>()) -
                                       want.positions[j].cast<double>()).norm());
    }
  }
  EXPECT_EQ(fr["keys"]["pose.bones[\"Pelvis\"].rotation_quaternion[0]"]["interpolation"], nlohmann::json::array({"LINEAR"}));
  std::printf("[blender add-on] frames-only JSON: joints within %.2e m at %zu frames\n", frame_err, ft.size());
  EXPECT_LT(frame_err, 1e-3);
}

}  // namespace
}  // namespace dancenet::exporter
