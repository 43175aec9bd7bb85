// String helpers shared by every module (see text.hpp).
#include "dancenet/core/text.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace dancenet::core {

std::string to_lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string lower_extension(const std::string& path) {
  return to_lower(std::filesystem::path(path).extension().string());
}

}  // namespace dancenet::core
