// Files that appear complete or not at all, for every writer of the project (checkpoints,
// caches, motions, glTF, PNG, metrics): the bytes go to a hidden temporary file beside the
// target (mode 0644), are flushed to disk, and the temporary is renamed over the target,
// which rename(2) does in one step within a file system. A reader, or a crash, therefore
// never meets a half-written file, and a failed write leaves the old file as it was.
//
// Errors are one std::runtime_error: "cannot write 'PATH': REASON", the reason in words
// ("folder 'x' does not exist", "it is a folder", "Permission denied", "No space left on
// device", or what the writer threw).
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace dancenet::core {

// Calls `write` with a binary stream on the temporary file, then renames it onto `path`.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// The same for a ready buffer of bytes.
void write_file_atomically(const std::string& path, const std::string& bytes);

// Several files that belong together: every temporary is written first; only when all
// succeeded are they renamed into place, in the order given (so a .gltf listed after its
// .bin never points at a missing .bin). On failure no target changes.
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace dancenet::core
