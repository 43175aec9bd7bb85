// Window cutting and the by-song split (see windows.hpp).
#include "dancenet/data/windows.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace dancenet::data {

uint64_t fnv1a64(const void* data, size_t size, uint64_t seed) {
  const auto* p = static_cast<const unsigned char*>(data);
  uint64_t h = seed;
  for (size_t i = 0; i < size; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::vector<Window> song_windows(int32_t song, int num_beats, const WindowSpec& spec) {
  if (spec.beats < kMinBeats)
    throw std::runtime_error("window length must be at least 2 beats, got " + std::to_string(spec.beats));
  if (spec.hop < 1 || spec.hop > spec.beats)
    throw std::runtime_error("window hop must be in [1, " + std::to_string(spec.beats) + "], got " +
                             std::to_string(spec.hop));
  std::vector<Window> out;
  if (num_beats < kMinBeats) return out;
  if (num_beats <= spec.beats) {
    out.push_back({song, 0, num_beats});
    return out;
  }
  int start = 0;
  for (; start + spec.beats < num_beats; start += spec.hop) out.push_back({song, start, spec.beats});
  // The tail: one window flush with the end, unless the last one already ends there.
  if (out.back().start + spec.beats < num_beats) out.push_back({song, num_beats - spec.beats, spec.beats});
  return out;
}

std::vector<bool> split_by_song(const std::vector<std::string>& names, double test_fraction) {
  if (!(test_fraction >= 0.0 && test_fraction < 1.0))
    throw std::runtime_error("test fraction must be in [0, 1), got " + std::to_string(test_fraction));
  const size_t n = names.size();
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto key = [&](size_t i) { return fnv1a64(names[i].data(), names[i].size()); };
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const uint64_t ka = key(a), kb = key(b);
    return ka != kb ? ka < kb : names[a] < names[b];
  });
  size_t tests = static_cast<size_t>(std::lround(test_fraction * n));
  if (test_fraction > 0 && n >= 2) tests = std::max<size_t>(tests, 1);
  if (tests >= n) tests = n ? n - 1 : 0;  // training needs at least one song
  std::vector<bool> test(n, false);
  for (size_t i = 0; i < tests; ++i) test[order[i]] = true;
  return test;
}

}  // namespace dancenet::data
