// `dancenet bench KIND`: runs one registered benchmark kind and prints its figures,
// as a table or (with --json) as docs/design.md's object
// {"kind", "config", "cpp_ms", "reference_ms", "ratio", "peak_rss_mb"} plus the kind's figures.
#include "cli/bench.hpp"

#include "cli/command.hpp"
#include "dancenet/train/ranks.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <vector>

namespace dancenet::cli {
namespace {

struct Kind {
  std::string description;
  std::function<BenchResult(const BenchOptions&)> run;
};

std::map<std::string, Kind>& kinds() {
  static std::map<std::string, Kind> k;
  return k;
}

}  // namespace

BenchDir::BenchDir(const std::string& kind)
    : path(std::filesystem::temp_directory_path() / ("dancenet-bench-" + kind + "-" + std::to_string(::getpid()))) {
  std::filesystem::create_directories(path);
}

BenchDir::~BenchDir() {
  std::error_code ec;  // a destructor must not throw; a folder left in /tmp is harmless
  std::filesystem::remove_all(path, ec);
}

std::optional<ChildRun> run_child(const std::vector<std::string>& args) {
  std::vector<char*> argv{const_cast<char*>("dancenet")};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) return std::nullopt;
  if (pid == 0) {
    const int devnull = open("/dev/null", O_WRONLY);
    if (devnull >= 0) dup2(devnull, STDERR_FILENO);
    execv("/proc/self/exe", argv.data());
    _exit(127);
  }
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return ChildRun{ru.ru_maxrss / 1024.0, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
}

namespace {

double peak_rss_mb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss / 1024.0;  // Linux reports kilobytes
}

const Command command{
    "bench", "Time the C++ work (and the reference beside it, when available)", kBench,
    [](CLI::App& sub) -> Runner {
      auto kind = std::make_shared<std::string>();
      auto opts = std::make_shared<BenchOptions>();
      auto json = std::make_shared<bool>(false);
      std::vector<std::string> names;
      for (auto& [name, k] : kinds()) names.push_back(name);
      sub.add_option("kind", *kind, "What to time")->required()->check(CLI::IsMember(names));
      sub.add_option("--config", opts->config, "Model config JSON (kinds that use a model)");
      sub.add_option("--repeats", opts->repeats, "Timed runs; the median is reported")
          ->check(CLI::Range(1, 1000));
      sub.add_flag("--no-reference", [opts](int64_t) { opts->reference = false; },
                   "Skip the reference implementation");
      sub.add_option("--reference", opts->torch_reference,
                     "Folder of the PyTorch reference (torch_dancenet.py, blas_shim/) to time beside "
                     "core, train-step and generate; without it they time the C++ alone")
          ->envname("DANCENET_REFERENCE")
          ->check(CLI::ExistingDirectory);
      sub.add_flag("--json", *json, "Print one JSON object");
      return [=] {
        BenchResult r = kinds().at(*kind).run(*opts);
        nlohmann::json out = {{"kind", *kind},
                              {"config", opts->config.empty() ? nullptr : nlohmann::json(opts->config)},
                              {"cpp_ms", r.cpp_ms},
                              {"reference_ms", nullptr},
                              {"ratio", nullptr},
                              {"peak_rss_mb", peak_rss_mb()}};
        if (r.reference_ms) {
          out["reference_ms"] = *r.reference_ms;
          out["ratio"] = r.cpp_ms / *r.reference_ms;
        }
        for (auto& [k, v] : r.details.items()) out[k] = v;
        if (train::world_ranks().rank() != 0) return 0;  // under mpirun, rank 0 alone reports
        if (*json) {
          std::printf("%s\n", out.dump().c_str());
        } else {
          for (auto& [k, v] : out.items()) std::printf("%-14s %s\n", k.c_str(), v.dump().c_str());
        }
        return 0;
      };
    }};

}  // namespace

BenchKind::BenchKind(std::string name, std::string description,
                     std::function<BenchResult(const BenchOptions&)> run) {
  kinds()[std::move(name)] = {std::move(description), std::move(run)};
}

bool use_torch_reference(const BenchOptions& o, BenchResult& r) {
  if (!o.reference) return false;
  if (!o.torch_reference.empty()) return true;
  r.details["reference"] = "none given: the C++ side alone (--reference DIR times the PyTorch reference beside it)";
  return false;
}

double time_median_ms(int repeats, const std::function<void()>& work) {
  work();  // warm-up: caches, lazy allocations, thread pools
  std::vector<double> ms;
  for (int i = 0; i < repeats; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    work();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
  return ms[ms.size() / 2];
}

}  // namespace dancenet::cli
