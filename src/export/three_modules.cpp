// three_modules: read the three.js package's module files, follow their relative imports, and
// rename those imports to bare specifiers an import map can resolve (a module loaded from a
// data: URL has no base to resolve "./three.core.js" against).
#include "three_modules.hpp"

#include "base64.hpp"

#include "dancenet/core/resources.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>

namespace dancenet::exporter {
namespace {

namespace fs = std::filesystem;

// Where tools/setup installs the npm package (`npm ci` in tools/consumers; cmake --install
// copies the files the page uses to the same path under share/dancenet).
constexpr const char* kThreeDir = "tools/consumers/node_modules/three";

std::string specifier_of(const std::string& path) {
  return path == "build/three.module.js" ? std::string("three") : std::string("three/").append(path);
}

// Every quoted relative path after `from` or `import` in `source`: {offset of the path, path}.
std::vector<std::pair<size_t, std::string>> relative_imports(const std::string& source) {
  std::vector<std::pair<size_t, std::string>> found;
  for (const char* word : {"from", "import"}) {
    const std::string w(word);
    for (size_t at = source.find(w); at != std::string::npos; at = source.find(w, at + 1)) {
      if (at > 0 && (std::isalnum(static_cast<unsigned char>(source[at - 1])) || source[at - 1] == '_')) continue;
      size_t q = at + w.size();
      while (q < source.size() && std::isspace(static_cast<unsigned char>(source[q]))) ++q;
      if (q + 1 >= source.size() || (source[q] != '\'' && source[q] != '"') || source[q + 1] != '.') continue;
      const size_t end = source.find(source[q], q + 1);
      if (end == std::string::npos) continue;
      found.emplace_back(q + 1, source.substr(q + 1, end - q - 1));
    }
  }
  return found;
}

}  // namespace

std::string three_root(const std::string& what) {
  const fs::path package = core::resource_path(std::string(kThreeDir) + "/package.json");
  if (!fs::exists(package))
    throw std::runtime_error("cannot write '" + what + "': three.js is not installed (no " + package.string() +
                             "; tools/setup installs it with npm ci in tools/consumers)");
  return package.parent_path().string();
}

std::vector<ScriptModule> three_modules(const std::vector<std::string>& entries, const std::string& what) {
  const fs::path root = three_root(what);
  std::map<std::string, std::string> done;  // package path → rewritten source
  std::vector<std::string> todo(entries.begin(), entries.end());
  while (!todo.empty()) {
    const std::string path = todo.back();
    todo.pop_back();
    if (done.count(path)) continue;
    std::ifstream in(root / path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot write '" + what + "': three.js module " + (root / path).string() + " is missing");
    std::string source((std::istreambuf_iterator<char>(in)), {});
    auto imports = relative_imports(source);
    std::sort(imports.rbegin(), imports.rend());  // rewrite from the end: earlier offsets stay valid
    for (const auto& [offset, relative] : imports) {
      const std::string target = (fs::path(path).parent_path() / relative).lexically_normal().string();
      source.replace(offset, relative.size(), specifier_of(target));
      todo.push_back(target);
    }
    done[path] = std::move(source);
  }
  std::vector<ScriptModule> modules;
  for (auto& [path, source] : done) modules.push_back({specifier_of(path), std::move(source)});
  return modules;
}

std::string import_map(const std::vector<ScriptModule>& modules) {
  nlohmann::json imports = nlohmann::json::object();
  for (const ScriptModule& m : modules) imports[m.specifier] = "data:text/javascript;base64," + base64(m.source);
  return nlohmann::json{{"imports", imports}}.dump();
}

}  // namespace dancenet::exporter
