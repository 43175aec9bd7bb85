// Thread-count control for OpenMP loops and Eigen (see threads.hpp).
#include "dancenet/core/threads.hpp"

#include <Eigen/Core>
#include <omp.h>

#include <atomic>
#include <exception>
#include <stdexcept>
#include <string>

namespace dancenet::core {

void set_num_threads(int n) {
  if (n < 1) throw std::invalid_argument("set_num_threads: need at least 1 thread, got " + std::to_string(n));
  omp_set_num_threads(n);
  Eigen::setNbThreads(n);
}

int num_threads() { return omp_get_max_threads(); }

void parallel_for_each(int n, const std::function<void(int)>& body) {
  // The error of the lowest failing index, as a serial loop would meet it first: every item
  // before it still runs (it may fail too), the ones after it are skipped.
  std::exception_ptr error;
  std::atomic<int> first_failed{n};
#pragma omp parallel for schedule(dynamic, 1)
  for (int i = 0; i < n; ++i) {
    if (i > first_failed) continue;
    try {
      body(i);
    } catch (...) {
#pragma omp critical(dancenet_parallel_for_each_error)
      if (i < first_failed) {
        first_failed = i;
        error = std::current_exception();
      }
    }
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace dancenet::core
