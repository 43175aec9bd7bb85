// Assembling padded, masked batches from cache windows (see batch.hpp).
#include "dancenet/train/batch.hpp"

#include "dancenet/model/key_line.hpp"
#include "dancenet/data/stats.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace dancenet::train {

using namespace dancenet::data;

float WindowBatch::valid_fraction() const {
  if (mask.empty()) return 0.0f;
  double s = 0;
  for (float m : mask) s += m;
  return static_cast<float>(s / mask.size());
}

FeatureNorm FeatureNorm::from_cache(const Cache& cache) {
  return {cache.stats("beat_features"), cache.stats("interval_features")};
}

std::vector<Window> split_windows(const Cache& cache, Split split) {
  std::vector<Window> out;
  for (const Window& w : cache.windows())
    if (cache.song(w.song).split == split) out.push_back(w);
  return out;
}

model::StageNorm stage_norm(const Cache& cache, int stage, model::KeyLine residual_knots) {
  if (stage != 1 && stage != 2) throw std::runtime_error("stage must be 1 or 2");
  StatsAccumulator keys(kPoseDim), curves(kCurveDim);
  for (int i = 0; i < cache.num_songs(); ++i) {
    const SongView s = cache.song(i);
    if (s.split != Split::kTrain) continue;
    keys.add(s.key_poses, s.beats);
    if (stage != 2) continue;
    std::vector<float> relative(s.curves, s.curves + size_t(s.intervals) * kCurveDim);
    model::subtract_key_line(relative.data(), s.key_poses, s.intervals, kPoseDim, residual_knots);
    curves.add(relative.data(), s.intervals);
  }
  auto from = [](const StatsAccumulator& acc) {  // raw spreads: the constant/floor rule is the model's
    Stats st = acc.finish(0.0);
    return model::ChannelNorm::from_spread(std::move(st.mean), st.std);
  };
  if (stage == 1) return {from(keys), {}};
  return {from(curves), from(keys)};
}

int valid_steps(const Window& w, int stage) { return stage == 1 ? w.beats : w.beats - 1; }

WindowBatch make_batch(const Cache& cache, const FeatureNorm& norm, int stage, const std::vector<Window>& windows,
                 std::span<const int> indices) {
  if (stage != 1 && stage != 2) throw std::runtime_error("stage must be 1 or 2");
  if (indices.empty()) throw std::runtime_error("a batch needs at least one window");
  const int L = cache.window_spec().beats;
  WindowBatch b;
  b.stage = stage;
  b.batch = static_cast<int>(indices.size());
  b.length = stage == 1 ? L : L - 1;
  b.in_dim = stage == 1 ? kFeatureDim : cache.interval_dim();
  b.out_dim = stage == 1 ? 7 : 7 * kCurveParams;
  const int T = b.length, out = kJoints * b.out_dim;
  const Stats& st = stage == 1 ? norm.beat : norm.interval;
  if (st.dim() != b.in_dim) throw std::runtime_error(cache.path() + ": feature statistics do not match the features");
  b.music.assign(size_t(b.batch) * T * b.in_dim, 0.0f);
  b.target.assign(size_t(b.batch) * T * out, 0.0f);
  b.mask.assign(size_t(b.batch) * T, 0.0f);
  if (stage == 1)
    b.start_pose.assign(size_t(b.batch) * kPoseDim, 0.0f);
  else
    b.keyposes.assign(size_t(b.batch) * (T + 1) * kPoseDim, 0.0f);

  for (int i = 0; i < b.batch; ++i) {
    if (indices[i] < 0 || indices[i] >= static_cast<int>(windows.size()))
      throw std::runtime_error("window index out of range");
    const Window& w = windows[indices[i]];
    const SongView s = cache.song(w.song);
    if (w.beats > L) throw std::runtime_error(cache.path() + ": window longer than the cache's window length");
    const int steps = valid_steps(w, stage);
    const float* feat = stage == 1 ? s.beat_features + size_t(w.start) * kFeatureDim
                                   : s.interval_features + size_t(w.start) * b.in_dim;
    const float* tgt = stage == 1 ? s.key_poses + size_t(w.start) * kPoseDim : s.curves + size_t(w.start) * kCurveDim;
    float* music = b.music.data() + size_t(i) * T * b.in_dim;
    std::memcpy(music, feat, sizeof(float) * steps * b.in_dim);
    standardize(music, steps, st);
    std::memcpy(b.target.data() + size_t(i) * T * out, tgt, sizeof(float) * steps * out);
    std::fill_n(b.mask.begin() + size_t(i) * T, steps, 1.0f);
    if (stage == 1) {
      const float* start = w.start > 0 ? s.key_poses + size_t(w.start - 1) * kPoseDim : s.start_pose;
      std::memcpy(b.start_pose.data() + size_t(i) * kPoseDim, start, sizeof(float) * kPoseDim);
    } else {
      std::memcpy(b.keyposes.data() + size_t(i) * (T + 1) * kPoseDim, s.key_poses + size_t(w.start) * kPoseDim,
                  sizeof(float) * w.beats * kPoseDim);
    }
  }
  return b;
}

}  // namespace dancenet::train
