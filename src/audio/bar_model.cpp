// The shipped bar model (bars.hpp), written by `dancenet fit-bars --cpp`: remake it with
// tools/fit-bars rather than editing it. Fitted with l2 1 on midi (29 songs) synth (64 songs).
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
            {-0.0675560165, 0.520986042, 0.661189677, 0.890641235, 0.121519148, -0.141853858, -0.0953145519,
             0.126871845, -0.144403256, -0.493185916, -0.502591152, -0.211106644, 0.0210711686, 0.0307373226,
             -0.0687985672, -0.388945392, -0.191876836, -0.418759327, 0.0775318346, 0.115911358, 0.0599865546},
            {0.103154423, 0.172951987, 0.445292629, 0.632928884, 0.0509105567, -0.0578878028, 0.279789059}),
      meter(4, 1.44465484,
            {1.01381084, 1.0713918, 0.357884636, 1.05457553, 0.0824041507, -0.256554297, -0.00623837764,
             -0.461462247, 0.107272101, -0.0106802628, -0.509814386, 0.0767332488, 0.127644974, 0.276898663,
             -0.487490242, -0.958766634, 0.0172381686, -0.376512708, -0.166614403, -0.24087171, -0.865405617,
             -0.0671590185, -0.230263973, -0.367927835, -0.17495099, 0.00156617088, 0.362328001, 0.589118763},
            {-0.0165161699, 0.220941491, 0.501838136, 0.463446236, 0.201838485, 0.0582164066, -0.0951946274}),
  }};
  return model;
}

}  // namespace dancenet::audio
