// `cmake --install` into a temporary prefix, then programs outside the tree built against
// that prefix only: C++ through find_package(DanceNet) (the C API and the C++ API), C through
// pkg-config (C99, -Wall -Werror). Each writes the dance `dancenet generate` writes for the
// same song and seed, byte for byte, and the installed program and library read the model
// under their own prefix. StaticInstall does the same with a static libdancenet
// (DANCENET_STATIC), which it configures and builds from this source tree.
#include "capi_song.hpp"
#include "common/command.hpp"
#include "common/files.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace dancenet {
namespace {

namespace fs = std::filesystem;
using test::capi_song;

std::string q(const std::string& s) { return "'" + s + "'"; }

// A prefix with this build installed into it (and a file of its own that must survive).
struct Installed {
  test::TempDir dir;
  std::string prefix = dir.file("prefix");
  std::string lib = prefix + "/" DANCENET_INSTALL_LIBDIR;
  std::string model = prefix + "/share/dancenet/data/default_model.safetensors";
  Installed() {
    fs::create_directories(prefix);
    dir.write("prefix/keep.txt", "the user's own file\n");
    const test::CommandResult r = test::run_command(q(DANCENET_CMAKE) + " --install " + q(DANCENET_BUILD_DIR) +
                                                    " --prefix " + q(prefix) + " >/dev/null");
    EXPECT_EQ(r.status, 0) << r;
  }
};

// `dancenet generate` of the build tree for the test song: the reference bytes.
std::string reference(const test::TempDir& dir, uint64_t seed, const std::string& ext) {
  const std::string out = dir.file("cli-" + std::to_string(seed) + ext);
  const test::CommandResult r =
      test::run_dancenet("generate " + q(capi_song()) + " --seed " + std::to_string(seed) + " --out " + q(out));
  EXPECT_EQ(r.status, 0) << r;
  return test::read_bytes(out);
}

TEST(Install, InstallsTheProgramLibraryHeaderDataAndPackages) {
  const Installed in;
  for (const char* f :
       {"bin/dancenet", "include/dancenet/dancenet.h", "include/dancenet/generate/song_file.hpp",
        "include/dancenet/core/tensor.hpp", "include/dancenet/eval/evaluate.hpp",
        "share/dancenet/data/default_model.safetensors",
        "share/dancenet/data/smpl_skeleton.json", "share/dancenet/data/mocap/clips.json", "share/dancenet/configs/small.json"})
    EXPECT_TRUE(fs::is_regular_file(in.prefix + "/" + f)) << f;
  for (const char* f : {"libdancenet.so", "libdancenet.so.0", "cmake/DanceNet/DanceNetConfig.cmake",
                               "cmake/DanceNet/DanceNetConfigVersion.cmake", "cmake/DanceNet/DanceNetTargets.cmake",
                               "pkgconfig/dancenet.pc"})
    EXPECT_TRUE(fs::exists(in.lib + "/" + f)) << f;
  EXPECT_EQ(test::read_bytes(in.prefix + "/keep.txt"), "the user's own file\n");
  EXPECT_TRUE(fs::exists(DANCENET_LIBRARY)) << "the install must leave the build tree as it was";
  EXPECT_EQ(fs::file_size(in.model), fs::file_size(DANCENET_SOURCE_DIR "/data/default_model.safetensors"));
  // The C++ API is the library's modules; the program's own (synth, train, retarget) are not in it.
  for (const char* m : {"synth", "train", "retarget"}) EXPECT_FALSE(fs::exists(in.prefix + "/include/dancenet/" + m)) << m;
}

// tests/capi/consumers/cpp configured against `prefix` alone and built in `build`: the program's path.
std::string build_cpp_consumer(const std::string& prefix, const std::string& build) {
  const test::CommandResult r = test::run_command(
      q(DANCENET_CMAKE) + " -S " + q(DANCENET_SOURCE_DIR "/tests/capi/consumers/cpp") + " -B " + q(build) +
      " -DCMAKE_PREFIX_PATH=" + q(prefix) + " -DCMAKE_CXX_COMPILER=" + q(DANCENET_CXX_COMPILER) +
      " -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS=" + q(DANCENET_CONSUMER_FLAGS) + " >/dev/null && " +
      q(DANCENET_CMAKE) + " --build " + q(build) + " >/dev/null");
  EXPECT_EQ(r.status, 0) << r;
  return build + "/dance_cpp";
}

// tests/capi/consumers/c/dance_c.c compiled as C99 with -Werror and the flags of the prefix's
// dancenet.pc (`pkg-config --static` for a static library): the program's path.
std::string build_c_consumer(const std::string& lib, const std::string& exe, bool static_library) {
  const std::string flags = "$(PKG_CONFIG_PATH=" + q(lib + "/pkgconfig") + " " + q(DANCENET_PKG_CONFIG) +
                            (static_library ? " --static" : "") + " --cflags --libs dancenet)";
  const test::CommandResult r = test::run_command(q(DANCENET_C_COMPILER) + " -std=c99 -Wall -Wextra -Werror -pedantic " DANCENET_CONSUMER_FLAGS " " +
                                                  q(DANCENET_SOURCE_DIR "/tests/capi/consumers/c/dance_c.c") + " " + flags +
                                                  " -o " + q(exe));
  EXPECT_EQ(r.status, 0) << r;
  return exe;
}

// Runs the C++ consumer (`env` before it) and checks both its dances, the C API's .glb and the
// C++ API's .json, against the command line's.
void expect_cpp_consumer_dances(const std::string& env, const std::string& exe, const test::TempDir& dir) {
  const std::string out = dir.file("cpp.glb"), cpp_out = dir.file("cpp-api.json");
  const test::CommandResult r = test::run_command(env + q(exe) + " " + q(capi_song()) + " 9 " + q(out) + " " + q(cpp_out));
  ASSERT_EQ(r.status, 0) << r;
  EXPECT_TRUE(test::read_bytes(out) == reference(dir, 9, ".glb")) << "the C API's dance differs from the CLI's";
  EXPECT_TRUE(test::read_bytes(cpp_out) == reference(dir, 9, ".json")) << "the C++ API's dance differs from the CLI's";
}

TEST(Install, ACppProgramUsingFindPackageWritesTheCommandLinesDance) {
  const Installed in;
  const std::string exe = build_cpp_consumer(in.prefix, in.dir.file("cpp-build"));
  const test::CommandResult r = test::run_command("ldd " + q(exe));
  EXPECT_NE(r.out.find(in.lib + "/libdancenet.so.0"), std::string::npos) << "not linked to the installed library:\n" << r.out;
  expect_cpp_consumer_dances("", exe, in.dir);
}

TEST(Install, ACProgramUsingPkgConfigWritesTheCommandLinesDance) {
  const Installed in;
  const std::string exe = build_c_consumer(in.lib, in.dir.file("dance_c"), false), out = in.dir.file("c.json");
  test::CommandResult r = test::run_command("LD_LIBRARY_PATH=" + q(in.lib) + " " + q(exe) + " " + q(capi_song()) + " 4 " + q(out));
  ASSERT_EQ(r.status, 0) << r;
  EXPECT_TRUE(test::read_bytes(out) == reference(in.dir, 4, ".json")) << "the C program's dance differs from the CLI's";
  // The library reads the default model under its own prefix, not the source tree's.
  test::write_bytes(in.model, "not a model");
  r = test::run_command("LD_LIBRARY_PATH=" + q(in.lib) + " " + q(exe) + " " + q(capi_song()) + " 4 " + q(out));
  EXPECT_EQ(r.status, 1) << r;
  EXPECT_NE(r.err.find(in.model), std::string::npos) << r;
}

// A static libdancenet: this source tree configured with DANCENET_STATIC=ON apart, its library
// alone built (the modules it holds, not the program or the tests) and installed without the
// program (`--component library`). Built once for the suite: it takes minutes.
class StaticInstall : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    const std::string build = dir_->file("static-build");
    const test::CommandResult r = test::run_command(
        q(DANCENET_CMAKE) + " -S " + q(DANCENET_SOURCE_DIR) + " -B " + q(build) + " " DANCENET_STATIC_CONFIGURE
        " -DDANCENET_STATIC=ON -DDANCENET_TESTS=OFF -DDANCENET_BENCH=OFF -DDANCENET_PYTHON=OFF >/dev/null && " +
        q(DANCENET_CMAKE) + " --build " + q(build) + " --target dancenet_capi --parallel \"$(nproc)\" >/dev/null && " +
        q(DANCENET_CMAKE) + " --install " + q(build) + " --prefix " + q(prefix()) + " --component library >/dev/null");
    ASSERT_EQ(r.status, 0) << r;
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string prefix() { return dir_->file("prefix"); }
  static std::string lib() { return prefix() + "/" DANCENET_INSTALL_LIBDIR; }
  // A static library is part of the program that links it, so it cannot find its prefix from
  // its own file: its users name share/dancenet (docs/capi.md).
  static std::string data_env() { return "DANCENET_DATA_DIR=" + q(prefix() + "/share/dancenet") + " "; }
  static test::TempDir* dir_;
};
test::TempDir* StaticInstall::dir_ = nullptr;

TEST_F(StaticInstall, InstallsTheArchiveHeadersDataAndPackagesButNoSharedLibraryOrProgram) {
  for (const char* f : {"/libdancenet.a", "/cmake/DanceNet/DanceNetConfig.cmake", "/pkgconfig/dancenet.pc"})
    EXPECT_TRUE(fs::is_regular_file(lib() + f)) << f;
  EXPECT_TRUE(fs::is_regular_file(prefix() + "/include/dancenet/generate/song_file.hpp"));
  EXPECT_TRUE(fs::is_regular_file(prefix() + "/share/dancenet/data/default_model.safetensors"));
  EXPECT_FALSE(fs::exists(lib() + "/libdancenet.so"));
  EXPECT_FALSE(fs::exists(prefix() + "/bin/dancenet")) << "--component library installed the program";
  // One archive holding the modules: the C API's functions and the C++ modules' code.
  const test::CommandResult r = test::run_command("nm -C --defined-only " + q(lib() + "/libdancenet.a"));
  for (const char* s : {" T dancenet_generate_file", " T dancenet::generate::generate_song_file(",
                        " T dancenet::audio::analyze_file(", " T dancenet::core::resource_path("})
    EXPECT_NE(r.out.find(s), std::string::npos) << "not in libdancenet.a:" << s;
}

TEST_F(StaticInstall, ACppProgramUsingFindPackageLinksItAndWritesTheCommandLinesDance) {
  const test::TempDir dir;
  const std::string exe = build_cpp_consumer(prefix(), dir.file("cpp-build"));
  const test::CommandResult r = test::run_command("ldd " + q(exe));
  EXPECT_EQ(r.out.find("libdancenet"), std::string::npos) << "linked to a shared libdancenet:\n" << r.out;
  expect_cpp_consumer_dances(data_env(), exe, dir);
}

TEST_F(StaticInstall, ACProgramUsingPkgConfigStaticLinksItAndWritesTheCommandLinesDance) {
  const test::TempDir dir;
  const std::string exe = build_c_consumer(lib(), dir.file("dance_c"), true), out = dir.file("c.json");
  test::CommandResult r = test::run_command("ldd " + q(exe));
  EXPECT_EQ(r.out.find("libdancenet"), std::string::npos) << "linked to a shared libdancenet:\n" << r.out;
  r = test::run_command(data_env() + q(exe) + " " + q(capi_song()) + " 4 " + q(out));
  ASSERT_EQ(r.status, 0) << r;
  EXPECT_TRUE(test::read_bytes(out) == reference(dir, 4, ".json")) << "the C program's dance differs from the CLI's";
}

TEST(Install, TheInstalledProgramReadsItsOwnPrefix) {
  const Installed in;
  const std::string out = in.dir.file("installed.json");
  test::CommandResult r =
      test::run_command(q(in.prefix + "/bin/dancenet") + " generate " + q(capi_song()) + " --seed 6 --out " + q(out));
  ASSERT_EQ(r.status, 0) << r;
  EXPECT_TRUE(test::read_bytes(out) == reference(in.dir, 6, ".json"));
  test::write_bytes(in.model, "not a model");
  r = test::run_command(q(in.prefix + "/bin/dancenet") + " generate " + q(capi_song()) + " --out " + q(out));
  EXPECT_NE(r.status, 0) << r;
  EXPECT_NE(r.err.find(in.model), std::string::npos) << "the installed program did not read its prefix's model:\n" << r;
}

#ifdef DANCENET_PYTHON
TEST(Install, TheInstalledPythonModuleUsesItsPrefix) {
  const Installed in;
  const std::string out = in.dir.file("py.json");
  const std::string py = "PYTHONPATH=" + q(in.prefix + "/" DANCENET_PYTHON_DIR) + " " DANCENET_PYTHON " -c " +
                         q("import sys, dancenet; dancenet.export(dancenet.generate(sys.argv[1], seed=8), sys.argv[2]); "
                           "print(dancenet.__file__)") + " " + q(capi_song()) + " " + q(out);
  test::CommandResult r = test::run_command(py);
  ASSERT_EQ(r.status, 0) << r;
  EXPECT_EQ(r.out.rfind(in.prefix, 0), 0u) << "imported another module: " << r.out;
  EXPECT_TRUE(test::read_bytes(out) == reference(in.dir, 8, ".json"));
  test::write_bytes(in.model, "not a model");
  r = test::run_command(py);
  EXPECT_NE(r.status, 0) << r;
  EXPECT_NE(r.err.find("OSError: " + in.model), std::string::npos) << r;
}
#endif

}  // namespace
}  // namespace dancenet
