// Kinds of `dancenet bench`: each benchmark kind lives in its own file and registers
// itself with a file-scope `BenchKind`, as subcommands do with `Command`.
//
// A kind measures the C++ work and, where a reference implementation is available (a
// numpy script of tools/, or the PyTorch reference named with --reference DIR), the same
// work there in the same invocation, so the ratio compares like with like.
#pragma once

#include <nlohmann/json.hpp>

#include "dancenet/motion/motion.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace dancenet::cli {

struct BenchOptions {
  std::string config;      // --config FILE (empty: the kind's default)
  int repeats = 5;         // --repeats: timed runs; the median is reported
  bool reference = true;   // --no-reference skips the reference run
  // --reference DIR (or $DANCENET_REFERENCE): the PyTorch reference's folder, holding
  // torch_dancenet.py and blas_shim/sgemm_dnnl.c. It is not part of this repository; the
  // kinds core, train-step and generate time it beside the C++ only when it is given.
  std::string torch_reference;
};

struct BenchResult {
  double cpp_ms = 0;                     // median wall time of the C++ work
  std::optional<double> reference_ms;    // the reference's time for the same work
  nlohmann::json details = nlohmann::json::object();  // kind-specific figures
};

struct BenchKind {
  BenchKind(std::string name, std::string description,
            std::function<BenchResult(const BenchOptions&)> run);
};

// Whether a kind that compares with the PyTorch reference should run it: true when
// --reference DIR was given and --no-reference was not. Without a DIR it records in
// r.details["reference"] that none was given, so the output says the C++ ran alone.
bool use_torch_reference(const BenchOptions& o, BenchResult& r);

// Median wall time in milliseconds of `repeats` calls of `work` (after one warm-up call).
double time_median_ms(int repeats, const std::function<void()>& work);

// Runs this binary with `args` (e.g. {"beats", FILE, "--out", OUT}) as a fresh process,
// stderr discarded, so its memory is measured alone. Peak RSS in MB and wall seconds;
// nullopt when it could not start or did not exit 0.
struct ChildRun {
  double peak_rss_mb = 0, seconds = 0;
};
std::optional<ChildRun> run_child(const std::vector<std::string>& args);

// A scratch folder of one benchmark run, <temp>/dancenet-bench-<kind>-<pid>, removed with what
// it holds when the run ends (also when it throws).
struct BenchDir {
  explicit BenchDir(const std::string& kind);
  ~BenchDir();
  BenchDir(const BenchDir&) = delete;
  BenchDir& operator=(const BenchDir&) = delete;
  std::filesystem::path path;
};

// A synthetic 3-minute dance on the SMPL skeleton at `fps` for the benchmarks that need one
// (fit, retarget): the root circles and bobs `bounce` m at 2 Hz; every joint swings `swing`
// rad about an axis of its own at 0.5–2.1 Hz, plus `flutter` rad at 4 Hz.
motion::Motion bench_dance(float fps, float swing, float flutter, float bounce);

}  // namespace dancenet::cli
