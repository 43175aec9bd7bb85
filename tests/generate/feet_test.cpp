// Generated dances' feet: on the floor, held where they bear weight, and the curves that are
// exported still the same dance as the frames.
#include "dancenet/data/cache.hpp"
#include "dancenet/generate/dance.hpp"
#include "dancenet/motion/foot_plant.hpp"
#include "dancenet/motion/hermite.hpp"
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace dancenet::generate {
namespace {

constexpr int kBeats = 13;
constexpr double kBeat = 0.5;  // s

// A layout in the cache's form: the rest pose on every beat, its pelvis swaying ±4 cm
// sideways from beat to beat and dropping 3 cm on every third beat (the soles then sink
// through the floor), joined by straight curves. As generated dances do, both feet slide
// with the pelvis.
struct Layout {
  std::vector<float> keys, curves;
  std::vector<double> beats;
};
Layout swaying() {
  Layout l;
  const Eigen::VectorXf rest = start_pose_for_seed(0);
  for (int b = 0; b < kBeats; ++b) {
    Eigen::VectorXf k = rest;
    k[0] += b % 2 ? 0.04f : -0.04f;
    if (b % 3 == 2) k[1] -= 0.03f;
    l.keys.insert(l.keys.end(), k.data(), k.data() + data::kPoseDim);
    l.beats.push_back(0.5 + kBeat * b);
  }
  for (int m = 0; m + 1 < kBeats; ++m)
    for (int c = 0; c < data::kPoseDim; ++c) {
      const float a = l.keys[size_t(m) * data::kPoseDim + c], b = l.keys[size_t(m + 1) * data::kPoseDim + c];
      const float slope = b - a;  // per unit of the interval
      l.curves.insert(l.curves.end(), {1.0f / 3, a + slope / 3, 2.0f / 3, a + 2 * slope / 3, slope, slope, slope, slope});
    }
  return l;
}

Dance dance(const Layout& l, bool plant) {
  DanceOptions o;
  o.plant_feet = plant;
  o.root_from_feet = false;  // the sway stays in the pelvis: only the legs can hold the feet
  return dance_from_layout(l.keys.data(), l.curves.data(), l.beats, 0.5 + kBeat * (kBeats - 1), o);
}

// Mean horizontal speed of the lower ankle over the frames where the lowest sole is within
// 1 cm of its lowest height in the dance (a foot stands), m/s.
double standing_ankle_speed(const motion::Motion& m) {
  const motion::WorldPose w = motion::forward_kinematics(m);
  const int J = m.skeleton.joints();
  const std::vector<float> soles = motion::sole_heights(m);
  const float floor = *std::min_element(soles.begin(), soles.end());
  double sum = 0;
  int n = 0;
  for (int t = 0; t + 1 < m.frames(); ++t) {
    if (soles[t] > floor + 0.01f) continue;
    auto at = [&](int f, int j) { return w.positions[size_t(f) * J + j]; };
    const int ankle = at(t, 7).y() < at(t, 8).y() ? 7 : 8;
    const Eigen::Vector3f d = at(t + 1, ankle) - at(t, ankle);
    sum += std::hypot(d.x(), d.z()) * m.fps;
    ++n;
  }
  return n ? sum / n : 0.0;
}

TEST(GeneratedFeet, StandingFeetStayPutWhileThePelvisSways) {
  const Layout l = swaying();
  const Dance free = dance(l, false), planted = dance(l, true);
  const double slide = standing_ankle_speed(free.motion), held = standing_ankle_speed(planted.motion);
  EXPECT_GT(slide, 0.1);  // ±4 cm a beat: the free feet slide at about 0.16 m/s
  EXPECT_LT(held, 0.25 * slide);
  // The pelvis still sways: the legs took it up.
  EXPECT_NEAR(planted.motion.root_positions[45].x() - planted.motion.root_positions[30].x(),
              free.motion.root_positions[45].x() - free.motion.root_positions[30].x(), 1e-3f);
}

TEST(GeneratedFeet, NoSoleSinksBelowTheFloor) {
  const Layout l = swaying();
  const std::vector<float> sunk = motion::sole_heights(dance(l, false).motion);
  const std::vector<float> soles = motion::sole_heights(dance(l, true).motion);
  // Without planting the soles drop 3 cm on every third beat; with it they stay on the floor
  // (within what the curves' knots can hold between frames).
  const auto [lo0, hi0] = std::minmax_element(sunk.begin(), sunk.end());
  EXPECT_GT(*hi0 - *lo0, 0.025f);
  std::vector<float> sorted = soles;
  std::sort(sorted.begin(), sorted.end());
  const float floor = sorted[sorted.size() / 2];
  for (size_t t = 0; t < soles.size(); ++t) EXPECT_GT(soles[t], floor - 0.005f) << "frame " << t;
}

TEST(GeneratedFeet, TheCurvesAreTheDanceThatIsExported) {
  const Dance d = dance(swaying(), true);
  const motion::Motion again = motion::curves_to_motion(d.curves, motion::smpl_skeleton(), d.motion.fps);
  ASSERT_EQ(again.frames(), d.motion.frames());
  for (size_t i = 0; i < again.local_rotations.size(); ++i)
    ASSERT_LT(again.local_rotations[i].angularDistance(d.motion.local_rotations[i]), 1e-5f) << i;
  for (size_t t = 0; t < again.root_positions.size(); ++t)
    ASSERT_LT((again.root_positions[t] - d.motion.root_positions[t]).norm(), 1e-6f) << t;
}

}  // namespace
}  // namespace dancenet::generate
