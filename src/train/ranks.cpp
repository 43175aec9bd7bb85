// The one-process ranks, row slices and shards (see ranks.hpp). The MPI
// ranks live in src/train/mpi/, compiled only when CMake finds MPI.
#include "dancenet/train/ranks.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <vector>

namespace dancenet::train {

#ifdef DANCENET_MPI
// src/train/mpi/mpi_ranks.cpp: MPI's world, or null when no MPI launcher started this process.
std::unique_ptr<Ranks> mpi_world();
bool built_with_mpi() { return true; }
#else
bool built_with_mpi() { return false; }

namespace {
// Without MPI, N processes started by a launcher would be N independent runs writing one
// run folder: refused. (The launchers' variables for the number of processes.)
void refuse_launcher_without_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* n = std::getenv(v); n && std::atoi(n) > 1)
      throw std::runtime_error(std::string("started as one of ") + n +
                               " processes (" + v + "), but this dancenet was built without MPI; "
                               "rebuild with libopenmpi-dev installed or run one process");
}
}  // namespace
#endif

Ranks& world_ranks() {
  static const std::unique_ptr<Ranks> world = [] {
    std::unique_ptr<Ranks> w;
#ifdef DANCENET_MPI
    w = mpi_world();
#else
    refuse_launcher_without_mpi();
#endif
    if (!w) w = std::make_unique<SingleRank>();
    return w;
  }();
  return *world;
}

void Ranks::abort(int code) {
  end_others(code);
  std::exit(code);
}

namespace {
// [first, end) of part `part` when `total` items are split evenly into `parts`.
std::pair<int64_t, int64_t> even_part(int64_t total, int part, int parts) {
  return {total * part / parts, total * (part + 1) / parts};
}
}  // namespace

RowSlice row_slice(int total, int rank, int ranks) {
  if (total < ranks)
    throw AllRanksError("a global batch of " + std::to_string(total) + " cannot be split over " +
                        std::to_string(ranks) + " ranks (--batch-size must be at least the number of ranks)");
  const auto [first, end] = even_part(total, rank, ranks);
  return {int(first), int(end - first), total};
}

Shards shards_of(int64_t total, int ranks) {
  if (total > std::numeric_limits<int>::max())
    throw AllRanksError("a network of " + std::to_string(total) +
                        " values cannot be split over ranks (MPI counts are at most 2^31 - 1)");
  Shards s;
  for (int r = 0; r < ranks; ++r) {
    const auto [first, end] = even_part(total, r, ranks);
    s.first.push_back(int(first));
    s.count.push_back(int(end - first));
  }
  return s;
}

void SingleRank::sum_scatter(std::span<const float> values, std::span<float> shard, const Shards&) {
  std::copy_n(values.begin(), shard.size(), shard.begin());
}

}  // namespace dancenet::train
