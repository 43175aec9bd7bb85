// Byte-level constants of the cache file shared by its writer and reader (cache.hpp
// documents the layout). Internal to the data module; users read cache.hpp.
#pragma once

#include "dancenet/data/cache.hpp"

#include <cstdint>
#include <cstring>
#include <string>

namespace dancenet::data {

inline constexpr char kCacheMagic[8] = {'D', 'N', 'C', 'A', 'C', 'H', 'E', '\0'};
inline constexpr size_t kCacheAlign = 64;

// The fixed 40-byte start of the file. Little-endian hosts only (checked by the reader).
struct CachePrelude {
  char magic[8];
  uint32_t version;
  uint32_t reserved = 0;
  uint64_t header_bytes = 0;
  uint64_t data_bytes = 0;
  uint64_t data_hash = 0;
  CachePrelude();
};
inline constexpr size_t kCachePrelude = sizeof(CachePrelude);
static_assert(kCachePrelude == 40);

inline CachePrelude::CachePrelude() : version(kCacheVersion) { std::memcpy(magic, kCacheMagic, 8); }

template <class T> const char* dtype_name();
template <> inline const char* dtype_name<float>() { return "f32"; }
template <> inline const char* dtype_name<double>() { return "f64"; }
template <> inline const char* dtype_name<int32_t>() { return "i32"; }

}  // namespace dancenet::data
