// CMakeLists.txt's DANCENET_MODULE_DEPS_<m> say exactly what the module's #include lines use:
// PUBLIC the modules its public headers (include/dancenet/<m>/) include, PRIVATE those only
// its sources (src/<m>/) include, each above it in DANCENET_MODULES. A module that includes
// an undeclared one builds only by luck of link order; one that declares an unused one
// hides the real layering. src/cli is the binary, not a module.
#include "common/files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace dancenet {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot(DANCENET_SOURCE_DIR);

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  return {std::istream_iterator<std::string>(in), std::istream_iterator<std::string>()};
}

struct Declared {
  std::vector<std::string> modules;  // DANCENET_MODULES, in order
  std::map<std::string, std::map<std::string, std::string>> deps;  // module → dep → PUBLIC/PRIVATE
};

Declared parse_cmake(const std::string& text) {
  Declared d;
  const std::regex modules(R"(set\(DANCENET_MODULES\s+([^)]*)\))");
  std::smatch m;
  if (std::regex_search(text, m, modules)) d.modules = words(m[1]);
  const std::regex deps(R"(set\(DANCENET_MODULE_DEPS_(\w+)\s+([^)]*)\))");
  for (std::sregex_iterator it(text.begin(), text.end(), deps), end; it != end; ++it) {
    std::string scope = "PUBLIC";  // CMake's default for a keyword-less list
    auto& of = d.deps[(*it)[1]];
    for (const std::string& w : words((*it)[2])) {
      if (w == "PUBLIC" || w == "PRIVATE") scope = w;
      else of[w] = scope;
    }
  }
  return d;
}

// The project modules `dir`'s files include (other than `self`) → one file and the include that shows it.
std::map<std::string, std::string> included_modules(const fs::path& dir, const std::string& self) {
  std::map<std::string, std::string> found;
  if (!fs::is_directory(dir)) return found;
  const std::regex include(R"(^\s*#\s*include\s*["<]dancenet/(\w+)/([^">]+)[">])");
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::istringstream in(test::read_bytes(e.path().string()));
    for (std::string line; std::getline(in, line);) {
      std::smatch m;
      if (std::regex_search(line, m, include) && m[1] != self)
        found.emplace(m[1].str(), fs::relative(e.path(), kRoot).string() + " includes dancenet/" + m[1].str() + "/" + m[2].str());
    }
  }
  return found;
}

// Every mismatch between what `d` declares and what the tree under kRoot includes.
std::vector<std::string> mismatches(const Declared& d) {
  std::vector<std::string> out;
  for (size_t i = 0; i < d.modules.size(); ++i) {
    const std::string& mod = d.modules[i];
    const auto headers = included_modules(kRoot / "include" / "dancenet" / mod, mod);
    auto all = included_modules(kRoot / "src" / mod, mod);
    for (const auto& [dep, where] : headers) all[dep] = where;  // a header's include decides the scope
    const auto it = d.deps.find(mod);
    const std::map<std::string, std::string> none;
    const auto& declared = it == d.deps.end() ? none : it->second;
    for (const auto& [dep, where] : all) {
      const std::string want = headers.count(dep) ? "PUBLIC" : "PRIVATE";
      const auto dl = declared.find(dep);
      if (dl == declared.end())
        out.push_back("module " + mod + ": " + where + " but DANCENET_MODULE_DEPS_" + mod + " lacks " + dep);
      else if (dl->second != want)
        out.push_back("module " + mod + ": " + dep + " must be " + want + ", not " + dl->second + " (" + where + ")");
      const auto pos = std::find(d.modules.begin(), d.modules.end(), dep);
      if (pos == d.modules.end() || size_t(pos - d.modules.begin()) >= i)
        out.push_back("module " + mod + ": " + where + ", which is not a module above it in DANCENET_MODULES");
    }
    for (const auto& [dep, scope] : declared)
      if (!all.count(dep)) out.push_back("module " + mod + ": declares " + dep + " but never includes dancenet/" + dep + "/");
  }
  for (const auto& [mod, deps] : d.deps)
    if (std::find(d.modules.begin(), d.modules.end(), mod) == d.modules.end())
      out.push_back("DANCENET_MODULE_DEPS_" + mod + ": " + mod + " is not in DANCENET_MODULES");
  return out;
}

TEST(ModuleDeps, CmakeDeclaresExactlyWhatEachModuleIncludes) {
  const Declared d = parse_cmake(test::read_bytes((kRoot / "CMakeLists.txt").string()));
  ASSERT_GE(d.modules.size(), 10u) << "DANCENET_MODULES not found in CMakeLists.txt";
  ASSERT_EQ(d.modules.front(), "core");
  for (const std::string& problem : mismatches(d)) ADD_FAILURE() << problem;
}

// The checker itself: an over-declared, an undeclared and a mis-scoped dependency are each
// named, against the real tree with edited declarations.
TEST(ModuleDeps, CheckerNamesEachKindOfMismatch) {
  Declared d = parse_cmake(test::read_bytes((kRoot / "CMakeLists.txt").string()));
  ASSERT_EQ(d.deps["data"].at("audio"), "PRIVATE");
  d.deps["model"]["motion"] = "PUBLIC";  // model never includes motion
  d.deps["data"].erase("audio");         // data's sources read audio
  d.deps["export"]["motion"] = "PRIVATE";  // export's headers include motion
  const auto found = mismatches(d);
  auto has = [&](const std::string& a, const std::string& b) {
    return std::any_of(found.begin(), found.end(), [&](const std::string& s) {
      return s.find(a) != std::string::npos && s.find(b) != std::string::npos;
    });
  };
  EXPECT_TRUE(has("module model: declares motion", "never includes")) << ::testing::PrintToString(found);
  EXPECT_TRUE(has("module data: src/data/", "lacks audio")) << ::testing::PrintToString(found);
  EXPECT_TRUE(has("module export: motion must be PUBLIC", "include/dancenet/export/")) << ::testing::PrintToString(found);
  EXPECT_EQ(found.size(), 3u) << ::testing::PrintToString(found);
}

}  // namespace
}  // namespace dancenet
