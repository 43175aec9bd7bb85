// Pose vectors (DESIGN.md's 7 numbers per joint), frame-rate conversion and slicing.
#include "dancenet/motion/pose.hpp"

#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/quaternion.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dancenet::motion {

Eigen::MatrixXf to_pose_vectors(const Motion& m) {
  const int T = m.frames(), J = m.skeleton.joints();
  const WorldPose w = forward_kinematics(m);
  std::vector<Eigen::Quaternionf> q = m.local_rotations;
  for (int j = 0; j < J && T > 0; ++j)
    if (q[j].w() < 0) q[j].coeffs() = -q[j].coeffs();
  align_hemispheres(q, J);
  Eigen::MatrixXf p(T, kPoseStride * J);
  for (int t = 0; t < T; ++t) {
    const Eigen::Vector3f root = w.positions[size_t(t) * J];
    for (int j = 0; j < J; ++j) {
      const size_t i = size_t(t) * J + j;
      const Eigen::Vector3f pos = j == 0 ? root : Eigen::Vector3f(w.positions[i] - root);
      p.block<1, 3>(t, kPoseStride * j) = pos.transpose();
      p.block<1, 4>(t, kPoseStride * j + 3) = q[i].coeffs().transpose();  // Eigen stores x,y,z,w
    }
  }
  return p;
}

Motion from_pose_vectors(const Eigen::MatrixXf& p, const Skeleton& s, float fps) {
  const int J = s.joints();
  if (p.cols() != kPoseStride * J)
    throw std::runtime_error("pose vectors have " + std::to_string(p.cols()) + " columns, the skeleton needs " +
                             std::to_string(kPoseStride * J));
  if (!p.allFinite()) throw std::runtime_error("pose vectors hold a non-finite value");
  Motion m;
  m.skeleton = s;
  m.fps = fps;
  for (int t = 0; t < p.rows(); ++t) {
    m.root_positions.emplace_back(p(t, 0), p(t, 1), p(t, 2));
    for (int j = 0; j < J; ++j) {
      const int c = kPoseStride * j + 3;
      m.local_rotations.push_back(qnormalise(Eigen::Quaternionf(p(t, c + 3), p(t, c), p(t, c + 1), p(t, c + 2))));
    }
  }
  return m;
}

Motion resample(const Motion& m, float fps) {
  if (!(fps > 0) || fps > 10000) throw std::runtime_error("resample: bad frame rate " + std::to_string(fps));
  Motion r;
  r.skeleton = m.skeleton;
  r.fps = fps;
  r.beats = m.beats;
  const int T = m.frames(), J = m.skeleton.joints();
  if (T == 0) return r;
  const int frames = static_cast<int>(std::floor(m.duration() * fps + 1e-6)) + 1;
  for (int k = 0; k < frames; ++k) {
    const double src = k * double(m.fps) / fps;
    const int i = std::min(static_cast<int>(std::floor(src + 1e-9)), T - 1);
    const int i1 = std::min(i + 1, T - 1);
    const float a = std::clamp(static_cast<float>(src - i), 0.0f, 1.0f);
    r.root_positions.push_back((1 - a) * m.root_positions[i] + a * m.root_positions[i1]);
    for (int j = 0; j < J; ++j) r.local_rotations.push_back(qslerp(m.rotation(i, j), m.rotation(i1, j), a));
  }
  return r;
}

Motion slice_frames(const Motion& m, int first, int count) {
  if (first < 0 || count < 0 || first + count > m.frames())
    throw std::runtime_error("slice_frames: frames [" + std::to_string(first) + ", " + std::to_string(first + count) +
                             ") are outside the motion's " + std::to_string(m.frames()));
  const size_t J = m.skeleton.joints();
  Motion r;
  r.skeleton = m.skeleton;
  r.fps = m.fps;
  r.root_positions.assign(m.root_positions.begin() + first, m.root_positions.begin() + first + count);
  r.local_rotations.assign(m.local_rotations.begin() + first * J, m.local_rotations.begin() + (first + count) * J);
  const double shift = first / double(m.fps), end = (count - 1) / double(m.fps);
  for (double b : m.beats)
    if (b - shift >= 0 && b - shift <= end) r.beats.push_back(b - shift);
  return r;
}

}  // namespace dancenet::motion
