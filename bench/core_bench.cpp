// Micro-benchmarks at the model's shapes (Google Benchmark; part of dancenet_bench): the
// layer ops the networks run (the model's fused linear, joint_linear and layer_norm,
// model/ops.hpp), core's softmax, a 2-layer MLP forward+backward, and core's per-op
// autograd overhead. Rates are reported as GFLOP/s counters (multiply-add
// = 2 FLOPs). Run e.g. `build/dancenet_bench --benchmark_filter=Core --benchmark_min_time=0.2`.
#include "dancenet/core/autograd.hpp"
#include "dancenet/core/ops.hpp"
#include "dancenet/core/rng.hpp"
#include "dancenet/model/ops.hpp"

#include <benchmark/benchmark.h>

namespace dancenet::core {
namespace {

namespace ops = dancenet::model::ops;

void gflops(benchmark::State& state, double flops_per_iter) {
  state.counters["GFLOP/s"] = benchmark::Counter(flops_per_iter * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}

// 24 per-joint [B·L, 64] × [64, 64] GEMMs (B·L = 512), forward only (inference).
void CoreJointLinearForward(benchmark::State& state) {
  const int64_t j = 24, n = state.range(0), d = 64;
  Rng rng(1);
  Tensor x = rng.normal({j, n, d}), w = rng.normal({j, d, d}), b = rng.normal({j, d});
  NoGradGuard ng;
  for (auto _ : state) benchmark::DoNotOptimize(ops::joint_linear(x, w, b).data());
  gflops(state, 2.0 * j * n * d * d);
}
BENCHMARK(CoreJointLinearForward)->Arg(512)->Arg(1)->Unit(benchmark::kMicrosecond);

// Same, forward + backward (3 GEMMs per joint).
void CoreJointLinearTrain(benchmark::State& state) {
  const int64_t j = 24, n = state.range(0), d = 64;
  Rng rng(1);
  Tensor x = rng.normal({j, n, d}).requires_grad_(), w = rng.normal({j, d, d}).requires_grad_();
  Tensor b = rng.normal({j, d}).requires_grad_();
  for (auto _ : state) {
    sum_all(ops::joint_linear(x, w, b)).backward();
    benchmark::DoNotOptimize(w.grad().data());
  }
  gflops(state, 3 * 2.0 * j * n * d * d);
}
BENCHMARK(CoreJointLinearTrain)->Arg(512)->Unit(benchmark::kMicrosecond);

// [B·L, 256] × [256, 1024] (the encoder FFN's first layer), B·L = 512.
void CoreLinear256x1024(benchmark::State& state) {
  Rng rng(2);
  Tensor x = rng.normal({512, 256}), w = rng.normal({1024, 256}), b = rng.normal({1024});
  NoGradGuard ng;
  for (auto _ : state) benchmark::DoNotOptimize(ops::linear(x, w, b).data());
  gflops(state, 2.0 * 512 * 256 * 1024);
}
BENCHMARK(CoreLinear256x1024)->Unit(benchmark::kMicrosecond);

// Attention scores: softmax over the last axis of [B·H, L, L] = [64, 64, 64].
void CoreSoftmax(benchmark::State& state) {
  Rng rng(3);
  Tensor x = rng.normal({64, 64, 64});
  NoGradGuard ng;
  for (auto _ : state) benchmark::DoNotOptimize(softmax(x).data());
  state.SetItemsProcessed(state.iterations() * x.numel());
}
BENCHMARK(CoreSoftmax)->Unit(benchmark::kMicrosecond);

// Layer norm forward + backward: encoder [512, 256] (arg 0) and per-joint [24, 512, 64] (arg 1).
void CoreLayerNorm(benchmark::State& state) {
  Rng rng(4);
  const bool joint = state.range(0) == 1;
  Tensor x = (joint ? rng.normal({24, 512, 64}) : rng.normal({512, 256})).requires_grad_();
  const Shape ps = joint ? Shape{24, 64} : Shape{256};
  Tensor g = Tensor::ones(ps).requires_grad_(), b = Tensor::zeros(ps).requires_grad_();
  for (auto _ : state) {
    sum_all(ops::layer_norm(x, g, b, 1e-5f)).backward();
    benchmark::DoNotOptimize(x.grad().data());
    x.zero_grad();
  }
  state.SetItemsProcessed(state.iterations() * x.numel());
}
BENCHMARK(CoreLayerNorm)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// A 2-layer MLP 256 → 1024 → 256 (ReLU fused into the first linear) on 512 rows, MSE loss,
// forward + backward.
void CoreMlpTrainStep(benchmark::State& state) {
  Rng rng(5);
  Tensor x = rng.normal({512, 256}), y = rng.normal({512, 256});
  Tensor w1 = rng.normal({1024, 256}, 0, 0.06f).requires_grad_(), b1 = Tensor::zeros({1024}).requires_grad_();
  Tensor w2 = rng.normal({256, 1024}, 0, 0.03f).requires_grad_(), b2 = Tensor::zeros({256}).requires_grad_();
  for (auto _ : state) {
    for (Tensor* p : {&w1, &b1, &w2, &b2}) p->zero_grad();
    mse_loss(ops::linear(ops::linear(x, w1, b1, /*ReLU*/ 0.0f), w2, b2), y).backward();
    benchmark::DoNotOptimize(w1.grad().data());
  }
  gflops(state, 3 * 2 * 2.0 * 512 * 256 * 1024);
}
BENCHMARK(CoreMlpTrainStep)->Unit(benchmark::kMicrosecond);

// Autograd bookkeeping per op: 100 tiny element-wise ops recorded, then one backward.
void CoreAutogradOverhead(benchmark::State& state) {
  Tensor x = Tensor::ones({4}).requires_grad_();
  for (auto _ : state) {
    Tensor y = x;
    for (int i = 0; i < 100; ++i) y = mul_scalar(y, 1.0001f);
    sum_all(y).backward();
    x.zero_grad();
  }
  state.SetItemsProcessed(state.iterations() * 101);
}
BENCHMARK(CoreAutogradOverhead)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace dancenet::core
