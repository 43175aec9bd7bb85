// `dancenet bench` without the PyTorch reference: the reference lives outside this
// repository, so a clone must time the C++ side alone and say so, and a wrong
// `--reference DIR` must fail clearly instead of being skipped in silence.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int status;
  std::string out;  // stdout and stderr together
};

// Runs the dancenet binary with `args`. DANCENET_REFERENCE is cleared, so that the
// developer's environment cannot supply a reference, unless `reference_env` sets it.
CliRun run(const std::string& args, const std::string& reference_env = "") {
  const std::string env = reference_env.empty() ? "" : "DANCENET_REFERENCE='" + reference_env + "' ";
  const std::string cmd = "env -u DANCENET_REFERENCE " + env + DANCENET_BINARY + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(BenchCli, CoreWithoutAReferenceTimesTheCppAloneAndSaysSo) {
  const CliRun r = run("bench core --json --repeats 1");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["kind"], "core");
  EXPECT_GT(j["cpp_ms"].get<double>(), 0.0);
  EXPECT_TRUE(j["reference_ms"].is_null()) << r.out;
  EXPECT_TRUE(j["ratio"].is_null()) << r.out;
  EXPECT_NE(j.value("reference", "").find("none given"), std::string::npos) << r.out;
  for (const char* k : {"joint_linear", "linear", "mlp"}) {
    EXPECT_GT(j["kernels"][k]["cpp_ms"].get<double>(), 0.0) << k;
    EXPECT_FALSE(j["kernels"][k].contains("reference_ms")) << k;
  }
}

TEST(BenchCli, AWrongReferenceFolderIsAnErrorNamingIt) {
  const fs::path empty = fs::temp_directory_path() / ("dancenet_bench_cli_" + std::to_string(::getpid()));
  fs::create_directories(empty);
  // A folder that does not exist, given as the option and as the environment variable.
  const std::string missing = (empty / "no-such-folder").string();
  CliRun r = run("bench core --reference '" + missing + "'");
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.out.find(missing), std::string::npos) << r.out;
  r = run("bench core --json", missing);
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.out.find(missing), std::string::npos) << r.out;
  // A folder without the reference's script: train-step refuses it before timing anything.
  r = run("bench train-step --config " DANCENET_SOURCE_DIR "/configs/tiny.json --repeats 1 --reference '" +
          empty.string() + "'");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("no torch_dancenet.py"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(empty.string()), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << r.out;
  fs::remove_all(empty);
}

}  // namespace
