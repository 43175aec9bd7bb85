// libdancenet exports exactly the C API: `nm -D --defined-only` lists dancenet_* symbols only
// (hidden visibility and src/capi/exports.map keep the C++ modules and the libstdc++
// templates they instantiate inside), and every function dancenet.h declares is among them.
#include "common/command.hpp"
#include "common/files.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace dancenet {
namespace {

// The defined dynamic symbols of a shared library (nm's third column).
std::set<std::string> exported(const std::string& library) {
  const test::CommandResult r = test::run_command("nm -D --defined-only '" + library + "'");
  EXPECT_EQ(r.status, 0) << r;
  std::set<std::string> names;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string address, type, name;
    if (fields >> address >> type >> name) names.insert(name);
  }
  return names;
}

// The functions a header declares with DANCENET_API.
std::set<std::string> declared(const std::string& header) {
  const std::string text = test::read_bytes(header);
  const std::regex decl(R"(DANCENET_API[^;(]*\b(dancenet_\w+)\s*\()");
  std::set<std::string> names;
  for (std::sregex_iterator it(text.begin(), text.end(), decl), end; it != end; ++it) names.insert((*it)[1]);
  return names;
}

TEST(CApiSymbols, TheLibraryExportsTheCApiAndNothingElse) {
  const std::set<std::string> names = exported(DANCENET_LIBRARY);
  const std::set<std::string> api = declared(DANCENET_SOURCE_DIR "/include/dancenet/dancenet.h");
  ASSERT_GE(api.size(), 15u) << "the scan found too few declarations to be reading the header";
  for (const std::string& n : names) EXPECT_EQ(n.rfind("dancenet_", 0), 0u) << "exported: " << n;
  for (const std::string& n : api) EXPECT_TRUE(names.count(n)) << "declared but not exported: " << n;
  EXPECT_EQ(names, api);
}

TEST(CApiSymbols, TheLibraryHasItsSoname) {
  const test::CommandResult r = test::run_command("objdump -p '" DANCENET_LIBRARY "'");
  ASSERT_EQ(r.status, 0) << r;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(SONAME\s+libdancenet\.so\.\d+\n)"))) << r.out;
}

}  // namespace
}  // namespace dancenet
