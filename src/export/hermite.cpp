// Piecewise cubic Hermite tracks: evaluation, exact splitting, the DESIGN.md interval
// splines appended as knots, and rounding knot times to glTF's float precision.
#include "dancenet/export/hermite.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace dancenet::exporter {
namespace {

// The cubic on [t0, t1] with end values v0, v1 and end slopes m0, m1 (per second), and its
// derivative, in the Hermite basis of normalised time s = (t - t0) / h.
struct Cubic {
  double t0, h, v0, m0, v1, m1;
  double value(double t) const {
    const double s = (t - t0) / h, s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * v0 + (s3 - 2 * s2 + s) * h * m0 + (-2 * s3 + 3 * s2) * v1 +
           (s3 - s2) * h * m1;
  }
  double slope(double t) const {
    const double s = (t - t0) / h, s2 = s * s;
    return ((6 * s2 - 6 * s) * v0 + (3 * s2 - 4 * s + 1) * h * m0 + (-6 * s2 + 6 * s) * v1 +
            (3 * s2 - 2 * s) * h * m1) / h;
  }
};

Cubic segment(const HermiteTrack& tr, int k) {
  return {tr.times[k], tr.times[k + 1] - tr.times[k], tr.values[k], tr.out_slopes[k],
          tr.values[k + 1], tr.in_slopes[k + 1]};
}

// Index of the knot equal to t, or -1; and otherwise the segment k with t_k < t < t_k+1.
struct Where {
  int knot = -1, seg = -1;
};

Where locate(const HermiteTrack& tr, double t) {
  auto it = std::lower_bound(tr.times.begin(), tr.times.end(), t);
  const int i = static_cast<int>(it - tr.times.begin());
  if (it != tr.times.end() && *it == t) return {i, -1};
  return {-1, i - 1};  // seg -1 before the first knot, K-1 after the last
}

}  // namespace

double HermiteTrack::value(double t) const {
  const Where w = locate(*this, t);
  if (w.knot >= 0) return values[w.knot];
  if (w.seg < 0) return values.front();
  if (w.seg >= knots() - 1) return values.back();
  return segment(*this, w.seg).value(t);
}

double HermiteTrack::slope(double t, int side) const {
  const Where w = locate(*this, t);
  if (w.knot >= 0) {
    if (side < 0) return w.knot == 0 ? 0.0 : in_slopes[w.knot];
    return w.knot == knots() - 1 ? 0.0 : out_slopes[w.knot];
  }
  if (w.seg < 0 || w.seg >= knots() - 1) return 0.0;
  return segment(*this, w.seg).slope(t);
}

HermiteTrack HermiteTrack::split_at(const std::vector<double>& at) const {
  for (size_t i = 1; i < at.size(); ++i)
    if (!(at[i] >= at[i - 1])) throw std::runtime_error("Hermite track: split times are not ascending");
  HermiteTrack out;
  auto push = [&](double t, double v, double in, double o) {
    out.times.push_back(t);
    out.values.push_back(v);
    out.in_slopes.push_back(in);
    out.out_slopes.push_back(o);
  };
  const int K = knots();
  size_t i = 0;
  for (int k = 0; k <= K; ++k) {
    // New knots strictly before knot k (k == K: after the last knot).
    for (; i < at.size() && (k == K || at[i] < times[k]); ++i) {
      const double t = at[i];
      if (!out.times.empty() && out.times.back() == t) continue;
      if (k == 0 || k == K) {
        push(t, k == 0 ? values.front() : values.back(), 0.0, 0.0);
      } else {
        const Cubic c = segment(*this, k - 1);
        const double m = c.slope(t);
        push(t, c.value(t), m, m);
      }
    }
    if (k == K) break;
    while (i < at.size() && at[i] == times[k]) ++i;
    // The track is constant outside its knots, so an end knot's outer slope becomes 0 once
    // the curve extends past it.
    const bool extends_after = k == K - 1 && i < at.size();
    push(times[k], values[k], (k == 0 && !out.times.empty()) ? 0.0 : in_slopes[k], extends_after ? 0.0 : out_slopes[k]);
  }
  return out;
}

void HermiteTrack::validate(const char* what) const {
  const std::string name = what;
  if (times.empty()) throw std::runtime_error(name + ": Hermite track has no knots");
  if (values.size() != times.size() || in_slopes.size() != times.size() ||
      out_slopes.size() != times.size())
    throw std::runtime_error(name + ": Hermite track has " + std::to_string(times.size()) +
                                " knot times but " + std::to_string(values.size()) + " values, " +
                                std::to_string(in_slopes.size()) + " in-slopes, " +
                                std::to_string(out_slopes.size()) + " out-slopes");
  for (int k = 0; k < knots(); ++k) {
    if (!std::isfinite(times[k]) || !std::isfinite(values[k]) || !std::isfinite(in_slopes[k]) ||
        !std::isfinite(out_slopes[k]))
      throw std::runtime_error(name + ": Hermite track knot " + std::to_string(k) +
                                  " is not finite");
    if (k > 0 && !(times[k] > times[k - 1]))
      throw std::runtime_error(name + ": Hermite track knot times are not increasing at knot " +
                                  std::to_string(k));
  }
}

void append_interval(HermiteTrack& track, double t0, double t1, double u2, double u3,
                     const std::array<double, 4>& p, const std::array<double, 4>& s) {
  if (!(t1 > t0) || !std::isfinite(t0) || !std::isfinite(t1))
    throw std::runtime_error("Hermite interval: needs finite t0 < t1, got " +
                                std::to_string(t0) + ", " + std::to_string(t1));
  if (!(0 < u2 && u2 < u3 && u3 < 1))
    throw std::runtime_error("Hermite interval: needs 0 < u2 < u3 < 1, got u2 = " +
                                std::to_string(u2) + ", u3 = " + std::to_string(u3));
  const double h = t1 - t0;
  const std::array<double, 4> t = {t0, t0 + u2 * h, t0 + u3 * h, t1};
  int first = 0;
  if (!track.times.empty()) {
    const double last = track.times.back();
    if (last == t0) {
      if (std::abs(track.values.back() - p[0]) > 1e-6 * std::max(1.0, std::abs(p[0])))
        throw std::runtime_error("Hermite interval at t = " + std::to_string(t0) +
                                    " s starts at " + std::to_string(p[0]) +
                                    " but the track ends at " + std::to_string(track.values.back()));
      track.out_slopes.back() = s[0] / h;
      first = 1;
    } else if (last > t0) {
      throw std::runtime_error("Hermite interval at t = " + std::to_string(t0) +
                                  " s starts before the track's last knot");
    }
  }
  for (int i = first; i < 4; ++i) {
    track.times.push_back(t[i]);
    track.values.push_back(p[i]);
    track.in_slopes.push_back(s[i] / h);
    track.out_slopes.push_back(s[i] / h);
  }
}

HermiteTrack round_times_to_float(const HermiteTrack& track) {
  HermiteTrack out;
  for (int k = 0; k < track.knots(); ++k) {
    const double t = static_cast<float>(track.times[k]);
    if (!out.times.empty() && out.times.back() == t) {
      out.out_slopes.back() = track.out_slopes[k];
      continue;
    }
    out.times.push_back(t);
    out.values.push_back(track.values[k]);
    out.in_slopes.push_back(track.in_slopes[k]);
    out.out_slopes.push_back(track.out_slopes[k]);
  }
  return out;
}

std::vector<double> shared_knots(const HermiteTrack* tracks, int n) {
  std::set<double> all;
  for (int c = 0; c < n; ++c) all.insert(tracks[c].times.begin(), tracks[c].times.end());
  if (all.size() == 1) all.insert(*all.begin() + 1.0);
  return {all.begin(), all.end()};
}

}  // namespace dancenet::exporter
