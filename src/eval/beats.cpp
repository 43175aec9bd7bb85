// BC and BA (see beats.hpp for the definitions and where they come from).
#include "dancenet/eval/beats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dancenet::eval {
namespace {

// Music beats as (fractional) frames within [0, last_frame]; throws when none is.
std::vector<double> music_frames(const Sequence& s, double last_frame, bool round, const char* what) {
  std::vector<double> out;
  for (double b : s.beats) {
    if (!std::isfinite(b)) throw std::runtime_error(std::string(what) + ": " + describe(s) + ": a beat time is not finite");
    const double f = round ? std::round(b * s.fps) : b * s.fps;
    if (f >= 0 && f <= last_frame) out.push_back(f);
  }
  if (out.empty())
    throw std::runtime_error(std::string(what) + ": " + describe(s) + ": no music beat within the motion (" +
                             std::to_string(s.beats.size()) + " beats given)");
  return out;
}

// Mean over `from` of exp(−d²/2σ²), d the distance to the nearest element of `to`; 0 when `to` is empty.
template <class A, class B>
double mean_nearest_gaussian(const std::vector<A>& from, const std::vector<B>& to, double sigma) {
  if (from.empty() || to.empty()) return 0.0;
  double sum = 0;
  for (A f : from) {
    double best = std::numeric_limits<double>::infinity();
    for (B t : to) best = std::min(best, std::abs(double(f) - double(t)));
    sum += std::exp(-best * best / (2 * sigma * sigma));
  }
  return sum / double(from.size());
}

}  // namespace

std::vector<double> speed_envelope(const Sequence& s) {
  std::vector<double> e(s.frames(), 0.0);
  for (int t = 1; t < s.frames(); ++t)
    for (int j = 0; j < s.joints; ++j) e[t] += (s.position(t, j) - s.position(t - 1, j)).norm();
  return e;
}

std::vector<int> local_minima(const std::vector<double>& e, int order) {
  const int n = static_cast<int>(e.size());
  std::vector<int> out;
  for (int t = 0; t < n; ++t) {
    bool minimum = true;
    for (int i = 1; i <= order && minimum; ++i) {
      const int lo = std::max(0, t - i), hi = std::min(n - 1, t + i);
      minimum = e[t] < e[lo] && e[t] < e[hi];
    }
    if (minimum) out.push_back(t);
  }
  return out;
}

std::vector<double> gaussian_smooth(const std::vector<double>& v, double sigma) {
  const int n = static_cast<int>(v.size());
  const int radius = static_cast<int>(4.0 * sigma + 0.5);
  std::vector<double> w(2 * radius + 1);
  double total = 0;
  for (int i = -radius; i <= radius; ++i) total += w[i + radius] = std::exp(-0.5 * i * i / (sigma * sigma));
  for (double& x : w) x /= total;
  // 'reflect' extends d c b a | a b c d | d c b a, periodically for kernels longer than the signal.
  auto at = [&](int i) {
    const int period = 2 * n;
    i %= period;
    if (i < 0) i += period;
    return v[i < n ? i : period - 1 - i];
  };
  std::vector<double> out(n, 0.0);
  for (int t = 0; t < n; ++t)
    for (int i = -radius; i <= radius; ++i) out[t] += w[i + radius] * at(t + i);
  return out;
}

double beat_consistency(const Sequence& s, double sigma_frames) {
  check_positions(s, 3, "BC");
  const std::vector<double> music = music_frames(s, s.frames() - 1, false, "BC");
  return mean_nearest_gaussian(music, local_minima(speed_envelope(s), 1), sigma_frames);
}

BeatAlignVariant beat_align_variant(const std::string& name) {
  if (name == "fact") return BeatAlignVariant::kFact;
  if (name == "bailando") return BeatAlignVariant::kBailando;
  throw std::runtime_error("unknown beat alignment variant '" + name + "' (use fact or bailando)");
}

const char* to_string(BeatAlignVariant v) { return v == BeatAlignVariant::kFact ? "fact" : "bailando"; }

double beat_align(const Sequence& s, BeatAlignVariant variant, double sigma_frames) {
  check_positions(s, 3, "BA");
  if (variant == BeatAlignVariant::kFact) {
    const int order = std::max(1, static_cast<int>(std::lround(10.0 * s.fps / 60.0)));
    const std::vector<double> music = music_frames(s, s.frames() - 1, true, "BA");
    return mean_nearest_gaussian(local_minima(speed_envelope(s), order), music, sigma_frames);
  }
  std::vector<double> v(s.frames() - 1, 0.0);
  for (int t = 0; t + 1 < s.frames(); ++t) {
    for (int j = 0; j < s.joints; ++j) v[t] += (s.position(t + 1, j) - s.position(t, j)).norm();
    v[t] /= s.joints;
  }
  const std::vector<double> music = music_frames(s, s.frames() - 2, true, "BA");
  return mean_nearest_gaussian(music, local_minima(gaussian_smooth(v, 5.0), 1), sigma_frames);
}

}  // namespace dancenet::eval
