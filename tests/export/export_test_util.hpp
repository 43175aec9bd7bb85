// Helpers shared by the export tests: deterministic motions and Hermite tracks on the SMPL
// skeleton and sampling tracks into frames.
#pragma once

#include "dancenet/export/gltf.hpp"
#include "dancenet/export/hermite.hpp"
#include "dancenet/motion/motion.hpp"
#include "dancenet/motion/quaternion.hpp"
#include "dancenet/motion/skeleton.hpp"
#include "motion/test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <random>
#include <string>

namespace dancenet::exporter::testing {

// A web player page's embedded data (the JSON in <script id="dancenet-data">); null when the
// page has none.
inline nlohmann::json page_data(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"dancenet-data\">";
  const size_t a = page.find(open);
  if (a == std::string::npos) return nullptr;
  const size_t b = page.find("</script>", a);
  return nlohmann::json::parse(page.substr(a + open.size(), b - a - open.size()));
}

// A dance-like motion: every joint turns about its own random axis by a sinusoid of up to
// `amplitude` radians, the pelvis bobs and walks a circle.
inline motion::Motion smooth_motion(int frames, float fps, unsigned seed, float amplitude = 0.7f) {
  motion::Motion m = motion::testing::smooth_motion(motion::smpl_skeleton(), frames, fps, seed, amplitude);
  for (double b = 0; b < m.duration(); b += 0.5) m.beats.push_back(b);
  return m;
}

// Tracks shaped like the model's output: `intervals` beat intervals of `beat` seconds, each
// parameter a DESIGN.md 4-knot Hermite spline with random interior knots and slopes, key
// poses shared by neighbouring intervals, key rotations unit and hemisphere-aligned.
inline MotionTracks random_tracks(int joints, int intervals, double beat, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> uu(0.1, 0.9);
  // Key poses: K = intervals + 1 of them.
  const int K = intervals + 1;
  std::vector<std::array<double, 3>> root(K);
  std::vector<std::vector<Eigen::Quaternionf>> rot(K, std::vector<Eigen::Quaternionf>(joints));
  for (int k = 0; k < K; ++k) {
    root[k] = {0.3 * n(rng), 0.95 + 0.05 * n(rng), 0.3 * n(rng)};
    for (int j = 0; j < joints; ++j) {
      Eigen::Quaternionf q = motion::from_axis_angle(Eigen::Vector3f(n(rng), n(rng), n(rng)).normalized() * float(0.8 * uu(rng)));
      if (k > 0 && q.dot(rot[k - 1][j]) < 0) q.coeffs() = -q.coeffs();
      rot[k][j] = q;
    }
  }
  MotionTracks tr;
  tr.local_rotation.resize(joints);
  auto add = [&](HermiteTrack& track, int k, double a, double b) {
    double u2 = uu(rng), u3 = uu(rng);
    if (u2 > u3) std::swap(u2, u3);
    if (u3 - u2 < 0.05) u3 = u2 + 0.05;
    const std::array<double, 4> p = {a, a + (b - a) * u2 + 0.05 * n(rng), a + (b - a) * u3 + 0.05 * n(rng), b};
    const std::array<double, 4> s = {(b - a) + 0.2 * n(rng), (b - a) + 0.2 * n(rng), (b - a) + 0.2 * n(rng), (b - a) + 0.2 * n(rng)};
    append_interval(track, k * beat, (k + 1) * beat, u2, u3, p, s);
  };
  for (int k = 0; k < intervals; ++k) {
    for (int c = 0; c < 3; ++c) add(tr.root_position[c], k, root[k][c], root[k + 1][c]);
    for (int j = 0; j < joints; ++j)
      for (int c = 0; c < 4; ++c) add(tr.local_rotation[j][c], k, rot[k][j].coeffs()[c], rot[k + 1][j].coeffs()[c]);
  }
  return tr;
}

// Rotation of joint j of `tracks` at time t: the components evaluated, then normalised.
inline Eigen::Quaternionf track_rotation(const MotionTracks& tracks, int j, double t) {
  const auto& q = tracks.local_rotation[j];
  return Eigen::Quaternionf(float(q[3].value(t)), float(q[0].value(t)), float(q[1].value(t)), float(q[2].value(t))).normalized();
}

// Frames of `tracks` at `fps` from t = 0 to `duration`, on the SMPL skeleton.
inline motion::Motion sample_tracks(const MotionTracks& tracks, float fps, double duration) {
  motion::Motion m;
  m.skeleton = motion::smpl_skeleton();
  m.fps = fps;
  const int J = m.skeleton.joints();
  for (int t = 0; t / double(fps) <= duration + 1e-9; ++t) {
    const double time = t / double(fps);
    m.root_positions.emplace_back(float(tracks.root_position[0].value(time)), float(tracks.root_position[1].value(time)),
                                  float(tracks.root_position[2].value(time)));
    for (int j = 0; j < J; ++j) m.local_rotations.push_back(track_rotation(tracks, j, time));
  }
  return m;
}

// A random dance of Hermite tracks (`intervals` beats of `beat` s, SMPL's joints), sampled at
// `fps`, with the options that write it as CUBICSPLINE curves. Neither copied nor moved:
// options.tracks points at tracks.
struct CurvesDance {
  CurvesDance(int intervals, double beat, unsigned seed, float fps = 30)
      : tracks(random_tracks(motion::smpl_skeleton().joints(), intervals, beat, seed)),
        motion(sample_tracks(tracks, fps, intervals * beat)) {
    options.sampling = Sampling::curves;
    options.tracks = &tracks;
  }
  CurvesDance(const CurvesDance&) = delete;
  CurvesDance& operator=(const CurvesDance&) = delete;
  MotionTracks tracks;
  motion::Motion motion;
  GltfOptions options;
};

}  // namespace dancenet::exporter::testing
