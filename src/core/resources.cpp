// resource_path: an installed share/dancenet found from the library's or the program's own
// location (DANCENET_LIB_TO_SHARE, DANCENET_BIN_TO_SHARE: the relative paths CMake computes
// from the install layout), then the source tree.
#include "dancenet/core/resources.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

namespace dancenet::core {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> candidate_roots() {
  std::vector<fs::path> roots;
  if (const char* env = std::getenv("DANCENET_DATA_DIR"); env && *env) roots.emplace_back(env);
  // The object file holding this function: libdancenet.so when it is the shared library;
  // for a program linked statically glibc reports argv[0], which need not be a path, so
  // only an absolute name counts (the program itself is found through /proc/self/exe).
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&resource_path), &info) && info.dli_fname) {
    const fs::path object(info.dli_fname);
    if (object.is_absolute()) roots.push_back(object.parent_path() / DANCENET_LIB_TO_SHARE);
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) roots.push_back(exe.parent_path() / DANCENET_BIN_TO_SHARE);
  roots.emplace_back(DANCENET_SOURCE_DIR);
  return roots;
}

}  // namespace

std::string resource_path(const std::string& relative) {
  std::error_code ec;
  for (const fs::path& root : candidate_roots()) {
    const fs::path p = root / relative;
    if (fs::exists(p, ec)) return p.lexically_normal().string();
  }
  return (fs::path(DANCENET_SOURCE_DIR) / relative).string();
}

}  // namespace dancenet::core
