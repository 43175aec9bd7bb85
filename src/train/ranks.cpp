// The one-process ranks, row slices and bucketed gradient sums (see ranks.hpp). The MPI
// ranks live in src/train/mpi/, compiled only when CMake finds MPI.
#include "dancenet/train/ranks.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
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

RowSlice row_slice(int total, int rank, int ranks) {
  if (total < ranks)
    throw AllRanksError("a global batch of " + std::to_string(total) + " cannot be split over " +
                        std::to_string(ranks) + " ranks (--batch-size must be at least the number of ranks)");
  const int first = int(int64_t(total) * rank / ranks), end = int(int64_t(total) * (rank + 1) / ranks);
  return {first, end - first, total};
}

void sum_gradients(Ranks& ranks, const core::ParameterStore& params, std::span<float> extra) {
  if (ranks.size() == 1) return;
  std::vector<core::Tensor> grads;
  size_t total = extra.size();
  for (const auto& [name, p] : params.items()) {
    core::Tensor g = p.grad();
    if (!g.defined()) continue;
    total += size_t(g.numel());
    grads.push_back(std::move(g));
  }
  // Gradients are packed in order into buckets of kBucketFloats and reduced one bucket at a
  // time, so the staging buffer stays bounded whatever the network's size.
  std::vector<float> bucket(std::min(total, kBucketFloats));
  size_t tensor = 0, offset = 0;  // the next float to pack: grads[tensor] at offset, then extra
  size_t extra_at = 0;
  while (tensor < grads.size() || extra_at < extra.size()) {
    struct Piece { float* data; size_t n; };
    std::vector<Piece> pieces;
    size_t filled = 0;
    while (filled < bucket.size() && tensor < grads.size()) {
      const size_t n = std::min(bucket.size() - filled, size_t(grads[tensor].numel()) - offset);
      float* src = grads[tensor].data() + offset;
      std::memcpy(bucket.data() + filled, src, n * sizeof(float));
      pieces.push_back({src, n});
      filled += n, offset += n;
      if (offset == size_t(grads[tensor].numel())) ++tensor, offset = 0;
    }
    while (filled < bucket.size() && extra_at < extra.size()) {
      pieces.push_back({&extra[extra_at], 1});
      bucket[filled++] = extra[extra_at++];
    }
    ranks.sum(std::span<float>(bucket.data(), filled));
    size_t at = 0;
    for (const Piece& p : pieces) std::memcpy(p.data, bucket.data() + at, p.n * sizeof(float)), at += p.n;
  }
}

}  // namespace dancenet::train
