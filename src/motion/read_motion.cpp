// Dispatch of read_motion by file extension (and, for JSON, by content).
#include "dancenet/motion/formats.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <stdexcept>

namespace dancenet::motion {

Motion read_motion(const std::string& path) {
  std::string ext = path.substr(path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.'));
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".json") {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot open");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // Ours always carries "fps"; PhantomDance never does.
    return text.find("\"fps\"") != std::string::npos ? read_motion_json(path) : read_phantomdance(path);
  }
  if (ext == ".bvh") return read_bvh(path);
  throw std::runtime_error(path + ": unknown motion format '" + ext + "' (expected .json, .bvh or .pkl)");
}

}  // namespace dancenet::motion
