// The motion module's per-interval curves (DESIGN.md's 4-knot splines) as the exporter's
// per-parameter Hermite tracks.
#include "dancenet/export/hermite.hpp"

#include <stdexcept>
#include <string>

namespace dancenet::exporter {

MotionTracks tracks_from_curves(const motion::CurveFit& fit, int joints) {
  if (fit.intervals.empty()) throw std::runtime_error("curves → glTF tracks: no intervals");
  if (fit.parameters() != 7 * joints)
    throw std::runtime_error("curves → glTF tracks: " + std::to_string(fit.parameters()) + " parameters per interval, want 7 × " +
                             std::to_string(joints) + " joints");
  const double origin = fit.intervals.front().begin_s;
  MotionTracks tracks;
  tracks.local_rotation.resize(joints);
  auto append = [&](HermiteTrack& track, const motion::CurveInterval& iv, int parameter) {
    const motion::HermiteCurve& c = iv.curves.at(parameter);
    append_interval(track, iv.begin_s - origin, iv.end_s - origin, c.u2, c.u3, {c.p1, c.p2, c.p3, c.p4},
                    {c.s1, c.s2, c.s3, c.s4});
  };
  for (size_t i = 0; i < fit.intervals.size(); ++i) {
    const auto& iv = fit.intervals[i];
    if (iv.curves.size() != size_t(7 * joints))
      throw std::runtime_error("curves → glTF tracks: interval " + std::to_string(i) + " has " +
                               std::to_string(iv.curves.size()) + " curves, want " + std::to_string(7 * joints));
    for (int c = 0; c < 3; ++c) append(tracks.root_position[c], iv, c);
    for (int j = 0; j < joints; ++j)
      for (int c = 0; c < 4; ++c) append(tracks.local_rotation[j][c], iv, 7 * j + 3 + c);
  }
  return tracks;
}

}  // namespace dancenet::exporter
