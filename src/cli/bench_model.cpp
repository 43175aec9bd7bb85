// Bench kinds `train-step` and `generate`: the C++ model, and with --reference DIR the
// PyTorch reference (DIR/torch_dancenet.py bench) in the same invocation.
//
// train-step: one stage-1 training iteration (G forward, D step, G step through D, Adam),
//   batch 8 × 64 beats, median of --repeats after one warm-up. Under `mpirun -np N` each
//   rank steps on its slice of the same 8 rows and the gradients are summed over the ranks
//   (train/ranks.hpp), so windows_per_s compares rank counts at the same global batch.
// generate:   360-step cached generation, batch 1, stage 1 then stage 2 (encoder + cross
//   k/v + 360 decoder steps each); the time is the sum of both stages.
// Both sides run on one thread. The reference runs at its strongest here (its README):
// torch with the oneDNN sgemm shim (LD_PRELOAD, built with gcc into a temporary folder)
// and 1 thread; without gcc or libdnnl it runs stock torch and says so.
#include "cli/bench.hpp"

#include "dancenet/core/optim.hpp"
#include "dancenet/core/resources.hpp"
#include "dancenet/core/rng.hpp"
#include "dancenet/core/threads.hpp"
#include "dancenet/model/generate.hpp"
#include "dancenet/core/ops.hpp"
#include "dancenet/model/stage_model.hpp"
#include "dancenet/train/ranks.hpp"
#include "dancenet/train/step.hpp"

#include <unistd.h>

#include <time.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

namespace dancenet::cli {
namespace {

namespace fs = std::filesystem;
using core::Tensor;

constexpr int kBatch = 8, kLen = 64, kGenLen = 360;

// Wall and CPU time of `work`, after one warm-up call: median and minimum over `repeats`.
// The machine may be shared: the minimum and the CPU time (this process only, one thread)
// are less disturbed by other processes than the median wall time.
struct Timing {
  double median_ms = 0, min_ms = 0, cpu_median_ms = 0;
};

Timing time_runs(int repeats, const std::function<void()>& work) {
  auto cpu_ms = [] {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
  };
  work();
  std::vector<double> wall, cpu;
  for (int i = 0; i < repeats; ++i) {
    const double c0 = cpu_ms();
    const auto t0 = std::chrono::steady_clock::now();
    work();
    wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    cpu.push_back(cpu_ms() - c0);
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  return {median(wall), *std::min_element(wall.begin(), wall.end()), median(cpu)};
}

std::string config_path(const BenchOptions& o) {
  return o.config.empty() ? core::resource_path("configs/small.json") : o.config;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Output of a shell command (stderr discarded), or nullopt when it fails.
std::optional<std::string> run_capture(const std::string& cmd) {
  FILE* p = popen((cmd + " 2>/dev/null").c_str(), "r");
  if (!p) return std::nullopt;
  std::string out;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  return pclose(p) == 0 ? std::optional<std::string>(out) : std::nullopt;
}

// The reference's command parts; owns the temporary folder with the shim. Moving hands the
// folder over: a copy's destructor deleted the shim before the reference started, and
// LD_PRELOAD of a missing file silently gives stock torch (≈ 10× slower here).
struct Reference {
  std::string python = "/usr/bin/python3";
  std::string script, preload, variant;
  fs::path tmp;
  Reference() = default;
  Reference(const Reference&) = delete;
  Reference& operator=(const Reference&) = delete;
  Reference(Reference&& o) noexcept
      : python(std::move(o.python)), script(std::move(o.script)), preload(std::move(o.preload)),
        variant(std::move(o.variant)), tmp(std::move(o.tmp)) {
    o.tmp.clear();
  }
  ~Reference() {
    std::error_code ec;
    if (!tmp.empty()) fs::remove_all(tmp, ec);
  }
};

// The reference's script in folder `dir`; throws when it is missing (a wrong --reference).
std::string reference_script(const std::string& dir) {
  const std::string script = (fs::path(dir) / "torch_dancenet.py").string();
  if (!fs::exists(script)) throw std::runtime_error("--reference " + dir + ": no torch_dancenet.py in that folder");
  return script;
}

// use_torch_reference, and when it says yes the script is checked at once, so that a wrong
// --reference fails before the C++ timing rather than after it.
bool model_reference_wanted(const BenchOptions& o, BenchResult& r) {
  if (!use_torch_reference(o, r)) return false;
  reference_script(o.torch_reference);
  return true;
}

// The reference in folder `dir` at its strongest, or nullopt when torch is not available.
std::optional<Reference> find_reference(const std::string& dir) {
  Reference r;
  r.script = reference_script(dir);
  if (!fs::exists(r.python) || !run_capture(r.python + " -c 'import torch'")) return std::nullopt;
  r.variant = "stock torch, 1 thread";
  char tmpl[] = "/tmp/dancenet-bench-XXXXXX";
  if (mkdtemp(tmpl)) {
    r.tmp = tmpl;
    const std::string so = (r.tmp / "libsgemm_dnnl.so").string();
    const std::string cc = "gcc -O2 -shared -fPIC -o " + shell_quote(so) + " " +
                           shell_quote((fs::path(dir) / "blas_shim" / "sgemm_dnnl.c").string()) + " -l:libdnnl.so.2";
    if (run_capture(cc) && fs::exists(so)) {
      r.preload = so;
      r.variant = "torch + oneDNN sgemm shim, 1 thread";
    }
  }
  return r;
}

std::optional<nlohmann::json> run_reference(const Reference& r, const std::string& cfg, int stage, const std::string& args) {
  std::string cmd = (r.preload.empty() ? "" : "LD_PRELOAD=" + shell_quote(r.preload) + " ") + r.python + " " +
                    shell_quote(r.script) + " bench --config " + shell_quote(cfg) + " --stage " + std::to_string(stage) +
                    " --threads 1 --batch " + std::to_string(kBatch) + " --len " + std::to_string(kLen) + " " + args;
  auto out = run_capture(cmd);
  if (!out) return std::nullopt;
  try {
    return nlohmann::json::parse(*out);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// A random, well-formed batch like the reference's make_batch.
train::Batch random_batch(const model::ModelConfig& cfg, int stage, int B, int L, core::Rng& rng) {
  const model::StageDims& sd = cfg.dims(stage);
  const int J = cfg.joints;
  train::Batch b;  // full lengths, no noise codes
  b.music = rng.normal({B, L, sd.in_dim});
  b.target = rng.normal({B, L, J, sd.out}, 0.0f, 0.5f);
  b.dec_in = Tensor::zeros({B, L, J, sd.dec_in});
  const Tensor extra = stage == 1 ? rng.normal({B, J, sd.out}, 0.0f, 0.5f) : rng.normal({B, L + 1, J, 7}, 0.0f, 0.5f);
  for (int n = 0; n < B; ++n)
    for (int t = 0; t < L; ++t)
      for (int j = 0; j < J; ++j) {
        float* dst = b.dec_in.data() + ((int64_t(n) * L + t) * J + j) * sd.dec_in;
        const float* prev = stage == 1 && t == 0 ? extra.data() + (int64_t(n) * J + j) * sd.out
                                                 : b.target.data() + ((int64_t(n) * L + t - 1) * J + j) * sd.out;
        if (t > 0 || stage == 1) std::copy_n(prev, sd.out, dst);
        if (stage == 2)
          for (int e = 0; e < 2; ++e)
            std::copy_n(extra.data() + ((int64_t(n) * (L + 1) + t + e) * J + j) * 7, 7, dst + sd.out + 7 * e);
      }
  return b;
}

// Rows [rows.first, rows.first + rows.count) of a batch with full lengths and no noise codes.
train::Batch rows_of(const train::Batch& b, const train::RowSlice& rows) {
  std::vector<int64_t> mine(rows.count);
  for (int i = 0; i < rows.count; ++i) mine[i] = rows.first + i;
  train::Batch s;
  s.music = core::index_select(b.music, 0, mine);
  s.target = core::index_select(b.target, 0, mine);
  s.dec_in = core::index_select(b.dec_in, 0, mine);
  return s;
}

BenchResult bench_train_step(const BenchOptions& o) {
  BenchResult r;
  train::Ranks& ranks = train::world_ranks();
  const bool with_reference = ranks.size() == 1 && model_reference_wanted(o, r);
  core::set_num_threads(1);
  const std::string path = config_path(o);
  const auto cfg = model::ModelConfig::load(path);
  model::StageModel m(cfg, 1, 0);
  core::Adam opt_g(m.generator_params, train::adam_options(cfg)), opt_d(m.discriminator_params, train::adam_options(cfg));
  core::Rng rng(1);
  const train::Batch whole = random_batch(cfg, 1, kBatch, kLen, rng);
  const train::RowSlice rows = train::row_slice(kBatch, ranks.rank(), ranks.size());
  train::StepOptions so;
  if (ranks.size() > 1) {
    so.rows = rows;
    so.ranks = &ranks;
    so.row_share = so.step_share = double(rows.count) / kBatch;
  }
  const train::Batch batch = ranks.size() > 1 ? rows_of(whole, rows) : whole;
  const Timing t = time_runs(o.repeats, [&] { train::train_step(m, opt_g, opt_d, batch, so); });
  r.cpp_ms = t.median_ms;
  r.details["ranks"] = ranks.size();
  // Whether the ranks shared memory (all on one machine) or exchanged messages.
  r.details["shared_memory"] = !ranks.shared_blocks(m.generator_params.packed_grads().data()).empty();
  r.details["windows_per_s"] = kBatch * 1000.0 / t.median_ms;
  // What each step's collectives carry across machines (train/sharded_update.hpp): every
  // packed gradient of both networks, reduce-scattered, and every packed value,
  // all-gathered, in float (together what an allreduce of the gradients would move), plus
  // the four losses, two norms and a flag per parameter in double.
  auto step_bytes = [](const model::StageModel& s) {
    const core::ParameterStore &g = s.generator_params, &d = s.discriminator_params;
    return 4 * (g.packed_size() + d.packed_size()) + 8 * int64_t(6 + g.size() + d.size());
  };
  r.details["reduced_bytes_per_step"] = step_bytes(m);
  const model::StageModel m2(cfg, 2, 0);  // stage 2's networks differ in size (docs/train.md's cost model)
  r.details["stage2_reduced_bytes_per_step"] = step_bytes(m2);
  r.details["cpp_min_ms"] = t.min_ms;
  r.details["cpp_cpu_ms"] = t.cpu_median_ms;
  r.details["stage"] = 1;
  r.details["batch"] = kBatch;
  r.details["len"] = kLen;
  r.details["threads"] = 1;
  r.details["generator_params"] = m.generator_params.numel();
  r.details["discriminator_params"] = m.discriminator_params.numel();
  if (!with_reference) return r;
  if (auto ref = find_reference(o.torch_reference)) {
    r.details["reference_variant"] = ref->variant;
    const std::string args = "--steps " + std::to_string(o.repeats) + " --warmup 1 --gen-len 4 --gen-reps 1";
    if (auto j = run_reference(*ref, path, 1, args)) {
      r.reference_ms = (*j)["train_iter_ms"]["median"].get<double>();
      const double ref_min = (*j)["train_iter_ms"]["min"].get<double>();
      r.details["reference_min_ms"] = ref_min;
      r.details["ratio_min"] = t.min_ms / ref_min;
      const double flops = (*j)["flops"]["iter_est"].get<double>();
      r.details["gflop_per_iter_est"] = flops / 1e9;
      r.details["cpp_gflops_per_s"] = flops / (r.cpp_ms * 1e6);
      r.details["reference_others_busy"] = (*j)["train_other_cores_busy"];
    }
  }
  return r;
}

BenchResult bench_generate(const BenchOptions& o) {
  BenchResult r;
  const bool with_reference = model_reference_wanted(o, r);
  core::set_num_threads(1);
  const std::string path = config_path(o);
  const auto cfg = model::ModelConfig::load(path);
  model::StageModel s1(cfg, 1, 0), s2(cfg, 2, 0);
  core::Rng rng(2);
  const Tensor music1 = rng.normal({1, kGenLen, cfg.stage1.in_dim}), start = rng.normal({1, cfg.joints, 7}, 0.0f, 0.5f);
  const Tensor music2 = rng.normal({1, kGenLen, cfg.stage2.in_dim});
  const Tensor keys = rng.normal({1, kGenLen + 1, cfg.joints, 7}, 0.0f, 0.5f);
  double ms1 = 0, ms2 = 0;
  const Timing t = time_runs(o.repeats, [&] {
    auto t0 = std::chrono::steady_clock::now();
    model::generate(s1, music1, start);
    auto t1 = std::chrono::steady_clock::now();
    model::generate(s2, music2, keys);
    ms1 = std::chrono::duration<double, std::milli>(t1 - t0).count();
    ms2 = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
  });
  r.cpp_ms = t.median_ms;
  r.details["cpp_min_ms"] = t.min_ms;
  r.details["cpp_cpu_ms"] = t.cpu_median_ms;
  r.details["steps"] = kGenLen;
  r.details["cpp_stage1_ms"] = ms1;
  r.details["cpp_stage2_ms"] = ms2;
  r.details["threads"] = 1;
  if (!with_reference) return r;
  if (auto ref = find_reference(o.torch_reference)) {
    r.details["reference_variant"] = ref->variant;
    const std::string args = "--steps 1 --warmup 0 --gen-len " + std::to_string(kGenLen) +
                             " --gen-reps " + std::to_string(std::min(o.repeats, 3));
    auto j1 = run_reference(*ref, path, 1, args), j2 = run_reference(*ref, path, 2, args);
    if (j1 && j2) {
      const double a = (*j1)["generate"]["total_ms"]["median"].get<double>();
      const double b = (*j2)["generate"]["total_ms"]["median"].get<double>();
      r.reference_ms = a + b;
      const double ref_min = (*j1)["generate"]["total_ms"]["min"].get<double>() + (*j2)["generate"]["total_ms"]["min"].get<double>();
      r.details["reference_min_ms"] = ref_min;
      r.details["ratio_min"] = t.min_ms / ref_min;
      r.details["reference_stage1_ms"] = a;
      r.details["reference_stage2_ms"] = b;
    }
  }
  return r;
}

const BenchKind train_step_kind{"train-step", "One stage-1 training iteration, batch 8 x 64 beats", bench_train_step};
const BenchKind generate_kind{"generate", "360-step cached generation, stage 1 + stage 2, batch 1", bench_generate};

}  // namespace
}  // namespace dancenet::cli
