// What a bar grid's score reads, shared by the bar tracker (bars.cpp) and its fit (bar_fit.cpp).
#pragma once

#include <Eigen/Core>

#include <vector>

#include "dancenet/audio/bars.hpp"

namespace dancenet::audio {

// Beat i's position in the bar of `grid` (0 at a downbeat); beats before the first downbeat
// count up to it.
inline int bar_position(int i, const BarGrid& grid) {
  const int m = grid.beats_per_bar;
  return ((i - grid.phase) % m + m) % m;
}

// Whether `beats` beats are enough for bars of m beats (two bars).
inline bool enough_beats(int beats, int beats_per_bar) { return beats_per_bar >= 2 && beats >= 2 * beats_per_bar; }

// Every grid of `meters` that `beats` beats are enough for, meter by meter, phase 0 first.
inline std::vector<BarGrid> bar_grids(const std::vector<int>& meters, int beats) {
  std::vector<BarGrid> grids;
  for (int m : meters)
    if (enough_beats(beats, m))
      for (int p = 0; p < m; ++p) grids.push_back({m, p});
  return grids;
}

// The grid's features: for each position k of the bar, row by row, each cue's mean over the
// beats at k; then each cue's correlation with itself m beats later. Length (m + 1) ·
// kNumBarCues. The model's score is its template · these + the meter's bias.
Eigen::VectorXd grid_features(const BarCues& cues, const BarGrid& grid);

// A meter's template as one vector in grid_features' order.
Eigen::VectorXd template_vector(const MeterTemplate& t);

}  // namespace dancenet::audio
