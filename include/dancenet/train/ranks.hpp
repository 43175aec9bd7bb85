// The processes that train one run together (data parallelism): how many there are, which
// one this is, and the few collective operations the training loop needs. The loop and the
// step only ever see this interface; MPI stays behind it (src/train/mpi/), and a build
// without MPI, or a process not started by mpirun/srun, is one rank of one.
//
// Every rank runs the same command on its contiguous slice of the same global batch; the
// gradients are summed over the ranks (each rank weights its own loss by its share of the
// global batch, so the sum is the global batch's mean gradient) before the clip and the
// optimiser step, so every rank takes the same step and holds the same weights
// (sharded_update.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace dancenet::train {

// An error every rank meets alike (bad arguments, ranks that disagree): rank 0 alone reports it.
struct AllRanksError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An array of `total` values split into one contiguous part ("shard") per rank: rank r
// holds [first[r], first[r] + count[r]); the counts differ by at most one.
struct Shards {
  std::vector<int> first, count;
};
// Throws AllRanksError past 2^31 − 1 values (MPI's counts are ints).
Shards shards_of(int64_t total, int ranks);

class Ranks {
 public:
  virtual ~Ranks() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Element-wise sums over all ranks, in place (MPI_Allreduce with MPI_IN_PLACE).
  virtual void sum(std::span<double> values) = 0;
  // This rank's shard of the element-wise sum over all ranks of `values` (whole on every
  // rank), into `shard` (MPI_Reduce_scatter).
  virtual void sum_scatter(std::span<const float> values, std::span<float> shard, const Shards& shards) = 0;
  // Every rank's shard of `values` to every rank, in place (MPI_Allgatherv, MPI_IN_PLACE).
  virtual void gather(std::span<float> values, const Shards& shards) = 0;
  // Rank 0's `bytes` on every rank.
  virtual void broadcast(std::string& bytes) = 0;

  // Memory the ranks share, when they all run on one machine (an MPI-3 shared window), so
  // that a rank can read the others' gradients and all can use one copy of the weights.
  // Collective: every rank asks for its own `count` floats (0 is allowed) and gets the
  // allocation's blocks of every rank, blocks[k] rank k's (null where k asked for 0); empty
  // when the ranks cannot share memory (several machines, one rank, or switched off with
  // DANCENET_SHARED_MEMORY=0). The memory lives as long as this Ranks.
  virtual std::vector<float*> share(size_t) { return {}; }
  // The blocks of the shared allocation whose own block starts at `mine`; empty when `mine`
  // is not the start of one.
  virtual std::vector<float*> shared_blocks(const float*) const { return {}; }
  // Returns once every rank has reached it; the writes each rank made to shared memory
  // before it are seen by every rank after it.
  virtual void barrier() {}
  // Orders this rank's reads and writes of shared memory before it against those after it
  // (MPI_Win_sync: a memory fence), e.g. before a message tells the others they may
  // overwrite what this rank has read.
  virtual void fence() {}
  // Ends every rank of the run at once with exit status `code` (MPI_Abort); one rank alone
  // just exits.
  [[noreturn]] void abort(int code);

 protected:
  // Ends the other ranks (abort() then ends this process, should this return).
  virtual void end_others(int code) = 0;
};

// The run's ranks: MPI's world when this process was started by an MPI launcher (mpirun,
// mpiexec or srun set the variables it looks for) and the build has MPI, else one rank.
// Made on first use; MPI is finalised at exit. A build without MPI started as several
// processes by a launcher throws (they would be independent runs writing one folder).
Ranks& world_ranks();
// Whether this build can run several ranks (it found MPI).
bool built_with_mpi();

// One rank of one: sums, gathers and broadcasts leave their input as it is.
class SingleRank final : public Ranks {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void sum(std::span<double>) override {}
  void sum_scatter(std::span<const float> values, std::span<float> shard, const Shards&) override;
  void gather(std::span<float>, const Shards&) override {}
  void broadcast(std::string&) override {}

 protected:
  void end_others(int) override {}
};

// The rows [first, first + count) of a global batch of `total` that rank `rank` of `ranks`
// trains on: contiguous, sizes differing by at most one. Throws AllRanksError when the
// batch has fewer rows than there are ranks.
struct RowSlice {
  int first = 0, count = 0, total = 0;
};
RowSlice row_slice(int total, int rank, int ranks);

}  // namespace dancenet::train
