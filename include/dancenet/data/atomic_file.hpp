// Writing files so that a reader (or a crash) never sees a half-written one: the bytes go
// to a temporary file beside the target, are flushed to disk, and the temporary is renamed
// over the target in one step (rename(2) is atomic within a file system).
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace dancenet::data {

// Calls `write` with a binary stream on `path`'s temporary sibling, then renames it onto
// `path`. If `write` throws or the stream fails, the temporary is removed, `path` is left
// as it was, and a std::runtime_error naming `path` is thrown.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// The same for a ready buffer of bytes.
void write_file_atomically(const std::string& path, const std::string& bytes);

}  // namespace dancenet::data
