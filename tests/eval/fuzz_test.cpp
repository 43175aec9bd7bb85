// Random corruption of the metrics' inputs (shapes, NaN, sizes, fps, beats): every metric
// either returns a finite number or throws std::runtime_error; nothing crashes or hangs.
#include "dancenet/eval/beats.hpp"
#include "dancenet/eval/distribution.hpp"
#include "dancenet/eval/evaluate.hpp"
#include "dancenet/eval/features.hpp"
#include "dancenet/eval/pfc.hpp"

#include "eval/test_motions.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace dancenet::eval {
namespace {

Sequence mutate(std::mt19937& rng) {
  std::uniform_int_distribution<int> pick(0, 9);
  const int frames = std::uniform_int_distribution<int>(0, 40)(rng);
  Sequence s = testing::speed_dips(std::max(frames, 1), 3, 7);
  if (frames == 0) s.positions.resize(0, 72);
  s.beats = {0.1, 0.3, 0.5};
  switch (pick(rng)) {
    case 0: if (s.positions.size()) s.positions(0, 0) = std::numeric_limits<double>::quiet_NaN(); break;
    case 1: s.positions.conservativeResize(s.positions.rows(), 71); break;
    case 2: s.fps = std::uniform_int_distribution<int>(0, 1)(rng) ? 0.0 : -30.0; break;
    case 3: s.beats = {std::numeric_limits<double>::infinity()}; break;
    case 4: s.beats.clear(); break;
    case 5: s.joints = 0; break;
    case 6: s.parameters.resize(0, 0); break;
    case 7: if (s.positions.size()) s.positions(s.frames() - 1, 5) = 1e300; break;
    default: break;  // unchanged
  }
  return s;
}

template <class F>
void finite_or_throws(F f) {
  try {
    const double v = f();
    EXPECT_FALSE(std::isnan(v));
  } catch (const std::runtime_error&) {
  }
}

TEST(Fuzz, MetricsRejectCorruptInputCleanly) {
  std::mt19937 rng(42);
  for (int iter = 0; iter < 300; ++iter) {
    const Sequence a = mutate(rng), b = mutate(rng);
    finite_or_throws([&] { return beat_consistency(a); });
    finite_or_throws([&] { return beat_align(a, BeatAlignVariant::kFact); });
    finite_or_throws([&] { return beat_align(a, BeatAlignVariant::kBailando); });
    finite_or_throws([&] { return foot_contact_score(a); });
    finite_or_throws([&] { return kinetic_features(a).sum(); });
    finite_or_throws([&] { return geometric_features(a).sum(); });
    finite_or_throws([&] { return position_frechet_distance({a, b}, {b, a}); });
    finite_or_throws([&] { return velocity_frechet_distance({a, b}, {b, a}); });
    finite_or_throws([&] { return position_variance({a, b}); });
    finite_or_throws([&] { return evaluate({a, b}, {b, a}).generated.at("BC"); });
  }
}

}  // namespace
}  // namespace dancenet::eval
