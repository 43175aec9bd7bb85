// Batches of training windows as the two stages consume them, with padding masks.
//
// Every batch has the same time length — the cache's window length L for stage 1 (beats)
// and L − 1 for stage 2 (intervals) — so shapes never change from step to step; windows
// of songs shorter than L are zero-padded and masked out (mask 0).
#pragma once

#include "dancenet/data/cache.hpp"
#include "dancenet/model/normalisation.hpp"
#include "dancenet/model/key_line.hpp"

#include <span>
#include <vector>

namespace dancenet::train {

struct WindowBatch {
  int stage = 1;
  int batch = 0;     // B
  int length = 0;    // T: beats (stage 1) or intervals (stage 2) per row
  int in_dim = 0;    // 52 (stage 1) or S·52 (stage 2)
  int out_dim = 0;   // per joint: 7 (stage 1) or 56 (stage 2)
  std::vector<float> music;       // B×T×in_dim, standardised features
  std::vector<float> target;      // B×T×24×out_dim: key poses (1) or curves (2), raw
  std::vector<float> start_pose;  // stage 1: B×24×7, the pose right before each window
  std::vector<float> keyposes;    // stage 2: B×(T+1)×24×7, key poses at the interval ends
  std::vector<float> mask;        // B×T: 1 for real steps, 0 for padding
  float valid_fraction() const;   // share of unmasked steps
};

// The statistics batches standardise music features with (from the cache's training split).
struct FeatureNorm {
  data::Stats beat, interval;
  static FeatureNorm from_cache(const data::Cache& cache);
};

// The normalisation of a stage's outputs and key poses from the cache's training split
// (model/normalisation.hpp): stage 1 over its key poses (24×7), stage 2 over its curve
// numbers (24×56) and, for the key poses it reads, the key poses' statistics. Stage 2's curve
// numbers are taken relative to the `residual_knots` line through their key poses
// (model/key_line.hpp), as the model then predicts them.
model::StageNorm stage_norm(const data::Cache& cache, int stage, model::KeyLine residual_knots = model::KeyLine::kNone);

// The unmasked steps of a window's row: its beats (stage 1) or the intervals between them (stage 2).
int valid_steps(const data::Window& window, int stage);

// Builds the batch of `windows[indices[i]]`, i = 0..B−1. Stage 1's start pose is the key
// pose one beat before the window (the dance's first frame for a window at beat 0), i.e.
// the right shift of the key-pose sequence continues across window boundaries.
WindowBatch make_batch(const data::Cache& cache, const FeatureNorm& norm, int stage,
                 const std::vector<data::Window>& windows, std::span<const int> indices);

// The windows of one split, in cache order.
std::vector<data::Window> split_windows(const data::Cache& cache, data::Split split);

}  // namespace dancenet::train
