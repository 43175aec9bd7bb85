// Training windows and the train/test split.
//
// The paper cuts songs at musical-structure boundaries; we use fixed windows of L beats
// that overlap by L − hop beats, which needs no structure analysis and gives every beat
// several contexts. The last window of a song is aligned to its end so no beat is left
// out; a song shorter than L beats gives one short window (padded and masked in batches).
// Stage 1 trains on a window's L beats (key poses), stage 2 on its L − 1 intervals with
// the key poses at both ends of each.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace dancenet::data {

struct WindowSpec {
  int beats = 32;  // L, the window length in beats
  int hop = 16;    // beats between consecutive window starts (1 ≤ hop ≤ L)
};

struct Window {
  int32_t song = 0;   // index into the cache's songs
  int32_t start = 0;  // first beat
  int32_t beats = 0;  // beats in the window (≤ spec.beats; < it only for short songs)
  bool operator==(const Window&) const = default;
};

// Minimum beats for a song to be usable: two key poses make one interval.
inline constexpr int kMinBeats = 2;

// Windows over one song of `num_beats` beats (none if num_beats < kMinBeats).
// Throws std::runtime_error on a spec with beats < 2 or hop outside [1, beats].
std::vector<Window> song_windows(int32_t song, int num_beats, const WindowSpec& spec);

// Deterministic split by song name: songs are ranked by a hash of their name and the
// first round(test_fraction · n) of that order go to the test split — at least one when
// n ≥ 2 and test_fraction > 0, never all. The same name always ranks the same way, so
// the split does not depend on the order files are found in. Returns true = test.
std::vector<bool> split_by_song(const std::vector<std::string>& names, double test_fraction);

// FNV-1a 64-bit hash (stable across platforms and runs; also the cache's data checksum).
uint64_t fnv1a64(const void* data, size_t size, uint64_t seed = 0xcbf29ce484222325ULL);

}  // namespace dancenet::data
