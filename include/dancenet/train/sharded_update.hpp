// One network's optimiser step in a data-parallel run, with the optimiser sharded over the
// ranks (the scheme of ZeRO's first stage). A plain sum of the gradients would have every
// rank run Adam over every parameter and copy the gradients into and out of send buffers;
// here the gradients and the values each lie in one block (ParameterStore::pack), so:
//   1. each rank gets the global sum of its own shard of the gradients (shards_of:
//      contiguous, by value, not by tensor): on one machine it reads every rank's gradient
//      block in shared memory; across machines they are reduce-scattered (MPI);
//   2. the shards' squared norms, the ranks' weighted losses and, per parameter, whether
//      the rank's backward reached it are summed in one small allreduce, so every rank sees
//      the global gradient norm (for the clip and the NaN guard) and losses, and steps
//      every parameter that any rank's backward reached;
//   3. each rank clips its shard and runs Adam on it alone;
//   4. on one machine the ranks share one copy of the weights, each rank updating its shard
//      in place; across machines the updated shards are all-gathered.
// Across machines the bytes are an allreduce's (a reduce-scatter and an all-gather are its
// two halves); on one machine nothing is copied between the ranks at all. Adam's work is
// split over the ranks either way.
#pragma once

#include "dancenet/core/optim.hpp"
#include "dancenet/core/parameter_store.hpp"
#include "dancenet/train/ranks.hpp"

#include <span>

namespace dancenet::train {

// Packs `params` (ParameterStore::pack) for the sharded step: on one machine into memory
// the ranks share, the values one copy for all (rank 0's), else into the store's own
// blocks. Collective; a no-op once packed. Call it while no graph holds views of the
// weights (train_step does, before its forward pass).
void pack_for_ranks(Ranks& ranks, core::ParameterStore& params);

// After the backward pass of the network with parameters `params` (packed by
// pack_for_ranks) and optimiser `opt` (built over `params`): the step above. `losses` are this rank's
// weighted losses, the first the one the step minimises; they become the global sums on
// every rank. The gradients are clipped to the L2 norm `max_norm` (none when ≤ 0, as
// torch's clip_grad_norm_). Returns false, and changes no weight, when the first loss or
// the gradient norm is not finite (every rank alike). The moments outside this rank's
// shard are stale until gather_moments().
bool sharded_update(Ranks& ranks, core::ParameterStore& params, core::Adam& opt, double max_norm,
                    std::span<double> losses);

// Every rank's shard of `opt`'s moments to every rank, e.g. before a checkpoint takes them.
void gather_moments(Ranks& ranks, core::Adam& opt);

}  // namespace dancenet::train
