// `dancenet bench` without the PyTorch reference: the reference lives outside this
// repository, so a clone must time the C++ side alone and say so, and a wrong
// `--reference DIR` must fail clearly instead of being skipped in silence.
#include "common/command.hpp"
#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

namespace {

using dancenet::test::CommandResult;
using dancenet::test::fails_with_one_clear_line;

// Runs the dancenet binary with `args`. DANCENET_REFERENCE is cleared, so that the
// developer's environment cannot supply a reference, unless `reference_env` sets it.
CommandResult run(const std::string& args, const std::string& reference_env = "") {
  const std::string env = reference_env.empty() ? "" : "DANCENET_REFERENCE='" + reference_env + "' ";
  return dancenet::test::run_command("env -u DANCENET_REFERENCE " + env + DANCENET_BINARY + " " + args);
}

TEST(BenchCli, CoreWithoutAReferenceTimesTheCppAloneAndSaysSo) {
  const CommandResult r = run("bench core --json --repeats 1");
  ASSERT_EQ(r.status, 0) << r;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["kind"], "core");
  EXPECT_GT(j["cpp_ms"].get<double>(), 0.0);
  EXPECT_TRUE(j["reference_ms"].is_null()) << r;
  EXPECT_TRUE(j["ratio"].is_null()) << r;
  EXPECT_NE(j.value("reference", "").find("none given"), std::string::npos) << r;
  for (const char* k : {"joint_linear", "linear", "mlp"}) {
    EXPECT_GT(j["kernels"][k]["cpp_ms"].get<double>(), 0.0) << k;
    EXPECT_FALSE(j["kernels"][k].contains("reference_ms")) << k;
  }
}

TEST(BenchCli, AWrongReferenceFolderIsAnErrorNamingIt) {
  const dancenet::test::TempDir empty;
  // A folder that does not exist, given as the option and as the environment variable
  // (CLI11 checks both: its option error, exit status 105, with a line pointing to --help).
  const std::string missing = empty.file("no-such-folder");
  for (const CommandResult& r : {run("bench core --reference '" + missing + "'"), run("bench core --json", missing)}) {
    EXPECT_NE(r.status, 0) << r;
    EXPECT_NE(r.err.find(missing), std::string::npos) << r;
  }
  // A folder without the reference's script: train-step refuses it before timing anything.
  EXPECT_TRUE(fails_with_one_clear_line(run("bench train-step --config " DANCENET_SOURCE_DIR
                                            "/configs/tiny.json --repeats 1 --reference '" + empty.path() + "'"),
                                        empty.path(), "no torch_dancenet.py"));
}

}  // namespace
