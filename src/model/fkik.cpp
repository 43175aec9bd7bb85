// One FK-IK block of the kinematic convolution network: a root→leaves pass then a
// leaves→root pass, a depth level at a time (each level is a contiguous joint range), one
// per-joint linear layer each (joint_linear's kernels, LeakyReLU in the GEMM's epilogue).
#include "dancenet/model/kernels.hpp"

#include "eigen_maps.hpp"
#include "leaky_relu.hpp"

#include "dancenet/core/tensor.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace dancenet::model::kernels {

KinematicTree KinematicTree::from_parents(const std::vector<int>& parents) {
  KinematicTree t;
  t.parents = parents;
  t.children.assign(parents.size(), {});
  std::vector<int> depth(parents.size(), 0);
  for (size_t j = 0; j < parents.size(); ++j) {
    const int p = parents[j];
    if ((j == 0) != (p < 0) || p >= int(j))
      throw std::runtime_error("kinematic tree: joint " + std::to_string(j) + " has parent " +
                               std::to_string(p) + " (joints must be numbered parent-first)");
    if (p >= 0) {
      depth[j] = depth[p] + 1;
      t.children[p].push_back(int(j));
      if (depth[j] < depth[j - 1])
        throw std::runtime_error("kinematic tree: joints are not sorted by depth at joint " +
                                 std::to_string(j));
    }
    if (t.levels.empty() || depth[j] != depth[j - 1])
      t.levels.push_back({int(j), int(j) + 1});
    else
      t.levels.back().second = int(j) + 1;
  }
  if (parents.empty()) throw std::runtime_error("kinematic tree: no joints");
  return t;
}

void fkik_forward(const FkIkShape& s, const float* x, const float* w, const float* b,
                  const float* v, const float* c, float* g, float* z, float* h, float* u) {
  const KinematicTree& tree = *s.tree;
  const int N = s.rows, D = s.dim;
  const long m = long(N) * D, dd = long(D) * D;
  const JointLinearShape one{1, N, D, D, false};  // one joint's linear layer
  for (auto [a, e] : tree.levels)
    for (int j = a; j < e; ++j) {
      const int p = tree.parents[j];
      MatMap Z(z + j * m, N, D);
      Z = CMatMap(x + j * m, N, D);
      if (p >= 0) Z += CMatMap(h + p * m, N, D);
      joint_linear_forward(one, z + j * m, w + j * dd, b + long(j) * D, h + j * m, s.slope);
    }
  for (auto it = tree.levels.rbegin(); it != tree.levels.rend(); ++it)
    for (int j = it->first; j < it->second; ++j) {
      MatMap U(u + j * m, N, D);
      U = CMatMap(h + j * m, N, D);
      for (int ch : tree.children[j]) U += CMatMap(g + ch * m, N, D);
      joint_linear_forward(one, u + j * m, v + j * dd, c + long(j) * D, g + j * m, s.slope);
    }
}

void fkik_backward(const FkIkShape& s, const float* w, const float* v, const float* z,
                   const float* h, const float* u, const float* g, const float* gg, float* gx,
                   float* gw, float* gb, float* gv, float* gc, bool overwrite_gx) {
  const KinematicTree& tree = *s.tree;
  const int N = s.rows, D = s.dim, J = tree.joints();
  const long m = long(N) * D, dd = long(D) * D;
  // dg, dh: gradients w.r.t. each joint's IK and FK outputs; da, du: one joint's scratch.
  // Uninitialised core tensors from core's storage cache (a zero-filled heap block per
  // call cost a memset and page faults): dh_j is assigned by joint j's IK step below before
  // anything adds to it.
  core::Tensor dg_t = core::Tensor::empty({J, m}), dh_t = core::Tensor::empty({J, m}),
               da_t = core::Tensor::empty({m}), du_t = core::Tensor::empty({m});
  float *dg = dg_t.data(), *dh = dh_t.data();
  std::copy_n(gg, J * m, dg);
  float *da = da_t.data(), *du = du_t.data();
  // Each step is one joint's linear-layer backward: the layer's input gradient is written
  // (overwrite), its weight and bias gradients accumulate over the blocks of the network.
  const JointLinearShape one{1, N, D, D, false};
  const Overwrite input_only{true, false, false};
  // IK backward, root → leaves: a joint's gradient is complete once its parent is done.
  for (auto [a, e] : tree.levels)
    for (int j = a; j < e; ++j) {
      leaky_relu_backward(g + j * m, dg + j * m, da, m, s.slope);
      joint_linear_backward(one, u + j * m, v + j * dd, da, dh + j * m, gv ? gv + j * dd : nullptr,
                            gc ? gc + long(j) * D : nullptr, input_only);
      for (int ch : tree.children[j]) MatMap(dg + ch * m, N, D) += CMatMap(dh + j * m, N, D);
    }
  // FK backward, leaves → root.
  for (auto it = tree.levels.rbegin(); it != tree.levels.rend(); ++it)
    for (int j = it->first; j < it->second; ++j) {
      leaky_relu_backward(h + j * m, dh + j * m, da, m, s.slope);
      // The joint's input gradient, computed straight into gx when gx is fresh.
      const bool direct = gx && overwrite_gx;
      float* dx = direct ? gx + j * m : du;
      joint_linear_backward(one, z + j * m, w + j * dd, da, dx, gw ? gw + j * dd : nullptr,
                            gb ? gb + long(j) * D : nullptr, input_only);
      if (gx && !direct) MatMap(gx + j * m, N, D) += CMatMap(dx, N, D);
      const int p = tree.parents[j];
      if (p >= 0) MatMap(dh + p * m, N, D) += CMatMap(dx, N, D);
    }
}

}  // namespace dancenet::model::kernels
