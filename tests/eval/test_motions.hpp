// Small synthetic dances for the eval tests: a static pose, and a motion whose joint speed
// dips exactly at chosen frames.
#pragma once

#include "dancenet/eval/sequence.hpp"

#include <cmath>

namespace dancenet::eval::testing {

// 24 joints standing still at distinct positions (so geometric directions are defined).
inline Sequence static_pose(int frames, double fps = 30.0) {
  Sequence s;
  s.name = "static";
  s.fps = fps;
  s.joints = 24;
  s.positions.resize(frames, 72);
  for (int j = 0; j < 24; ++j)
    for (int t = 0; t < frames; ++t) s.positions.block<1, 3>(t, 3 * j) << 0.1 * (j % 5), 0.08 * j, 0.05 * (j % 3);
  s.parameters = Eigen::MatrixXd::Zero(frames, 168);
  return s;
}

// All joints translate along +X with per-frame displacement 0.01·(1.5 − cos(2π(t − first)/period)),
// so the speed envelope has strict minima exactly at frames first + k·period.
inline Sequence speed_dips(int frames, int first, int period, double fps = 30.0) {
  Sequence s = static_pose(frames, fps);
  s.name = "speed-dips";
  double x = 0;
  for (int t = 0; t < frames; ++t) {
    x += 0.01 * (1.5 - std::cos(2 * M_PI * (t - first) / period));
    for (int j = 0; j < 24; ++j) s.positions(t, 3 * j) += x;
  }
  return s;
}

}  // namespace dancenet::eval::testing
