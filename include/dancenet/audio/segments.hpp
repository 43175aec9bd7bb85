// Features pooled per beat (stage 1) and per beat interval (stage 2). The dataset
// statistics that standardise them are the data module's (data/stats.hpp).
#pragma once

#include <vector>

#include "dancenet/audio/constants.hpp"
#include "dancenet/audio/filters.hpp"

namespace dancenet::audio {

inline constexpr double kBeatWindowSeconds = 0.5;  // Hamming window centred on each beat
inline constexpr int kDefaultSubWindows = 4;        // S, sub-windows per beat interval

// Per-beat features, L × D for L beats (D = frames.cols(), 52 for frame features): the
// frames within ±0.25 s of each beat, weighted by a Hamming window over that span
// (0.54 + 0.46·cos(2π·(t_frame − t_beat)/0.5 s)) and averaged (weights sum to 1). A beat
// with no frame in its window (beyond the end) takes the nearest frame.
Matrix beat_features(const Matrix& frames, const std::vector<double>& beats);

// Per-interval features, M × (S·D) for the M = L−1 intervals between consecutive beats:
// [b_i, b_{i+1}) is split into S equal sub-windows, the frames whose centre falls in each
// are averaged (an empty sub-window takes the frame nearest its centre), and the S means
// are concatenated in time order. Fewer than 2 beats: 0 × (S·D).
Matrix interval_features(const Matrix& frames, const std::vector<double>& beats,
                         int sub_windows = kDefaultSubWindows);

}  // namespace dancenet::audio
