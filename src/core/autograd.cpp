// Reverse-mode autograd: recording nodes, the backward walk in reverse topological order,
// freeing the graph, and the per-thread recording switch.
#include "dancenet/core/autograd.hpp"

#include "tensor_impl.hpp"

#include <atomic>
#include <cstring>
#include <stdexcept>

namespace dancenet::core {
namespace {

thread_local bool g_grad_enabled = true;
std::atomic<uint64_t> g_epoch{0};

}  // namespace

bool grad_enabled() { return g_grad_enabled; }
NoGradGuard::NoGradGuard() : previous_(g_grad_enabled) { g_grad_enabled = false; }
NoGradGuard::~NoGradGuard() { g_grad_enabled = previous_; }

Node::~Node() {
  // Destroying a node drops its inputs, whose nodes drop theirs, and so on: on a graph of
  // 100k ops that recursion would overflow the stack. Instead, detach every node that is
  // about to die (its tensor is held only by us) and destroy them from a flat worklist.
  std::vector<std::unique_ptr<Node>> pending;
  auto harvest = [&pending](Node& n) {
    n.backward = nullptr;  // lambdas may hold extra references to the inputs
    for (Tensor& t : n.inputs) {
      const auto& p = t.impl_ptr();
      if (p && p.use_count() == 1 && p->node) pending.push_back(std::move(p->node));
    }
    n.inputs.clear();
  };
  harvest(*this);
  while (!pending.empty()) {
    std::unique_ptr<Node> n = std::move(pending.back());
    pending.pop_back();
    harvest(*n);
  }
}

bool take_fresh(Tensor& grad) {
  TensorImpl* g = grad.impl();
  if (!g || !g->fresh) return false;
  g->fresh = false;
  return true;
}

void zero_if_fresh(Tensor& grad) {
  if (take_fresh(grad)) std::memset(grad.data(), 0, sizeof(float) * grad.numel());
}

Tensor record(Tensor out, const char* op, std::vector<Tensor> inputs, BackwardFn backward, FirstGrad first) {
  if (!g_grad_enabled) return out;
  bool any = false;
  for (const Tensor& t : inputs) any = any || (t.defined() && t.requires_grad());
  if (!any) return out;
  TensorImpl* impl = out.impl();
  if (!impl) throw std::logic_error(std::string("record(") + op + "): undefined output");
  if (impl->node)
    throw std::logic_error(std::string("record(") + op + "): output already produced by '" + impl->node->op + "'");
  for (const Tensor& t : inputs)
    if (t.impl() == impl) throw std::logic_error(std::string("record(") + op + "): output is one of the inputs");
  auto node = std::make_unique<Node>();
  node->op = op;
  node->inputs = std::move(inputs);
  node->backward = std::move(backward);
  node->first = first;
  impl->node = std::move(node);
  return out;
}

void Tensor::backward() {
  TensorImpl* root = impl();
  if (!root) throw std::logic_error("backward: undefined tensor");
  if (root->numel != 1)
    throw ShapeError("backward: needs a single-value (scalar) tensor, got shape " + shape_str(root->shape));
  if (!requires_grad())
    throw std::logic_error(
        "backward: tensor does not require grad (no input required grad, or "
        "it was computed under NoGradGuard)");
  NoGradGuard no_grad;  // backward lambdas must not record

  // Iterative post-order DFS over nodes: `order` ends up children-before-parents, so walking
  // it backwards visits every node after all the nodes that consume its output.
  const uint64_t epoch = ++g_epoch;
  std::vector<std::shared_ptr<TensorImpl>> order;
  std::vector<std::pair<std::shared_ptr<TensorImpl>, size_t>> stack;
  if (root->node) {
    if (root->node->released)
      throw std::logic_error(std::string("backward: the graph of '") + root->node->op +
                             "' was already freed by an earlier backward()");
    root->node->visit = epoch;
    stack.emplace_back(impl_ptr(), 0);
  }
  while (!stack.empty()) {
    auto& [t, next] = stack.back();
    Node& n = *t->node;
    if (next < n.inputs.size()) {
      const auto& in = n.inputs[next++].impl_ptr();
      if (in && in->node && in->node->visit != epoch) {
        if (in->node->released)
          throw std::logic_error(std::string("backward: the graph through '") + in->node->op +
                                 "' was already freed by an earlier backward()");
        in->node->visit = epoch;
        stack.emplace_back(in, 0);
      }
    } else {
      order.push_back(std::move(t));
      stack.pop_back();
    }
  }

  // A tensor's first gradient buffer starts uninitialised and marked fresh; it is zeroed
  // before a lambda that only accumulates, or written directly by one that takes it.
  auto ensure_grad = [](TensorImpl& t) {
    if (!t.grad.defined()) {
      t.grad = Tensor::empty(t.shape);
      t.grad.impl()->fresh = true;
    }
  };
  if (root->grad.defined()) {
    root->grad.data()[0] += 1.0f;
  } else {
    root->grad = Tensor::ones(root->shape);
  }
  std::vector<Tensor> grads;
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    TensorImpl& t = **it;
    Node& n = *t.node;
    grads.assign(n.inputs.size(), Tensor());
    for (size_t i = 0; i < n.inputs.size(); ++i) {
      TensorImpl* in = n.inputs[i].impl();
      if (in && (in->requires_grad || in->node)) {
        ensure_grad(*in);
        grads[i] = in->grad;
      }
    }
    if (n.first == FirstGrad::zeroed)
      for (Tensor& g : grads) zero_if_fresh(g);
    if (t.grad.defined()) n.backward(t.grad, grads);
    for (Tensor& g : grads) zero_if_fresh(g);  // fresh buffers the lambda did not take
    // Free as we go: this node's lambda, its inputs, and the intermediate gradient.
    n.backward = nullptr;
    n.inputs.clear();
    n.released = true;
    t.grad = Tensor();
  }
  grads.clear();
}

}  // namespace dancenet::core
