// libdancenet exports exactly its two APIs (src/capi/exports.map): `nm -D --defined-only`
// lists the functions dancenet.h declares, every one of them, and C++ symbols of namespace
// dancenet (the installed headers' functions and classes) — nothing of libstdc++'s templates
// or of anything else the library holds.
#include "common/command.hpp"
#include "common/files.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace dancenet {
namespace {

// The defined dynamic symbols of a shared library (nm's third column), demangled or not.
std::set<std::string> exported(const std::string& library, bool demangle = false) {
  const test::CommandResult r = test::run_command(std::string("nm -D --defined-only ") + (demangle ? "-C " : "") + "'" + library + "'");
  EXPECT_EQ(r.status, 0) << r;
  std::set<std::string> names;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string address, type, name;
    if (fields >> address >> type && std::getline(fields >> std::ws, name)) names.insert(name);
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

// A mangled name of namespace dancenet: a function or variable (_ZN8dancenet..., const
// members _ZNK...), or a class's type information, its name, vtable or VTT (_ZTI, _ZTS, _ZTV, _ZTT).
bool in_namespace_dancenet(const std::string& mangled) {
  static const std::regex cpp(R"(^_Z(T[ISVT])?N[KVRO]*8dancenet)");
  return std::regex_search(mangled, cpp);
}

TEST(CApiSymbols, TheLibraryExportsTheCApiAndNamespaceDancenetOnly) {
  const std::set<std::string> names = exported(DANCENET_LIBRARY);
  const std::set<std::string> api = declared(DANCENET_SOURCE_DIR "/include/dancenet/dancenet.h");
  ASSERT_GE(api.size(), 15u) << "the scan found too few declarations to be reading the header";
  std::set<std::string> c_names;
  size_t cpp = 0;
  for (const std::string& n : names) {
    if (n.rfind("dancenet_", 0) == 0) c_names.insert(n);
    else if (in_namespace_dancenet(n)) ++cpp;
    else ADD_FAILURE() << "exported, neither the C API nor namespace dancenet: " << n;
  }
  for (const std::string& n : api) EXPECT_TRUE(c_names.count(n)) << "declared but not exported: " << n;
  EXPECT_EQ(c_names, api);
  EXPECT_GT(cpp, 100u) << "the C++ API is not exported";
}

TEST(CApiSymbols, TheCppApiIsExportedAndLibstdcxxIsNot) {
  const std::set<std::string> names = exported(DANCENET_LIBRARY, true);
  for (const char* f : {"dancenet::generate::generate_song_file(dancenet::generate::SongFileOptions const&)",
                        "dancenet::audio::analyze_file(std::__cxx11::basic_string<char, std::char_traits<char>, std::allocator<char> > const&)",
                        "dancenet::motion::read_motion(std::__cxx11::basic_string<char, std::char_traits<char>, std::allocator<char> > const&)"})
    EXPECT_TRUE(names.count(f)) << "not exported: " << f;
  for (const std::string& n : names) EXPECT_NE(n.rfind("std::", 0), 0u) << "a libstdc++ instantiation is exported: " << n;
}

TEST(CApiSymbols, TheLibraryHasItsSoname) {
  const test::CommandResult r = test::run_command("objdump -p '" DANCENET_LIBRARY "'");
  ASSERT_EQ(r.status, 0) << r;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(SONAME\s+libdancenet\.so\.\d+\n)"))) << r.out;
}

}  // namespace
}  // namespace dancenet
