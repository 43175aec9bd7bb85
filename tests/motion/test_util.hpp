// Helpers shared by the motion tests: a deterministic random motion on a skeleton.
#pragma once

#include "dancenet/motion/motion.hpp"
#include "dancenet/motion/quaternion.hpp"

#include <random>
#include <string>

namespace dancenet::motion::testing {

// A smooth random motion: each joint turns about a fixed random axis by a sinusoid of up to
// `amplitude` radians; the root wanders in a circle.
inline Motion smooth_motion(const Skeleton& s, int frames, float fps, unsigned seed, float amplitude = 0.8f) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0, 1);
  std::uniform_real_distribution<float> u(0.3f, 2.0f);
  Motion m;
  m.skeleton = s;
  m.fps = fps;
  const int J = s.joints();
  std::vector<Eigen::Vector3f> axes(J);
  std::vector<float> freq(J), phase(J);
  for (int j = 0; j < J; ++j) {
    axes[j] = Eigen::Vector3f(n(rng), n(rng), n(rng)).normalized();
    freq[j] = u(rng);
    phase[j] = 3 * u(rng);
  }
  for (int t = 0; t < frames; ++t) {
    const float time = t / fps;
    m.root_positions.emplace_back(0.5f * std::sin(time), 0.9f + 0.05f * std::sin(3 * time), 0.5f * std::cos(time));
    for (int j = 0; j < J; ++j)
      m.local_rotations.push_back(from_axis_angle(axes[j] * amplitude * std::sin(freq[j] * time * 6.28f + phase[j])));
  }
  return m;
}

}  // namespace dancenet::motion::testing
