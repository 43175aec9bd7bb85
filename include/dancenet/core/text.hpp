// Small string helpers every module needs the same way: ASCII lower case, and a path's
// extension in lower case (how each reader and writer picks a file format, so "Song.MP3" and
// "song.mp3" are the same kind of file everywhere).
#pragma once

#include <string>

namespace dancenet::core {

// `s` with ASCII letters in lower case (other bytes, UTF-8 included, unchanged).
std::string to_lower(std::string s);

// The extension of `path`'s file name with its dot, in lower case: "a/B.GLB" → ".glb";
// "" when the name has none (a dot in a folder name, or a leading dot, does not count).
std::string lower_extension(const std::string& path);

}  // namespace dancenet::core
