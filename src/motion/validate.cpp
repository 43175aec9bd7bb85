// Motion invariant checks shared by the readers, writers and the CLI.
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <cmath>
#include <stdexcept>

namespace dancenet::motion {

void validate_motion(const Motion& m, const std::string& what, float tol) {
  validate_skeleton(m.skeleton, what);
  if (!(m.fps > 0) || !std::isfinite(m.fps) || m.fps > 10000)
    throw std::runtime_error(what + ": bad frame rate " + std::to_string(m.fps));
  const size_t T = m.root_positions.size(), J = m.skeleton.joints();
  if (m.local_rotations.size() != T * J)
    throw std::runtime_error(what + ": " + std::to_string(m.local_rotations.size()) + " rotations for " +
                             std::to_string(T) + " frames of " + std::to_string(J) + " joints");
  for (size_t t = 0; t < T; ++t)
    if (!m.root_positions[t].allFinite())
      throw std::runtime_error(what + ": root position of frame " + std::to_string(t) + " is not finite");
  for (size_t i = 0; i < m.local_rotations.size(); ++i) {
    const float n = m.local_rotations[i].norm();
    if (!std::isfinite(n) || std::abs(n - 1.0f) > tol)
      throw std::runtime_error(what + ": rotation of frame " + std::to_string(i / J) + ", joint " +
                               m.skeleton.names[i % J] + " is not a unit quaternion (norm " + std::to_string(n) + ")");
  }
  for (double b : m.beats)
    if (!std::isfinite(b)) throw std::runtime_error(what + ": a beat time is not finite");
}

}  // namespace dancenet::motion
