// A bar model of one meter with every weight 0, for the tests of a user's bar model: its only
// meter wins every song, so the bars it finds are exactly that many beats long, unlike the
// shipped model's 3 and 4.
#pragma once

#include <string>

#include "dancenet/audio/bar_model_file.hpp"
#include "dancenet/audio/bars.hpp"

namespace dancenet::test {

inline audio::MeterTemplate flat_meter(int beats_per_bar) {
  audio::MeterTemplate t;
  t.beats_per_bar = beats_per_bar;
  t.position_weights.setZero(beats_per_bar, audio::kNumBarCues);
  t.repeat_weights.setZero();
  return t;
}

// Writes the one-meter model to `path` as `dancenet fit-bars --model` writes a file; returns `path`.
inline std::string write_flat_bar_model(const std::string& path, int beats_per_bar) {
  audio::write_bar_model(path, audio::BarModel{{flat_meter(beats_per_bar)}});
  return path;
}

}  // namespace dancenet::test
