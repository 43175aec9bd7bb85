// The ranks over MPI (see ranks.hpp): compiled only when CMake finds MPI. MPI is
// initialised only when an MPI launcher started this process, so a plain `dancenet train`
// of an MPI build runs exactly as one of a build without MPI, and never starts MPI's
// run-time. A rank that dies makes the launcher end the others (mpirun and srun both kill
// the job when a rank exits without finalising or with a non-zero status), so no rank
// waits forever in a collective whose partner is gone.
#include "dancenet/train/ranks.hpp"

#include <mpi.h>

#include <cstdlib>
#include <limits>

namespace dancenet::train {
namespace {

// Variables the launchers set in every rank's environment: Open MPI's mpirun, MPICH's and
// Slurm's PMI/PMIx (srun --mpi=pmix or pmi2).
bool started_by_launcher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

void check(int code, const char* what) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int n = 0;
  MPI_Error_string(code, text, &n);
  throw std::runtime_error(std::string(what) + " failed: " + std::string(text, n));
}

int count_of(size_t n) {
  if (n > size_t(std::numeric_limits<int>::max())) throw std::runtime_error("MPI message larger than 2^31 elements");
  return int(n);
}

class MpiRanks final : public Ranks {
 public:
  MpiRanks() {
    // The training threads (OpenMP) never call MPI; only the main thread does.
    int provided = 0;
    check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    // Errors come back as codes (turned into exceptions) rather than aborting silently.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiRanks() override { MPI_Finalize(); }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void sum(std::span<float> v) override {
    check(MPI_Allreduce(MPI_IN_PLACE, v.data(), count_of(v.size()), MPI_FLOAT, MPI_SUM, MPI_COMM_WORLD), "MPI_Allreduce");
  }
  void sum(std::span<double> v) override {
    check(MPI_Allreduce(MPI_IN_PLACE, v.data(), count_of(v.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD), "MPI_Allreduce");
  }
  void broadcast(std::string& bytes) override {
    unsigned long long n = bytes.size();
    check(MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD), "MPI_Bcast");
    bytes.resize(n);
    check(MPI_Bcast(bytes.data(), count_of(n), MPI_CHAR, 0, MPI_COMM_WORLD), "MPI_Bcast");
  }

 private:
  void end_others(int code) override { MPI_Abort(MPI_COMM_WORLD, code); }

  int rank_ = 0, size_ = 1;
};

}  // namespace

std::unique_ptr<Ranks> mpi_world() {
  if (!started_by_launcher()) return nullptr;
  return std::make_unique<MpiRanks>();
}

}  // namespace dancenet::train
