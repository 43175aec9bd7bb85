// The input checks shared by the animation writers (motion_checks.hpp).
#include "motion_checks.hpp"

#include "dancenet/motion/formats.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dancenet::exporter {

void check_animation_input(const motion::Motion& m, const GltfOptions& o, const char* format) {
  const std::string what(format);
  motion::validate_motion(m, what, 1e-2f);
  const motion::Skeleton& s = m.skeleton;
  const int J = s.joints();
  if (m.frames() == 0) throw std::runtime_error(what + ": the motion has no frames");
  if (o.sampling != Sampling::curves) return;
  if (!o.tracks) throw std::runtime_error(what + ": sampling 'curves' needs the motion's Hermite tracks");
  if (o.tracks->local_rotation.size() != size_t(J))
    throw std::runtime_error(what + ": the Hermite tracks have " + std::to_string(o.tracks->local_rotation.size()) +
                             " joints, the skeleton " + std::to_string(J));
  for (const auto& tr : o.tracks->root_position) tr.validate("pelvis position");
  for (int j = 0; j < J; ++j)
    for (const auto& tr : o.tracks->local_rotation[j]) tr.validate(s.names[j].c_str());
}

void check_tracks_match(const motion::Motion& m, const MotionTracks& tr, const char* format) {
  const std::string what(format);
  const int J = m.skeleton.joints();
  for (int t = 0; t < m.frames(); ++t) {
    const double time = t / double(m.fps);
    for (int c = 0; c < 3; ++c)
      if (std::abs(tr.root_position[c].value(time) - m.root_positions[t][c]) > 1e-3)
        throw std::runtime_error(what + ": the Hermite tracks' pelvis position differs from the motion at frame " +
                                 std::to_string(t));
    for (int j = 0; j < J; ++j) {
      Eigen::Quaternionf q(float(tr.local_rotation[j][3].value(time)), float(tr.local_rotation[j][0].value(time)),
                           float(tr.local_rotation[j][1].value(time)), float(tr.local_rotation[j][2].value(time)));
      if (std::abs(std::abs(q.normalized().dot(m.rotation(t, j).normalized())) - 1) > 1e-3)
        throw std::runtime_error(what + ": the Hermite tracks' rotation of " + m.skeleton.names[j] +
                                 " differs from the motion at frame " + std::to_string(t));
    }
  }
}

}  // namespace dancenet::exporter
