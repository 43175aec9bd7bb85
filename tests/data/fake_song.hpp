// Deterministic fake training pairs for the data and train tests (no audio or motion
// decoding involved): values depend on the song index and the row, so mix-ups show.
#pragma once

#include "dancenet/data/cache.hpp"

#include <cmath>
#include <string>

namespace dancenet::data::testing {

inline SongData fake_song(int index, int beats, int subwindows = 4) {
  SongData s;
  s.name = "song" + std::to_string(index);
  s.music = s.name + ".wav";
  s.motion = s.name + ".json";
  s.style = index % 2 ? "house" : "waltz";
  s.duration_s = beats * 0.5;
  s.tempo_bpm = 120;
  for (int b = 0; b < beats; ++b) s.beats.push_back(0.25 + 0.5 * b);
  s.true_beats = s.beats;
  auto value = [&](int row, int col, int salt) {
    return static_cast<float>(std::sin(0.37 * row + 0.11 * col + 1.7 * index + salt));
  };
  for (int b = 0; b < beats; ++b) {
    for (int i = 0; i < kFeatureDim; ++i) s.beat_features.push_back(value(b, i, 0));
    for (int i = 0; i < kPoseDim; ++i) s.key_poses.push_back(value(b, i, 1));
  }
  for (int m = 0; m + 1 < beats; ++m) {
    for (int i = 0; i < subwindows * kFeatureDim; ++i) s.interval_features.push_back(value(m, i, 2));
    for (int i = 0; i < kCurveDim; ++i) s.curves.push_back(value(m, i, 3));
  }
  for (int i = 0; i < kPoseDim; ++i) s.start_pose.push_back(value(-1, i, 1));
  return s;
}

}  // namespace dancenet::data::testing
