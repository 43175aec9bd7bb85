// The sharded optimiser step of a data-parallel run (see sharded_update.hpp).
#include "dancenet/train/sharded_update.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace dancenet::train {
namespace {

using Vec = Eigen::Map<Eigen::VectorXf>;
using ConstVec = Eigen::Map<const Eigen::VectorXf>;
constexpr size_t kBlock = 4096;  // floats a pass keeps in the first-level cache

// Sum of squares in float over blocks, added up in double (as Adam::clip_grad_norm sums its
// tensors).
double squared_norm(std::span<const float> v) {
  double sq = 0;
  for (size_t at = 0; at < v.size(); at += kBlock) {
    const size_t n = std::min(kBlock, v.size() - at);
    sq += double(ConstVec(v.data() + at, Eigen::Index(n)).squaredNorm());
  }
  return sq;
}

// shard = Σ_k peers[k][first + i], read straight from every rank's gradient block, in rank
// order, block by block.
void sum_peers(const std::vector<float*>& peers, size_t first, std::span<float> shard) {
  for (size_t at = 0; at < shard.size(); at += kBlock) {
    const Eigen::Index n = Eigen::Index(std::min(kBlock, shard.size() - at));
    Vec out(shard.data() + at, n);
    out = ConstVec(peers[0] + first + at, n);
    for (size_t k = 1; k < peers.size(); ++k) out += ConstVec(peers[k] + first + at, n);
  }
}

}  // namespace

void pack_for_ranks(Ranks& ranks, core::ParameterStore& params) {
  if (params.packed()) return;
  try {  // before any shared memory is allocated; every rank meets it alike
    params.require_packable();
  } catch (const std::logic_error& e) {
    throw AllRanksError(std::string(e.what()) + ": this model cannot train on several ranks; train it on one");
  }
  const size_t n = size_t(params.packed_size());
  const int r = ranks.rank();
  const std::vector<float*> grads = ranks.share(n);
  const std::vector<float*> values = ranks.share(r == 0 ? n : 0);
  if (grads.empty() || values.empty() || n == 0) {
    params.pack();
    return;
  }
  params.pack({values[0], n}, {grads[size_t(r)], n}, r == 0);
  ranks.barrier();  // rank 0's copy of the values is in place before any rank reads them
}

bool sharded_update(Ranks& ranks, core::ParameterStore& params, core::Adam& opt, double max_norm,
                    std::span<double> losses) {
  if (opt.packed_size() != params.packed_size())
    throw std::logic_error("sharded_update: the optimiser's values (" + std::to_string(opt.packed_size()) +
                           ") are not laid out as the parameters' (" + std::to_string(params.packed_size()) + ")");
  if (losses.empty()) throw std::logic_error("sharded_update: no loss to check");
  if (!params.packed()) throw std::logic_error("sharded_update: the parameters are not packed (pack_for_ranks)");
  params.settle_grads();
  const Shards shards = shards_of(params.packed_size(), ranks.size());
  const int r = ranks.rank();
  // The shard's gradient sum, in a buffer from core's allocator (the same size every step).
  core::Tensor buffer = core::Tensor::empty({shards.count[r]});
  const std::span<float> shard(buffer.data(), size_t(shards.count[r]));
  const std::vector<float*> peers = ranks.shared_blocks(params.packed_grads().data());
  if (peers.empty()) {
    ranks.sum_scatter(params.packed_grads(), shard, shards);
  } else {
    ranks.barrier();  // every rank's gradients are complete
    sum_peers(peers, size_t(shards.first[r]), shard);
  }

  // One sum carries the losses, the squared norm and, per parameter, whether this rank's
  // backward reached it: a parameter any rank's backward reached takes Adam's step (with
  // the summed gradient), as in one process. Every rank has read the others' gradients
  // before it joins this sum (the fence orders those reads first), so once it returns any
  // rank may overwrite its own.
  const std::vector<bool> mine = params.with_grads();
  std::vector<double> sums(losses.begin(), losses.end());
  sums.push_back(squared_norm(shard));
  for (bool m : mine) sums.push_back(m ? 1.0 : 0.0);
  if (!peers.empty()) ranks.fence();
  ranks.sum(sums);
  std::copy_n(sums.begin(), losses.size(), losses.begin());
  const double norm = std::sqrt(sums[losses.size()]);
  if (!std::isfinite(losses[0]) || !std::isfinite(norm)) return false;
  std::vector<bool> any(mine.size());
  for (size_t i = 0; i < any.size(); ++i) any[i] = sums[losses.size() + 1 + i] > 0;
  params.add_grads(any);

  const double scale = core::Adam::clip_scale(norm, max_norm > 0 ? max_norm : HUGE_VAL);
  if (scale != 1.0) Vec(shard.data(), Eigen::Index(shard.size())) *= float(scale);
  opt.step(shards.first[r], shard);
  if (peers.empty())
    ranks.gather(params.packed_values(), shards);
  else
    ranks.barrier();  // one copy of the weights: every shard is updated before any rank reads them
  return true;
}

void gather_moments(Ranks& ranks, core::Adam& opt) {
  if (ranks.size() == 1) return;
  const Shards shards = shards_of(opt.packed_size(), ranks.size());
  ranks.gather(opt.exp_avg_values(), shards);
  ranks.gather(opt.exp_avg_sq_values(), shards);
}

}  // namespace dancenet::train
