// Writing samples to libsndfile in blocks. Debian 12's libsndfile 1.2.0 hands one write to
// libvorbis's analysis buffer whole, and libvorbis crashes (SIGSEGV) on a minutes-long one
// (3 minutes at 22.05 kHz in one sf_writef_float call, even of silence), so every writer
// here goes through this.
#pragma once

#include <sndfile.h>

#include <algorithm>
#include <cstddef>

namespace dancenet::audio {

// Writes `frames` mono samples from `samples`; false when libsndfile wrote fewer.
inline bool write_in_blocks(SNDFILE* file, const float* samples, size_t frames) {
  constexpr size_t kBlock = size_t(1) << 14;
  for (size_t at = 0; at < frames; at += kBlock) {
    const sf_count_t n = sf_count_t(std::min(kBlock, frames - at));
    if (sf_writef_float(file, samples + at, n) != n) return false;
  }
  return true;
}

}  // namespace dancenet::audio
