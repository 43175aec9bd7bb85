// Reverse-mode automatic differentiation: how an op records itself in the graph, and the
// switch that turns recording off for inference.
//
// Define-by-run (flashlight/micrograd style): every differentiable op computes its output,
// then calls record() with its inputs and a backward lambda. Tensor::backward() walks the
// recorded nodes in reverse topological order (iteratively, so long graphs cannot overflow
// the stack), calls each lambda once, and frees the graph as it goes.
//
// Rules for a backward lambda:
//  - grads[i] is the gradient buffer of inputs[i]: same shape, already holding whatever was
//    accumulated so far (zero at first), defined only when inputs[i] requires grad. The
//    lambda ACCUMULATES (+=) into it, never assigns.
//  - It keeps only what backward needs. To keep the op's output, capture out.detach(), never
//    `out` itself (that would be a reference cycle out → node → lambda → out).
//  - It runs with recording off, so it may call ops freely.
#pragma once

#include "dancenet/core/tensor.hpp"

#include <functional>
#include <vector>

namespace dancenet::core {

using BackwardFn = std::function<void(const Tensor& grad_out, std::vector<Tensor>& grads)>;

// How a backward lambda receives a gradient buffer that has had no contribution yet.
//  - zeroed: zero-filled, as the rules above say (the default).
//  - take_fresh: uninitialised; the lambda calls take_fresh(grads[i]) before it writes
//    grads[i], and where that returns true OVERWRITES every element (a first contribution
//    written directly saves the zero fill and a read of the zeros, which matter for the
//    multi-MB activations of a training step). A buffer the lambda leaves untaken is
//    zero-filled after it returns.
enum class FirstGrad { zeroed, take_fresh };

// Attaches a node named `op` to `out` when recording is on and any input requires grad;
// otherwise returns `out` unchanged. `out` must be a tensor the op just created (not one of
// the inputs, not a tensor with a node already). The name must be a string literal.
Tensor record(Tensor out, const char* op, std::vector<Tensor> inputs, BackwardFn backward,
              FirstGrad first = FirstGrad::zeroed);

// In a lambda recorded with FirstGrad::take_fresh: true when `grad` is still uninitialised
// (the caller must overwrite all of it), false when it already holds a contribution (add
// to it). Only the first call for a buffer can return true.
bool take_fresh(Tensor& grad);
// take_fresh, and zero-fill the buffer when it was fresh: for code that only accumulates.
void zero_if_fresh(Tensor& grad);

// Recording is on by default, per thread. Inside a NoGradGuard's scope nothing is recorded.
struct NoGradGuard {
  NoGradGuard();
  ~NoGradGuard();
  NoGradGuard(const NoGradGuard&) = delete;
  NoGradGuard& operator=(const NoGradGuard&) = delete;

 private:
  bool previous_;
};
bool grad_enabled();

// True when recording is on and one of `ts` requires grad: ops test this before building a
// backward lambda, so inference pays nothing for autograd.
inline bool needs_grad(std::initializer_list<const Tensor*> ts) {
  if (!grad_enabled()) return false;
  for (const Tensor* t : ts)
    if (t->defined() && t->requires_grad()) return true;
  return false;
}

}  // namespace dancenet::core
