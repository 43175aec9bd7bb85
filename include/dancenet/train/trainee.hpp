// What the training loop trains: one stage's generator and discriminator with their
// optimisers. The loop (loop.hpp) only sees this interface, so it is tested on a small
// stand-in and runs the real model through model_trainee.hpp.
#pragma once

#include "dancenet/train/batch.hpp"
#include "dancenet/train/step.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace dancenet::train {

struct Losses {
  double loss_g = 0;    // adversarial BCE + λ·reconstruction
  double loss_d = 0;    // discriminator BCE (real + fake)
  double loss_rec = 0;  // the reconstruction term alone (mean squared error)
};

// A float array with a shape; the unit of checkpoint state.
struct NamedArray {
  std::vector<int64_t> shape;
  std::vector<float> values;
  bool operator==(const NamedArray&) const = default;
};
// Everything that determines how training continues: weights, optimiser moments, step
// counters (as 1-element arrays). Names are dotted paths and unique across stages
// ("s1.…", "s2.…").
using State = std::map<std::string, NamedArray>;

class Trainee {
 public:
  virtual ~Trainee() = default;
  // One iteration at learning rate `lr`: a discriminator update, then a generator update.
  virtual Losses step(const WindowBatch& batch, float lr, const StepOptions& options) = 0;
  // Mean squared error of the teacher-forced generator output over the unmasked entries,
  // without updating anything.
  virtual double reconstruction_error(const WindowBatch& batch) = 0;
  virtual State state() const = 0;
  // Called on every rank of a data-parallel run before rank 0 takes state() for a
  // checkpoint: brings the optimiser state that each rank updates only a shard of
  // (sharded_update.hpp) onto every rank. Nothing to do for a trainee without shards.
  virtual void gather_state(Ranks&) {}
  // Restores a state() taken earlier (from a checkpoint); throws on a missing or
  // mis-shaped entry, naming it.
  virtual void load_state(const State& state) = 0;
};

}  // namespace dancenet::train
