// The storage allocator: 64-byte aligned blocks, with a cache of freed blocks by size class.
// A training step allocates the same sizes every step; without the cache each large block
// is a fresh mmap whose pages fault in and are zeroed by the kernel, which costs more than
// the math on them (measured: ~60% of a layer-norm forward+backward). Private to src/core.
#pragma once

#include <cstddef>

namespace dancenet::core {

// The capacity actually reserved for `bytes` (its size class).
size_t storage_capacity(size_t bytes);
// A block of storage_capacity(bytes) bytes; throws std::bad_alloc.
void* storage_alloc(size_t bytes);
// Returns a block from storage_alloc(bytes) (same `bytes`) to the cache.
void storage_free(void* p, size_t bytes);

}  // namespace dancenet::core
