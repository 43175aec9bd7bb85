// Writing output files so that they appear complete or not at all.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace dancenet::exporter {

// Writes each (path, bytes) pair: every file first goes to a temporary file in its own
// folder, and only when all of them are written completely are they renamed into place, in
// the order given (so a .gltf listed after its .bin never points at a missing .bin). On any
// failure the temporary files are removed, existing files keep their old content, and a
// std::runtime_error says which path failed and why ("folder 'x' does not exist",
// "permission denied", "no space left on device", …).
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace dancenet::exporter
