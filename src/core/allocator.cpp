// Size-class cache of aligned storage blocks (see allocator.hpp). Sanitizer builds bypass
// the cache so use-after-free is still caught.
#include "allocator.hpp"

#include <bit>
#include <cstdlib>
#include <mutex>
#include <new>
#include <unordered_map>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define DANCENET_STORAGE_CACHE 0
#else
#define DANCENET_STORAGE_CACHE 1
#endif

namespace dancenet::core {
namespace {

constexpr size_t kAlign = 64;

#if DANCENET_STORAGE_CACHE
constexpr size_t kMaxCachedBytes = size_t(1) << 30;  // beyond this, freed blocks go back to the OS

struct Cache {
  std::mutex mu;
  std::unordered_map<size_t, std::vector<void*>> free;  // capacity → blocks
  size_t cached = 0;
};

Cache& cache() {
  static Cache* c = new Cache;  // never destroyed: tensors may be freed during static destruction
  return *c;
}
#endif

}  // namespace

size_t storage_capacity(size_t bytes) {
  if (bytes <= 4096) return bytes == 0 ? kAlign : (bytes + kAlign - 1) / kAlign * kAlign;
  // Above 4 KiB: 8 classes per power of two (at most 12.5% slack).
  const size_t top = size_t(1) << (63 - std::countl_zero(static_cast<unsigned long long>(bytes - 1)));
  const size_t step = top / 8;
  return (bytes + step - 1) / step * step;
}

void* storage_alloc(size_t bytes) {
  const size_t cap = storage_capacity(bytes);
#if DANCENET_STORAGE_CACHE
  {
    Cache& c = cache();
    std::lock_guard<std::mutex> lock(c.mu);
    auto it = c.free.find(cap);
    if (it != c.free.end() && !it->second.empty()) {
      void* p = it->second.back();
      it->second.pop_back();
      c.cached -= cap;
      return p;
    }
  }
#endif
  void* p = std::aligned_alloc(kAlign, cap);
  if (!p) throw std::bad_alloc();
  return p;
}

void storage_free(void* p, size_t bytes) {
  if (!p) return;
#if DANCENET_STORAGE_CACHE
  const size_t cap = storage_capacity(bytes);
  Cache& c = cache();
  std::lock_guard<std::mutex> lock(c.mu);
  if (c.cached + cap <= kMaxCachedBytes) {
    c.free[cap].push_back(p);
    c.cached += cap;
    return;
  }
#else
  (void)bytes;
#endif
  std::free(p);
}

}  // namespace dancenet::core
