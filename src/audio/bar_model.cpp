// The shipped bar model (bars.hpp), written by `dancenet fit-bars --cpp`: remake it with
// tools/fit-bars rather than editing it. Fitted with l2 3 on the songs of
//   midi (29), mma (109), synth (64).
#include "dancenet/audio/bars.hpp"

namespace dancenet::audio {
namespace {

MeterTemplate meter(int m, double bias, std::vector<double> position, std::vector<double> repeat) {
  MeterTemplate t;
  t.beats_per_bar = m;
  t.bias = bias;
  t.position_weights = Eigen::Map<const decltype(t.position_weights)>(position.data(), m, kNumBarCues);
  t.repeat_weights = Eigen::Map<const decltype(t.repeat_weights)>(repeat.data());
  return t;
}

}  // namespace

const BarModel& default_bar_model() {
  // meter(beats per bar, bias, position weights (a row of cues per position), repeat weights);
  // the cues in BarCue's order.
  static const BarModel model{{
      meter(3, 0,
            {0.198276666, 0.493931656, 0.537737822, 0.768559054, 0.276663409, -0.0356009986, 0.262406139,
             -0.0150088002, -0.152570752, -0.408966738, -0.365471872, -0.35508622, -0.116824168, -0.16279564,
             -0.188191573, -0.348894992, -0.136775868, -0.415832895, 0.0722260095, 0.148841215, -0.101315135},
            {0.0692750367, 0.22473921, 0.120880529, 0.34307264, -0.032136628, -0.155606886, 0.0215244659}),
      meter(4, 0.931230765,
            {0.668167731, 1.23624357, 0.201647649, 0.508496586, 0.301107332, -0.184532078, 0.354787944,
             -0.631795722, -0.0138863483, -0.395320325, -0.366022225, -0.0300531382, 0.204722075, -0.197158845,
             -0.140061357, -1.14332162, 0.109655495, -0.0708827704, -0.219978264, -0.32757072, -0.445545988,
             0.0985865033, -0.087361693, 0.0789522491, -0.0795059828, -0.0573452815, 0.301555584, 0.282361041},
            {0.270465552, 0.085367677, 0.268040197, 0.406458111, 0.113393011, 0.062893297, 0.0949638757}),
  }};
  return model;
}

}  // namespace dancenet::audio
