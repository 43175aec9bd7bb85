// Per-epoch shuffles that depend only on (seed, stage, epoch) (see order.hpp).
#include "dancenet/train/order.hpp"

#include <numeric>
#include <stdexcept>

namespace dancenet::train {

uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

DataOrder::DataOrder(int count, int batch, uint64_t seed, int stage)
    : count_(count), batch_(batch), seed_(seed), stage_(stage) {
  if (count <= 0) throw std::runtime_error("no training windows (is the training split empty?)");
  if (batch <= 0) throw std::runtime_error("batch size must be positive");
}

std::vector<int> DataOrder::epoch_order(long epoch) const {
  std::vector<int> order(count_);
  std::iota(order.begin(), order.end(), 0);
  uint64_t state = seed_ ^ (uint64_t(stage_) << 56) ^ (uint64_t(epoch) * 0xd1342543de82ef95ULL);
  for (int i = count_ - 1; i > 0; --i) {
    const int j = static_cast<int>(splitmix64(state) % uint64_t(i + 1));
    std::swap(order[i], order[j]);
  }
  return order;
}

std::vector<int> DataOrder::batch_at(long step) const {
  std::vector<int> out;
  out.reserve(batch_);
  long pos = step * batch_;
  long epoch = pos / count_;
  std::vector<int> order = epoch_order(epoch);
  for (int i = 0; i < batch_; ++i, ++pos) {
    if (pos / count_ != epoch) order = epoch_order(epoch = pos / count_);
    out.push_back(order[pos % count_]);
  }
  return out;
}

}  // namespace dancenet::train
