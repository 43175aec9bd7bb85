// The training-pair cache: everything `dancenet prepare` extracts from a dataset, in one
// compact, memory-mappable binary file that `dancenet train` and `dancenet eval` read.
//
// File layout (all integers little-endian):
//   offset 0   8 bytes  magic "DNCACHE\0"
//   offset 8   u32      format version (kCacheVersion)
//   offset 12  u32      reserved (0)
//   offset 16  u64      n: length of the JSON header in bytes
//   offset 24  u64      length of the data section in bytes
//   offset 32  u64      FNV-1a 64-bit hash of the data section (detects truncation/corruption)
//   offset 40  n bytes  JSON header, space-padded so that the data section starts on a
//                       64-byte boundary
//   then       the data section: the arrays named in the header, each 64-byte aligned,
//              row-major, little-endian ("f32", "f64" or "i32").
//
// The JSON header holds the dimensions, one object per song (name, source files, split,
// style, fps, duration, tempo, its row ranges in the concatenated arrays), the window
// table's spec, the normalisation statistics' names, and the prepare summary. The arrays
// concatenate all songs (rows of song s start at its `beat_begin` / `interval_begin`):
//   beats              f64 [ΣL]          beat times (s) = key-pose times
//   beat_features      f32 [ΣL, 52]      per-beat features, raw (not standardised)
//   key_poses          f32 [ΣL, 168]     pose vector at each beat time
//   interval_features  f32 [ΣM, S·52]    per-interval features, M = L − 1 per song, raw
//   curves             f32 [ΣM, 1344]    Hermite curve targets, see kCurveLayout
//   start_poses        f32 [songs, 168]  the dance's first frame (stage-1 start pose)
//   true_beats         f64 [ΣK]          ground-truth beats where the dataset has them
//   windows            i32 [W, 3]        (song, first beat, beats) training windows
//   <kind>_mean/_std   f32 [dim]         statistics over the training split, kind ∈
//                                        beat_features, interval_features, key_poses, curves
#pragma once

#include "dancenet/data/windows.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace dancenet::data {

inline constexpr uint32_t kCacheVersion = 1;
inline constexpr int kFeatureDim = 52;          // frame features per beat (audio module)
inline constexpr int kJoints = 24;
inline constexpr int kPoseDim = kJoints * 7;    // 168: per joint [px,py,pz,qx,qy,qz,qw]
inline constexpr int kCurveParams = 8;          // (u2, p2, u3, p3, s1, s2, s3, s4)
inline constexpr int kCurveDim = kPoseDim * kCurveParams;  // 1344 = 24 joints × 56
// Curve numbers of one interval, joint-major as the stage-2 model reads them (56 per
// joint = 7 channels × 8): index = joint·56 + channel·8 + k, channel in pose-vector order
// (px,py,pz,qx,qy,qz,qw), k in (u2, p2, u3, p3, s1, s2, s3, s4) order.
inline constexpr const char* kCurveLayout = "joint*56 + channel*8 + k; k = u2,p2,u3,p3,s1,s2,s3,s4";

enum class Split : int { kTrain = 0, kTest = 1 };

// Mean and standard deviation per dimension (std floored, see compute_stats).
struct Stats {
  std::vector<float> mean, std;
  int dim() const { return static_cast<int>(mean.size()); }
};

// One prepared music–dance pair, as prepare produces it (and a part file stores it).
struct SongData {
  std::string name;            // the pair's stem, unique in the dataset
  std::string music, motion;   // source files, relative to the dataset root
  std::string style;           // dance/music style when the dataset says (synth); "" otherwise
  float fps = 30.0f;           // frame rate of the source motion
  double duration_s = 0.0;     // of the dance
  double tempo_bpm = 0.0;      // the tracker's tempo estimate
  double beat_f_measure = -1;  // tracker vs true beats (±70 ms); −1 when no true beats
  std::vector<double> beats;             // L
  std::vector<double> true_beats;        // K (may be empty)
  std::vector<float> beat_features;      // L × 52
  std::vector<float> key_poses;          // L × 168
  std::vector<float> interval_features;  // (L−1) × S·52
  std::vector<float> curves;             // (L−1) × 1344
  std::vector<float> start_pose;         // 168
  int num_beats() const { return static_cast<int>(beats.size()); }
};

// Everything write_cache puts into one file.
struct CacheContents {
  int subwindows = 4;                 // S: per-interval feature sub-windows
  std::vector<SongData> songs;
  std::vector<Split> splits;          // one per song
  WindowSpec window_spec;
  std::vector<Window> windows;
  Stats beat_stats, interval_stats, pose_stats, curve_stats;  // empty in part files
  nlohmann::json summary = nlohmann::json::object();          // prepare's counts, skips, checks
};

// Checks shapes (throws std::runtime_error naming the problem) and writes atomically.
void write_cache(const std::string& path, const CacheContents& contents);

// A read-only view of one song inside an open cache; pointers stay valid while the Cache lives.
struct SongView {
  const nlohmann::json* info;  // the song's header object
  std::string name, style;
  Split split;
  float fps;
  int beats, intervals;        // L, M = L − 1
  const double* beat_times;           // [L]
  const double* true_beats;           // [K]
  int num_true_beats;
  const float* beat_features;         // [L, 52]
  const float* key_poses;             // [L, 168]
  const float* interval_features;     // [M, S·52]
  const float* curves;                // [M, 1344]
  const float* start_pose;            // [168]
};

// A cache file opened read-only through mmap. Opening checks the magic, version, header,
// every array's bounds and the data hash, so a truncated or corrupt file is reported (one
// std::runtime_error naming the file and the problem) instead of read past its end.
class Cache {
 public:
  static Cache open(const std::string& path);

  const std::string& path() const;
  const nlohmann::json& header() const;
  int subwindows() const;
  int interval_dim() const { return subwindows() * kFeatureDim; }
  int num_songs() const;
  SongView song(int index) const;
  const std::vector<Window>& windows() const;
  WindowSpec window_spec() const;
  // Statistics over the training split; kind ∈ beat_features, interval_features, key_poses, curves.
  Stats stats(const std::string& kind) const;
  const nlohmann::json& summary() const;
  // A copy of one song's arrays (used to assemble part files into the final cache).
  SongData song_data(int index) const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace dancenet::data
