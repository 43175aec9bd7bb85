// Validation and cropping of the eval module's plain-data dances.
#include "dancenet/eval/sequence.hpp"

#include <algorithm>
#include <stdexcept>

namespace dancenet::eval {

std::string describe(const Sequence& s) {
  return s.name.empty() ? std::string("dance (unnamed)") : "dance '" + s.name + "'";
}

void check_positions(const Sequence& s, int min_frames, const char* what) {
  const std::string who = std::string(what) + ": " + describe(s);
  if (!(s.fps > 0) || s.fps > 10000) throw std::runtime_error(who + ": fps must be in (0, 10000]");
  if (s.joints <= 0) throw std::runtime_error(who + ": no joints");
  if (s.positions.cols() != 3 * s.joints)
    throw std::runtime_error(who + ": positions have " + std::to_string(s.positions.cols()) +
                             " columns, expected 3 x " + std::to_string(s.joints) + " joints");
  if (s.frames() < min_frames)
    throw std::runtime_error(who + ": " + std::to_string(s.frames()) + " frames, need at least " +
                             std::to_string(min_frames));
  if (!s.positions.allFinite()) throw std::runtime_error(who + ": positions contain NaN or infinity");
}

void check_smpl(const Sequence& s, const char* what) {
  if (s.joints != 24)
    throw std::runtime_error(std::string(what) + ": " + describe(s) + ": " + std::to_string(s.joints) +
                             " joints, the AIST++ features need the 24 SMPL joints in SMPL order");
}

Sequence crop(const Sequence& s, int frames) {
  Sequence out = s;
  frames = std::clamp(frames, 0, s.frames());
  out.positions = s.positions.topRows(frames);
  if (s.parameters.rows() > 0) out.parameters = s.parameters.topRows(std::min<int>(frames, s.parameters.rows()));
  return out;
}

}  // namespace dancenet::eval
