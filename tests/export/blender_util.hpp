// Blender as the consumer tests use it (blender_consumer_test.cpp, fbx_consumer_test.cpp):
// tools/consumers/blender_sample.py run on a batch of files in one Blender start, what it
// reports read back, and the comparisons with our skeleton, forward kinematics and skin.
#pragma once

#include "dancenet/export/body_mesh.hpp"
#include "dancenet/motion/motion.hpp"

#include "export/consumer_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace dancenet::exporter::testing {

// What Blender made of one file (one entry of blender_sample.py's JSON).
struct BlenderView {
  nlohmann::json json;
  std::vector<std::string> names;
  std::vector<int> parents;
  int bone(const std::string& name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    return it == names.end() ? -1 : int(it - names.begin());
  }
  Eigen::Vector3d rest(int b) const { return vec(json["bones"][b]["rest"]); }
  Eigen::Vector3d position(int i, int b) const { return vec(json["positions"][i][b]); }
  static Eigen::Vector3d vec(const nlohmann::json& v) {
    return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
  }
};

struct BlenderJob {
  std::string path;
  std::vector<double> times;
  int skin_stride = 0;
};

// Imports and samples every job's file in one Blender process; results in job order.
inline std::vector<BlenderView> blender(const std::vector<BlenderJob>& jobs, const std::string& dir) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& j : jobs) list.push_back({{"file", j.path}, {"times", j.times}, {"skin_stride", j.skin_stride}});
  const std::string in = dir + "/blender_jobs.json", out = dir + "/blender_out.json";
  std::ofstream(in) << list.dump();
  // --python-exit-code: an uncaught Python error would otherwise still exit 0.
  run_consumer("blender -b --factory-startup --python-exit-code 3 --python '" DANCENET_SOURCE_DIR
               "/tools/consumers/blender_sample.py' -- '" + in + "' '" + out + "'",
               "blender_sample.py");
  std::ifstream f(out);
  const nlohmann::json results = nlohmann::json::parse(f);
  std::vector<BlenderView> views;
  for (const auto& r : results) {
    BlenderView v;
    v.json = r;
    for (const auto& b : r["bones"]) {
      v.names.push_back(b["name"]);
      v.parents.push_back(b["parent"]);
    }
    views.push_back(std::move(v));
  }
  EXPECT_EQ(views.size(), jobs.size());
  return views;
}

inline std::string file_name(const std::string& path) { return path.substr(path.rfind('/') + 1); }

// The armature has exactly the skeleton's joints with its parents, rest heads at `rest`
// (world, m), keys over [0, duration] and the `interpolation` asked.
inline void expect_armature(const BlenderView& v, const motion::Skeleton& s, const std::vector<Eigen::Vector3f>& rest,
                     double duration, const std::string& interpolation) {
  const std::string what = file_name(v.json["file"]);
  EXPECT_EQ(int(v.names.size()), s.joints()) << what;
  double rest_err = 0;
  std::string worst;
  for (int j = 0; j < s.joints(); ++j) {
    const int b = v.bone(s.names[j]);
    ASSERT_GE(b, 0) << what << ": no bone " << s.names[j];
    const int p = v.parents[b];
    EXPECT_EQ(p < 0 ? std::string("-") : v.names[p], s.parents[j] < 0 ? std::string("-") : s.names[s.parents[j]])
        << what << ": " << s.names[j];
    if (const double e = (v.rest(b) - rest[j].cast<double>()).norm(); e > rest_err) rest_err = e, worst = s.names[j];
  }
  EXPECT_LT(rest_err, 1e-5) << what << ": rest head of " << worst;
  EXPECT_NEAR(v.json["keys"][0].get<double>(), 0, 1e-5) << what;
  EXPECT_NEAR(v.json["keys"][1].get<double>(), duration, 1e-5) << what;
  EXPECT_EQ(v.json["interpolation"], nlohmann::json::array({interpolation})) << what;
}

// Largest distance between Blender's joint world positions and `poses`, over the times
// [first, last) and all joints (matched by name).
inline double position_error(const BlenderView& v, const motion::Skeleton& s, const std::vector<Pose>& poses, size_t first,
                      size_t last) {
  double e = 0;
  for (int j = 0; j < s.joints(); ++j) {
    const int b = v.bone(s.names[j]);
    if (b < 0) return INFINITY;  // expect_armature reports which
    for (size_t i = first; i < last; ++i)
      e = std::max(e, (v.position(int(i), b) - poses[i].positions[j].cast<double>()).norm());
  }
  return e;
}

// Blender's skinned mesh against our rigid skin, at the times [first, last): every sampled
// vertex's rest position must be one of our body's bind-pose vertices, bound to the same
// joint (Blender's strongest vertex group); its deformed position must be where that joint
// carries it. Returns the largest deformed-position error, m.
inline double skin_error(const BlenderView& v, const motion::Skeleton& s, const std::vector<Pose>& poses, size_t first,
                  size_t last) {
  const std::string what = file_name(v.json["file"]);
  const BodyMesh body = make_body_mesh(s);
  size_t vertices = 0;
  for (const auto& part : body.parts) vertices += part.positions.size();
  EXPECT_EQ(v.json["skin"].size(), 1u) << what;
  double err = 0;
  int checked = 0;
  for (const auto& mesh : v.json["skin"]) {
    EXPECT_EQ(mesh["vertices"].get<size_t>(), vertices) << what;
    for (size_t k = 0; k < mesh["bind"].size(); ++k) {
      const int j = s.index(mesh["joint"][k]);
      if (j < 0) {
        ADD_FAILURE() << what << ": vertex group " << mesh["joint"][k] << " is no joint";
        continue;
      }
      const Eigen::Vector3f at = BlenderView::vec(mesh["bind"][k]).cast<float>();
      float nearest = 1e9f;
      Eigen::Vector3f bind;
      for (const auto& part : body.parts)
        for (size_t i = 0; i < part.positions.size(); ++i)
          if (part.joints[i] == j && (part.positions[i] - at).norm() < nearest) {
            nearest = (part.positions[i] - at).norm();
            bind = part.positions[i];
          }
      EXPECT_LT(nearest, 1e-6f) << what << ": vertex " << k << " is not one of ours bound to " << s.names[j];
      for (size_t i = first; i < last; ++i) {
        const Eigen::Vector3f want = skinned(poses[i], body, j, bind);
        err = std::max(err, (BlenderView::vec(mesh["positions"][i][k]) - want.cast<double>()).norm());
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100) << what;
  return err;
}

// The SMPL rest pose the way a file stands it: glTF at the body's bind pose (feet on the
// floor), BVH with its root at the origin.
inline std::vector<Eigen::Vector3f> rest_heads(const motion::Skeleton& s, const Eigen::Vector3f& root) {
  return pose_of(s, root, std::vector<Eigen::Quaternionf>(s.joints(), Eigen::Quaternionf::Identity())).positions;
}

}  // namespace dancenet::exporter::testing
