// One definition per name: two public headers that define a type of the same name in the same
// namespace (as data's and the synthetic generator's `Dance` once did) compile into one
// program and break the one-definition rule silently, undefined behaviour as soon as the
// compiler emits an out-of-line member of both. This reads every public header's namespace
// blocks and top-level type definitions and fails naming both headers of a clash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;

struct Definition {
  std::string file;
  int line;
};

// "namespace::Type" → where it is defined, for the types defined directly in a header's
// namespace block (unindented `struct X {`, `class X {`, `enum class X`, `enum X`).
std::multimap<std::string, Definition> type_definitions(const fs::path& root) {
  static const std::regex open_ns(R"(^namespace\s+([\w:]+)\s*\{)");
  static const std::regex type(R"(^(?:struct|class|enum\s+class|enum|union)\s+(\w+)(?:\s*:\s*[\w:\s,<>]+)?\s*\{)");
  std::multimap<std::string, Definition> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file() || e.path().extension() != ".hpp") continue;
    std::ifstream in(e.path());
    std::string line, ns;
    std::smatch m;
    for (int n = 1; std::getline(in, line); ++n) {
      if (std::regex_search(line, m, open_ns)) ns = m[1];
      else if (!ns.empty() && std::regex_search(line, m, type))
        out.emplace(ns + "::" + m[1].str(), Definition{fs::relative(e.path(), root).string(), n});
    }
  }
  return out;
}

TEST(OneDefinition, NoTwoPublicHeadersDefineTheSameTypeInOneNamespace) {
  const auto defs = type_definitions(fs::path(DANCENET_SOURCE_DIR) / "include");
  ASSERT_GT(defs.size(), 50u) << "the scan found too few types to be reading the headers";
  for (auto it = defs.begin(); it != defs.end();) {
    const auto range = defs.equal_range(it->first);
    if (std::distance(range.first, range.second) > 1) {
      std::string where;
      for (auto d = range.first; d != range.second; ++d) where += " " + d->second.file + ":" + std::to_string(d->second.line);
      ADD_FAILURE() << it->first << " is defined in more than one header:" << where;
    }
    it = range.second;
  }
}

TEST(OneDefinition, TheScanSeesAClash) {
  const fs::path dir = fs::temp_directory_path() / ("dancenet_odr_" + std::to_string(::getpid()));
  fs::create_directories(dir / "a");
  std::ofstream(dir / "a" / "x.hpp") << "namespace dancenet::data {\nstruct Dance {\n};\n}\n";
  std::ofstream(dir / "a" / "y.hpp") << "namespace dancenet::data {\nstruct Dance {\n  int x;\n};\n}\n";
  std::ofstream(dir / "a" / "z.hpp") << "namespace dancenet::synth {\nstruct Dance {\n};\n}\n";
  const auto defs = type_definitions(dir);
  EXPECT_EQ(defs.count("dancenet::data::Dance"), 2u);
  EXPECT_EQ(defs.count("dancenet::synth::Dance"), 1u);
  fs::remove_all(dir);
}

}  // namespace
