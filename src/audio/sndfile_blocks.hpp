// What every libsndfile caller here goes through: opening with the reason of a failure, and
// writing in blocks.
#pragma once

#include <sndfile.h>

#include <algorithm>
#include <cstddef>
#include <mutex>
#include <string>

namespace dancenet::audio {

// libsndfile keeps the error of a failed open in one process-wide slot (sf_strerror(nullptr)),
// so songs read on several threads at once (`prepare`) could get each other's message: the
// open and the reading of that slot happen under one lock. `open` calls sf_open or
// sf_open_virtual; on failure `error` is libsndfile's reason and the result is null.
inline std::mutex sndfile_open_mutex;
template <class Open>
SNDFILE* open_sndfile(Open open, std::string& error) {
  const std::lock_guard<std::mutex> lock(sndfile_open_mutex);
  SNDFILE* file = open();
  if (!file) error = sf_strerror(nullptr);
  return file;
}

// Debian 12's libsndfile 1.2.0 hands one write to libvorbis's analysis buffer whole, and
// libvorbis crashes (SIGSEGV) on a minutes-long one (3 minutes at 22.05 kHz in one
// sf_writef_float call, even of silence), so every writer here writes in blocks.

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
