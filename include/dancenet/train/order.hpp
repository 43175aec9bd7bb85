// The order in which training windows are visited: a fresh shuffle per epoch, derived from
// (seed, stage, epoch) alone, so the batch of any step is a pure function of the step
// number. That is what makes a resumed run see exactly the batches of an uninterrupted one
// without storing a shuffler's state.
#pragma once

#include <cstdint>
#include <vector>

namespace dancenet::train {

// splitmix64: a tiny, well-mixed generator with a fully specified output sequence.
uint64_t splitmix64(uint64_t& state);

class DataOrder {
 public:
  // `count` windows, `batch` per step (a batch wraps into the next epoch when needed).
  DataOrder(int count, int batch, uint64_t seed, int stage);
  // Window indices of step `step` (0-based).
  std::vector<int> batch_at(long step) const;
  // The permutation of epoch `epoch` (Fisher–Yates with splitmix64).
  std::vector<int> epoch_order(long epoch) const;

 private:
  int count_, batch_;
  uint64_t seed_;
  int stage_;
};

}  // namespace dancenet::train
