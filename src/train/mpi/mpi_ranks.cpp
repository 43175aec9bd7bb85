// The ranks over MPI (see ranks.hpp): compiled only when CMake finds MPI. MPI is
// initialised only when an MPI launcher started this process, so a plain `dancenet train`
// of an MPI build runs exactly as one of a build without MPI, and never starts MPI's
// run-time. A rank that dies makes the launcher end the others (mpirun and srun both kill
// the job when a rank exits without finalising or with a non-zero status), so no rank
// waits forever in a collective whose partner is gone.
#include "dancenet/train/ranks.hpp"

#include <mpi.h>

#include <sys/statvfs.h>

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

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

// Free bytes where Open MPI backs shared windows (its osc_sm_backing_directory, /dev/shm on
// Linux); unlimited when there is no /dev/shm (it then uses its session directory).
unsigned long long shared_memory_free() {
  struct statvfs s;
  if (statvfs("/dev/shm", &s) != 0) return ~0ull;
  return static_cast<unsigned long long>(s.f_bavail) * s.f_frsize;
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
    // Memory is shared when every rank is on this rank's machine.
    MPI_Comm node;
    check(MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node), "MPI_Comm_split_type");
    int on_node = 0;
    MPI_Comm_size(node, &on_node);
    MPI_Comm_free(&node);
    const char* off = std::getenv("DANCENET_SHARED_MEMORY");
    int can = on_node == size_ && size_ > 1 && !(off && std::string(off) == "0");
    // Every rank must give the same answer, or share() would be collective on some only
    // (a launcher that exported the variable to some ranks): all share only if all can.
    check(MPI_Allreduce(MPI_IN_PLACE, &can, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD), "MPI_Allreduce");
    can_share_ = can != 0;
  }
  ~MpiRanks() override {
    for (Window& w : windows_) MPI_Win_unlock_all(w.win), MPI_Win_free(&w.win);
    MPI_Finalize();
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void sum(std::span<double> v) override {
    check(MPI_Allreduce(MPI_IN_PLACE, v.data(), count_of(v.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD), "MPI_Allreduce");
  }
  void sum_scatter(std::span<const float> values, std::span<float> shard, const Shards& shards) override {
    check(MPI_Reduce_scatter(values.data(), shard.data(), shards.count.data(), MPI_FLOAT, MPI_SUM, MPI_COMM_WORLD),
          "MPI_Reduce_scatter");
  }
  void gather(std::span<float> values, const Shards& shards) override {
    check(MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, values.data(), shards.count.data(), shards.first.data(),
                         MPI_FLOAT, MPI_COMM_WORLD),
          "MPI_Allgatherv");
  }
  std::vector<float*> share(size_t count) override {
    if (!can_share_) return {};
    // /dev/shm is a tmpfs that containers often cap (Docker: 64 MB), and a window that does
    // not fit fails (MPI_ERR_INTERN), which would end the run: every rank checks the room
    // for the whole window first, and all share only if all have it; else messages.
    unsigned long long total = count * sizeof(float);
    check(MPI_Allreduce(MPI_IN_PLACE, &total, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD), "MPI_Allreduce");
    const unsigned long long free = shared_memory_free();
    int fits = free >= total + (16ull << 20);
    check(MPI_Allreduce(MPI_IN_PLACE, &fits, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD), "MPI_Allreduce");
    if (!fits) {
      if (rank_ == 0)
        std::fprintf(stderr,
                     "dancenet: /dev/shm has %llu MB free where the ranks' shared memory needs %llu MB more: "
                     "they exchange messages instead (slower on one machine; docker run --shm-size raises the cap)\n",
                     free >> 20, total >> 20);
      can_share_ = false;
      return {};
    }
    Window w;
    float* mine = nullptr;
    check(MPI_Win_allocate_shared(MPI_Aint(count * sizeof(float)), int(sizeof(float)), MPI_INFO_NULL,
                                  MPI_COMM_WORLD, &mine, &w.win),
          "MPI_Win_allocate_shared");
    check(MPI_Win_lock_all(MPI_MODE_NOCHECK, w.win), "MPI_Win_lock_all");  // for MPI_Win_sync in barrier()
    for (int k = 0; k < size_; ++k) {
      MPI_Aint bytes = 0;
      int unit = 0;
      float* p = nullptr;
      check(MPI_Win_shared_query(w.win, k, &bytes, &unit, &p), "MPI_Win_shared_query");
      w.blocks.push_back(bytes > 0 ? p : nullptr);
    }
    windows_.push_back(w);
    return w.blocks;
  }
  std::vector<float*> shared_blocks(const float* mine) const override {
    for (const Window& w : windows_)
      if (mine && w.blocks[size_t(rank_)] == mine) return w.blocks;
    return {};
  }
  void barrier() override {
    fence();
    check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier");
    fence();
  }
  void fence() override {
    for (Window& w : windows_) MPI_Win_sync(w.win);
  }
  void broadcast(std::string& bytes) override {
    unsigned long long n = bytes.size();
    check(MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD), "MPI_Bcast");
    bytes.resize(n);
    check(MPI_Bcast(bytes.data(), count_of(n), MPI_CHAR, 0, MPI_COMM_WORLD), "MPI_Bcast");
  }

 private:
  void end_others(int code) override { MPI_Abort(MPI_COMM_WORLD, code); }

  struct Window {
    MPI_Win win;
    std::vector<float*> blocks;
  };
  int rank_ = 0, size_ = 1;
  bool can_share_ = false;
  std::vector<Window> windows_;
};

}  // namespace

std::unique_ptr<Ranks> mpi_world() {
  if (!started_by_launcher()) return nullptr;
  return std::make_unique<MpiRanks>();
}

}  // namespace dancenet::train
