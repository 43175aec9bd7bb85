// Writing the training-pair cache (layout in cache.hpp).
#include "dancenet/core/atomic_file.hpp"
#include "dancenet/data/cache.hpp"
#include "dancenet/data/cache_format.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace dancenet::data {
namespace {

using nlohmann::json;

// Collects arrays into the data section with their header entries.
class DataSection {
 public:
  template <class T>
  void add(const std::string& name, const std::vector<T>& values, std::vector<int64_t> shape) {
    int64_t n = 1;
    for (auto d : shape) n *= d;
    if (n != static_cast<int64_t>(values.size()))
      throw std::runtime_error("cache array " + name + ": " + std::to_string(values.size()) +
                               " values do not fill its shape");
    const size_t offset = bytes_.size();
    const size_t size = values.size() * sizeof(T);
    bytes_.resize(offset + (size + kCacheAlign - 1) / kCacheAlign * kCacheAlign, '\0');
    if (size) std::memcpy(bytes_.data() + offset, values.data(), size);
    arrays_[name] = {{"dtype", dtype_name<T>()}, {"shape", shape}, {"offset", offset}, {"bytes", size}};
  }
  const std::string& bytes() const { return bytes_; }
  const json& arrays() const { return arrays_; }

 private:
  std::string bytes_;
  json arrays_ = json::object();
};

void check_song(const SongData& s, int interval_dim) {
  const size_t L = s.beats.size(), M = L ? L - 1 : 0;
  auto need = [&](const char* what, size_t have, size_t want) {
    if (have != want)
      throw std::runtime_error("song " + s.name + ": " + what + " has " + std::to_string(have) +
                               " values, expected " + std::to_string(want));
  };
  if (L < static_cast<size_t>(kMinBeats)) throw std::runtime_error("song " + s.name + ": fewer than 2 beats");
  need("beat_features", s.beat_features.size(), L * kFeatureDim);
  need("key_poses", s.key_poses.size(), L * kPoseDim);
  need("interval_features", s.interval_features.size(), M * interval_dim);
  need("curves", s.curves.size(), M * kCurveDim);
  need("start_pose", s.start_pose.size(), kPoseDim);
  for (size_t i = 1; i < L; ++i)
    if (!(s.beats[i] > s.beats[i - 1]))
      throw std::runtime_error("song " + s.name + ": beat times are not increasing");
}

}  // namespace

void write_cache(const std::string& path, const CacheContents& c) {
  if (c.subwindows < 1) throw std::runtime_error(path + ": subwindows must be ≥ 1");
  if (c.splits.size() != c.songs.size())
    throw std::runtime_error(path + ": one split per song is required");
  const int interval_dim = c.subwindows * kFeatureDim;

  json songs = json::array();
  std::vector<double> beats, true_beats;
  std::vector<float> beat_features, key_poses, interval_features, curves, start_poses;
  for (size_t i = 0; i < c.songs.size(); ++i) {
    const SongData& s = c.songs[i];
    check_song(s, interval_dim);
    songs.push_back({{"name", s.name},
                     {"music", s.music},
                     {"motion", s.motion},
                     {"style", s.style},
                     {"split", c.splits[i] == Split::kTest ? "test" : "train"},
                     {"fps", s.fps},
                     {"duration_s", s.duration_s},
                     {"tempo_bpm", s.tempo_bpm},
                     {"beat_f_measure", s.beat_f_measure},
                     {"beats", s.beats.size()},
                     {"beat_begin", beats.size()},
                     {"interval_begin", interval_features.size() / interval_dim},
                     {"true_beats", s.true_beats.size()},
                     {"true_beat_begin", true_beats.size()}});
    beats.insert(beats.end(), s.beats.begin(), s.beats.end());
    true_beats.insert(true_beats.end(), s.true_beats.begin(), s.true_beats.end());
    beat_features.insert(beat_features.end(), s.beat_features.begin(), s.beat_features.end());
    key_poses.insert(key_poses.end(), s.key_poses.begin(), s.key_poses.end());
    interval_features.insert(interval_features.end(), s.interval_features.begin(), s.interval_features.end());
    curves.insert(curves.end(), s.curves.begin(), s.curves.end());
    start_poses.insert(start_poses.end(), s.start_pose.begin(), s.start_pose.end());
  }
  const int64_t L = beats.size(), M = interval_features.size() / interval_dim, S = c.songs.size();

  std::vector<int32_t> windows;
  for (const Window& w : c.windows) {
    if (w.song < 0 || w.song >= S || w.start < 0 || w.beats < kMinBeats ||
        w.start + w.beats > c.songs[w.song].num_beats())
      throw std::runtime_error(path + ": window outside its song");
    windows.insert(windows.end(), {w.song, w.start, w.beats});
  }

  DataSection data;
  data.add("beats", beats, {L});
  data.add("true_beats", true_beats, {static_cast<int64_t>(true_beats.size())});
  data.add("beat_features", beat_features, {L, kFeatureDim});
  data.add("key_poses", key_poses, {L, kPoseDim});
  data.add("interval_features", interval_features, {M, interval_dim});
  data.add("curves", curves, {M, kCurveDim});
  data.add("start_poses", start_poses, {S, kPoseDim});
  data.add("windows", windows, {static_cast<int64_t>(c.windows.size()), 3});
  auto add_stats = [&](const std::string& kind, const Stats& st, int dim) {
    if (st.mean.empty() && st.std.empty()) return;  // part files carry none
    if (st.dim() != dim || static_cast<int>(st.std.size()) != dim)
      throw std::runtime_error(path + ": " + kind + " statistics must have " + std::to_string(dim) + " values");
    for (int i = 0; i < dim; ++i)
      if (!std::isfinite(st.mean[i]) || !std::isfinite(st.std[i]) || !(st.std[i] > 0))
        throw std::runtime_error(path + ": " + kind + " statistics are not finite and positive");
    data.add(kind + "_mean", st.mean, {dim});
    data.add(kind + "_std", st.std, {dim});
  };
  add_stats("beat_features", c.beat_stats, kFeatureDim);
  add_stats("interval_features", c.interval_stats, interval_dim);
  add_stats("key_poses", c.pose_stats, kPoseDim);
  add_stats("curves", c.curve_stats, kCurveDim);

  json header = {{"format", "dancenet-cache"},
                 {"version", kCacheVersion},
                 {"feature_dim", kFeatureDim},
                 {"subwindows", c.subwindows},
                 {"pose_dim", kPoseDim},
                 {"curve_dim", kCurveDim},
                 {"curve_layout", kCurveLayout},
                 {"window", {{"beats", c.window_spec.beats}, {"hop", c.window_spec.hop}}},
                 {"songs", songs},
                 {"arrays", data.arrays()},
                 {"summary", c.summary}};
  std::string text = header.dump();
  const size_t padded = (kCachePrelude + text.size() + kCacheAlign - 1) / kCacheAlign * kCacheAlign;
  text.resize(padded - kCachePrelude, ' ');

  CachePrelude prelude;
  prelude.header_bytes = text.size();
  prelude.data_bytes = data.bytes().size();
  prelude.data_hash = fnv1a64(data.bytes().data(), data.bytes().size());
  core::write_file_atomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(&prelude), sizeof prelude);
    out.write(text.data(), text.size());
    out.write(data.bytes().data(), data.bytes().size());
  });
}

}  // namespace dancenet::data
