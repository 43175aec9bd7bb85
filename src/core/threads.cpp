// Thread-count control for OpenMP loops and Eigen (see threads.hpp).
#include "dancenet/core/threads.hpp"

#include <Eigen/Core>
#include <omp.h>

#include <stdexcept>
#include <string>

namespace dancenet::core {

void set_num_threads(int n) {
  if (n < 1) throw std::invalid_argument("set_num_threads: need at least 1 thread, got " + std::to_string(n));
  omp_set_num_threads(n);
  Eigen::setNbThreads(n);
}

int num_threads() { return omp_get_max_threads(); }

}  // namespace dancenet::core
