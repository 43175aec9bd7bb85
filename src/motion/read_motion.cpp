// Dispatch of read_motion by file extension (and, for JSON, by content).
#include "dancenet/motion/formats.hpp"
#include "dancenet/core/text.hpp"

#include <fstream>
#include <stdexcept>

namespace dancenet::motion {

Motion read_motion(const std::string& path) {
  const std::string ext = core::lower_extension(path);
  if (ext == ".json") {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot open");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // Ours always carries "fps"; PhantomDance never does.
    return text.find("\"fps\"") != std::string::npos ? read_motion_json(path) : read_phantomdance(path);
  }
  if (ext == ".bvh") return read_bvh(path);
  if (ext == ".pkl") return read_aistpp(path);
  throw std::runtime_error(path + ": unknown motion format '" + ext + "' (expected .json, .bvh or .pkl)");
}

}  // namespace dancenet::motion
