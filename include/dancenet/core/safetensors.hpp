// safetensors files (https://github.com/huggingface/safetensors format): the checkpoint and
// tensor-exchange format shared with Python tools and the PyTorch reference.
//
// Layout: 8-byte little-endian header length n; n bytes of JSON, space-padded so 8 + n is a
// multiple of 8: {"__metadata__": {string: string}, name: {"dtype": "F32", "shape": [...],
// "data_offsets": [begin, end]}, ...}; then the raw little-endian data, offsets relative to
// its start. This writer stores tensors in sorted-name order, back to back.
//
// The reader loads the whole file into memory and validates everything before building
// tensors: a malformed file gives a std::runtime_error naming the file and the problem,
// never a crash. (Reading instead of memory-mapping: files are small — megabytes — and a
// mapped file truncated by another process would raise SIGBUS mid-read.)
#pragma once

#include "dancenet/core/tensor.hpp"

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

namespace dancenet::core {

struct SafeTensors {
  std::map<std::string, Tensor> tensors;
  std::map<std::string, std::string> metadata;  // e.g. "config" (JSON text), "format"
};

// Headers above this are rejected as corrupt (safetensors' own limit is 100 MB).
inline constexpr uint64_t kMaxSafetensorsHeader = 100u << 20;

SafeTensors read_safetensors(const std::string& path);
// Parses an in-memory file; `name` is used in error messages.
SafeTensors parse_safetensors(const uint8_t* bytes, size_t size, const std::string& name);

// Writes atomically (a temporary file next to `path`, then rename). Only F32 is written.
void write_safetensors(const std::string& path, const std::map<std::string, Tensor>& tensors,
                       const std::map<std::string, std::string>& metadata = {});

}  // namespace dancenet::core
