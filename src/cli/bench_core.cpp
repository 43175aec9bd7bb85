// `dancenet bench core`: the layer kernels the networks run (the model's fused ops,
// model/ops.hpp, on core's tensors and autograd) at the model's shapes, with the same work
// in PyTorch (Debian's /usr/bin/python3, same thread count, with the reference's oneDNN
// sgemm shim when it can be built) timed in the same invocation when the reference is
// given (--reference DIR) and torch is installed:
//   joint_linear  24 per-joint [512, 64] × [64, 64] linear layers, forward + backward
//   linear        [512, 256] × [256, 1024] + bias, forward (inference)
//   mlp           256 → 1024 → 256 ReLU MLP on 512 rows (ReLU fused into the first
//                 linear), core's MSE, forward + backward
// cpp_ms / reference_ms are the sums of the three medians; per-kernel figures are in
// "kernels".
#include "cli/bench.hpp"

#include "dancenet/core/autograd.hpp"
#include "dancenet/core/ops.hpp"
#include "dancenet/core/rng.hpp"
#include "dancenet/core/threads.hpp"
#include "dancenet/model/ops.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace dancenet::cli {
namespace {

using namespace dancenet::core;
namespace ops = dancenet::model::ops;

// The PyTorch side: prints {"joint_linear": ms, "linear": ms, "mlp": ms}.
constexpr const char* kTorchScript = R"PY(
import json, statistics, sys, time
import torch
import torch.nn.functional as F
torch.set_num_threads(int(sys.argv[1])); reps = int(sys.argv[2])
def med(fn):
    fn(); ts = []
    for _ in range(reps):
        t0 = time.perf_counter(); fn(); ts.append((time.perf_counter() - t0) * 1e3)
    return statistics.median(ts)
x = torch.randn(24, 512, 64, requires_grad=True); w = torch.randn(24, 64, 64, requires_grad=True)
b = torch.randn(24, 64, requires_grad=True)
def jl():
    for p in (x, w, b): p.grad = None
    torch.baddbmm(b.unsqueeze(1), x, w.transpose(1, 2)).sum().backward()
xi = torch.randn(512, 256); wi = torch.randn(1024, 256); bi = torch.randn(1024)
def lin():
    with torch.no_grad(): F.linear(xi, wi, bi)
xm = torch.randn(512, 256); ym = torch.randn(512, 256)
w1 = (torch.randn(1024, 256) * 0.06).requires_grad_(); b1 = torch.zeros(1024, requires_grad=True)
w2 = (torch.randn(256, 1024) * 0.03).requires_grad_(); b2 = torch.zeros(256, requires_grad=True)
def mlp():
    for p in (w1, b1, w2, b2): p.grad = None
    F.mse_loss(F.linear(F.relu(F.linear(xm, w1, b1)), w2, b2), ym).backward()
print(json.dumps({"joint_linear": med(jl), "linear": med(lin), "mlp": med(mlp)}))
)PY";

// Debian's torch calls the netlib reference sgemm (~3 GFLOP/s). The reference's 20-line
// shim (`reference`/blas_shim/sgemm_dnnl.c) routes it to oneDNN, the fair bar for Eigen's
// GEMM; built into the temp dir when its source and gcc are there. Returns the LD_PRELOAD
// value ("" for stock torch).
std::string dnnl_shim(const std::string& reference) {
  namespace fs = std::filesystem;
  const fs::path src = fs::path(reference) / "blas_shim" / "sgemm_dnnl.c";
  const fs::path lib = fs::temp_directory_path() / "dancenet_sgemm_dnnl.so";
  if (fs::exists(lib)) return lib.string();
  if (!fs::exists(src)) return "";
  const std::string cmd =
      "gcc -O2 -shared -fPIC -o " + lib.string() + " " + src.string() + " -l:libdnnl.so.2 >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0 ? lib.string() : "";
}

std::optional<nlohmann::json> run_torch(int threads, int repeats, const std::string& preload) {
  const char* python = "/usr/bin/python3";
  if (!std::filesystem::exists(python)) return std::nullopt;
  const std::string script = (std::filesystem::temp_directory_path() / "dancenet_bench_core.py").string();
  if (FILE* f = std::fopen(script.c_str(), "w")) {
    std::fputs(kTorchScript, f);
    std::fclose(f);
  } else {
    return std::nullopt;
  }
  const std::string cmd = (preload.empty() ? "" : "LD_PRELOAD=" + preload + " ") + python + " " + script + " " +
                          std::to_string(threads) + " " + std::to_string(repeats) + " 2>/dev/null";
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    if (pclose(p) != 0) return std::nullopt;
  }
  std::remove(script.c_str());
  auto j = nlohmann::json::parse(out, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  return j;
}

const BenchKind kind{
    "core", "Layer kernels at the model's shapes (joint_linear, linear, MLP step) vs PyTorch",
    [](const BenchOptions& opt) {
      Rng rng(1);
      Tensor x = rng.normal({24, 512, 64}).requires_grad_(), w = rng.normal({24, 64, 64}).requires_grad_();
      Tensor b = rng.normal({24, 64}).requires_grad_();
      Tensor xi = rng.normal({512, 256}), wi = rng.normal({1024, 256}), bi = rng.normal({1024});
      Tensor xm = rng.normal({512, 256}), ym = rng.normal({512, 256});
      Tensor w1 = rng.normal({1024, 256}, 0, 0.06f).requires_grad_(), b1 = Tensor::zeros({1024}).requires_grad_();
      Tensor w2 = rng.normal({256, 1024}, 0, 0.03f).requires_grad_(), b2 = Tensor::zeros({256}).requires_grad_();
      const int repeats = std::max(opt.repeats, 5);
      nlohmann::json kernels;
      kernels["joint_linear"]["cpp_ms"] = time_median_ms(repeats, [&] {
        for (Tensor* p : {&x, &w, &b}) p->zero_grad();
        sum_all(ops::joint_linear(x, w, b)).backward();
      });
      kernels["linear"]["cpp_ms"] = time_median_ms(repeats, [&] {
        NoGradGuard ng;
        ops::linear(xi, wi, bi);
      });
      kernels["mlp"]["cpp_ms"] = time_median_ms(repeats, [&] {
        for (Tensor* p : {&w1, &b1, &w2, &b2}) p->zero_grad();
        mse_loss(ops::linear(ops::linear(xm, w1, b1, /*ReLU*/ 0.0f), w2, b2), ym).backward();
      });
      BenchResult r;
      for (auto& [k, v] : kernels.items()) r.cpp_ms += v["cpp_ms"].get<double>();
      if (use_torch_reference(opt, r)) {
        const std::string shim = dnnl_shim(opt.torch_reference);
        r.details["reference"] = shim.empty() ? "torch (Debian's reference BLAS)" : "torch + oneDNN sgemm shim";
        if (auto t = run_torch(num_threads(), repeats, shim)) {
          double total = 0;
          for (auto& [k, v] : kernels.items()) {
            v["reference_ms"] = (*t)[k];
            total += (*t)[k].get<double>();
          }
          r.reference_ms = total;
        }
      }
      r.details["threads"] = num_threads();
      r.details["kernels"] = kernels;
      return r;
    }};

}  // namespace
}  // namespace dancenet::cli
