// The processes that train one run together (data parallelism): how many there are, which
// one this is, and the few collective operations the training loop needs. The loop and the
// step only ever see this interface; MPI stays behind it (src/train/mpi/), and a build
// without MPI, or a process not started by mpirun/srun, is one rank of one.
//
// Every rank runs the same command on its contiguous slice of the same global batch; the
// gradients are summed over the ranks (each rank weights its own loss by its share of the
// global batch, so the sum is the global batch's mean gradient) before the clip and the
// optimiser step, so every rank takes the same step and holds the same weights.
#pragma once

#include "dancenet/core/parameter_store.hpp"

#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>

namespace dancenet::train {

class Ranks {
 public:
  virtual ~Ranks() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Element-wise sums over all ranks, in place (MPI_Allreduce with MPI_IN_PLACE).
  virtual void sum(std::span<float> values) = 0;
  virtual void sum(std::span<double> values) = 0;
  // Rank 0's `bytes` on every rank.
  virtual void broadcast(std::string& bytes) = 0;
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

// One rank of one: sums and broadcasts leave their input as it is.
class SingleRank final : public Ranks {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void sum(std::span<float>) override {}
  void sum(std::span<double>) override {}
  void broadcast(std::string&) override {}

 protected:
  void end_others(int) override {}
};

// An error every rank meets alike (bad arguments, ranks that disagree): rank 0 alone reports it.
struct AllRanksError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The rows [first, first + count) of a global batch of `total` that rank `rank` of `ranks`
// trains on: contiguous, sizes differing by at most one. Throws AllRanksError when the
// batch has fewer rows than there are ranks.
struct RowSlice {
  int first = 0, count = 0, total = 0;
};
RowSlice row_slice(int total, int rank, int ranks);

// Sums the gradients of `params` over the ranks, with `extra` (e.g. this rank's weighted
// loss) appended to the last bucket, so one network's reduction costs ceil(floats / bucket)
// calls. Parameters without a gradient are skipped (the graph, hence which parameters have
// one, is the same on every rank). Nothing happens for one rank.
inline constexpr size_t kBucketFloats = size_t(1) << 20;  // 4 MiB per MPI_Allreduce
void sum_gradients(Ranks& ranks, const core::ParameterStore& params, std::span<float> extra);

}  // namespace dancenet::train
