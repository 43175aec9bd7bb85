// `cmake --install` into a temporary prefix, then programs outside the tree built against
// that prefix only: C++ through find_package(DanceNet), C through pkg-config (C99, -Wall
// -Werror). Each writes the dance `dancenet generate` writes for the same song and seed, byte
// for byte, and the installed program and library read the model under their own prefix.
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
       {"bin/dancenet", "include/dancenet/dancenet.h", "share/dancenet/data/default_model.safetensors",
        "share/dancenet/data/smpl_skeleton.json", "share/dancenet/data/mocap/clips.json", "share/dancenet/configs/small.json"})
    EXPECT_TRUE(fs::is_regular_file(in.prefix + "/" + f)) << f;
  for (const char* f : {"libdancenet.so", "libdancenet.so.0", "cmake/DanceNet/DanceNetConfig.cmake",
                               "cmake/DanceNet/DanceNetConfigVersion.cmake", "cmake/DanceNet/DanceNetTargets.cmake",
                               "pkgconfig/dancenet.pc"})
    EXPECT_TRUE(fs::exists(in.lib + "/" + f)) << f;
  EXPECT_EQ(test::read_bytes(in.prefix + "/keep.txt"), "the user's own file\n");
  EXPECT_TRUE(fs::exists(DANCENET_LIBRARY)) << "the install must leave the build tree as it was";
  EXPECT_EQ(fs::file_size(in.model), fs::file_size(DANCENET_SOURCE_DIR "/data/default_model.safetensors"));
  // Nothing of the C++ modules: their symbols are not exported, so their headers would mislead.
  EXPECT_FALSE(fs::exists(in.prefix + "/include/dancenet/core"));
}

TEST(Install, ACppProgramUsingFindPackageWritesTheCommandLinesDance) {
  const Installed in;
  const std::string build = in.dir.file("cpp-build"), out = in.dir.file("cpp.glb");
  test::CommandResult r = test::run_command(q(DANCENET_CMAKE) + " -S " + q(DANCENET_SOURCE_DIR "/tests/capi/consumers/cpp") +
                                            " -B " + q(build) + " -DCMAKE_PREFIX_PATH=" + q(in.prefix) +
                                            " -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS=" + q(DANCENET_CONSUMER_FLAGS) +
                                            " >/dev/null && " + q(DANCENET_CMAKE) +
                                            " --build " + q(build) + " >/dev/null");
  ASSERT_EQ(r.status, 0) << r;
  r = test::run_command("ldd " + q(build + "/dance_cpp"));
  EXPECT_NE(r.out.find(in.lib + "/libdancenet.so.0"), std::string::npos) << "not linked to the installed library:\n" << r.out;
  r = test::run_command(q(build + "/dance_cpp") + " " + q(capi_song()) + " 9 " + q(out));
  ASSERT_EQ(r.status, 0) << r;
  EXPECT_TRUE(test::read_bytes(out) == reference(in.dir, 9, ".glb")) << "the C++ program's dance differs from the CLI's";
}

TEST(Install, ACProgramUsingPkgConfigWritesTheCommandLinesDance) {
  const Installed in;
  const std::string exe = in.dir.file("dance_c"), out = in.dir.file("c.json");
  const std::string flags = "$(PKG_CONFIG_PATH=" + q(in.lib + "/pkgconfig") + " " + q(DANCENET_PKG_CONFIG) +
                            " --cflags --libs dancenet)";
  test::CommandResult r = test::run_command(q(DANCENET_C_COMPILER) + " -std=c99 -Wall -Wextra -Werror -pedantic " DANCENET_CONSUMER_FLAGS " " +
                                            q(DANCENET_SOURCE_DIR "/tests/capi/consumers/c/dance_c.c") + " " + flags +
                                            " -o " + q(exe));
  ASSERT_EQ(r.status, 0) << r;
  r = test::run_command("LD_LIBRARY_PATH=" + q(in.lib) + " " + q(exe) + " " + q(capi_song()) + " 4 " + q(out));
  ASSERT_EQ(r.status, 0) << r;
  EXPECT_TRUE(test::read_bytes(out) == reference(in.dir, 4, ".json")) << "the C program's dance differs from the CLI's";
  // The library reads the default model under its own prefix, not the source tree's.
  test::write_bytes(in.model, "not a model");
  r = test::run_command("LD_LIBRARY_PATH=" + q(in.lib) + " " + q(exe) + " " + q(capi_song()) + " 4 " + q(out));
  EXPECT_EQ(r.status, 1) << r;
  EXPECT_NE(r.err.find(in.model), std::string::npos) << r;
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
  const std::string py = "PYTHONPATH=" + q(in.prefix + "/" DANCENET_PYTHON_DIR) + " " + q(DANCENET_PYTHON) + " -c " +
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
