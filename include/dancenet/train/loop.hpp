// The training loop around a Trainee: data order, learning-rate schedule, metrics,
// validation on the test split, checkpoints, resume and the NaN guard.
//
// A run directory holds checkpoint.safetensors (the latest; every stage's state), metrics.jsonl
// and loss_curve.svg. Steps are counted per stage; `steps` is the stage's target, so
// `--steps 100` then `--resume --steps 200` trains 100 more. Because a step's batch is a
// function of (seed, stage, step) and the checkpoint holds all optimiser state, N steps in
// one go and N/2 + resume + N/2 give bit-identical weights.
//
// With several ranks (ranks.hpp), every rank runs this loop on its slice of each step's
// global batch (so the windows seen at a step do not depend on the number of ranks); the
// gradients and losses are summed over the ranks inside the step. Validation batches are
// dealt out round-robin over the ranks and their sums gathered; the extra validation runs on
// rank 0 alone. Rank 0 alone writes the checkpoint, metrics, plot and progress; every rank
// reads the checkpoint on resume, and a run may resume with another number of ranks.
#pragma once

#include "dancenet/core/optim.hpp"
#include "dancenet/data/cache.hpp"
#include "dancenet/data/progress.hpp"
#include "dancenet/train/ranks.hpp"
#include "dancenet/train/trainee.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace dancenet::train {

class MetricsLog;

struct LoopOptions {
  long steps = 1000;          // target steps per stage
  int batch_size = 8;
  uint64_t seed = 0;          // data order
  int log_every = 10;         // a metrics line every this many steps (and at the end)
  int validate_every = 200;   // validation on the test split (and at the end)
  int checkpoint_every = 200; // a checkpoint (and at the end)
  core::StepLR schedule{2e-4, 0.1, {}};  // lr · gamma^(milestones passed), per stage step
  std::array<double, 2> adv_weight{1.0, 1.0};  // per stage: the adversarial term's weight after the warm-up (config "train")
  long adv_warmup_steps = 0;  // the weight ramps as adv_weight · step / warmup until then
  double grad_clip = 0.0;     // global gradient-norm limit per network, 0: none
  data::Progress::Mode progress = data::Progress::Mode::kAuto;
  double line_interval_s = 10.0;  // plain progress lines: at most one per this many seconds
  Ranks* ranks = nullptr;         // the processes training together (ranks.hpp); null: this one alone
};

// Extra validation figures for a stage (e.g. beat consistency of generated key poses),
// merged into each validation line; may be empty. Called on rank 0 only.
using ExtraValidation = std::function<nlohmann::json(int stage, Trainee& trainee)>;

struct RunFiles {
  std::string dir, checkpoint, metrics, plot;
  explicit RunFiles(const std::string& rundir);
};

class TrainingRun {
 public:
  // `meta` goes into every checkpoint (model config, feature statistics, ...).
  TrainingRun(std::string rundir, const data::Cache& cache, LoopOptions options, nlohmann::json meta);
  ~TrainingRun();
  // Trains `stages` in order with the given trainees (one per stage listed). With `resume`
  // the run directory's checkpoint restores the trainees, counters and time; without it the
  // directory must not hold a checkpoint yet. Throws std::runtime_error on a NaN/inf loss
  // (after writing the plot; the checkpoint on disk stays the last good one).
  void run(const std::vector<int>& stages, const std::map<int, Trainee*>& trainees, bool resume,
           const ExtraValidation& extra = {});
  // Steps completed per stage so far (after run(), or after loading for resume).
  long steps_done(int stage) const;
  const RunFiles& files() const { return files_; }

 private:
  void train_stage(int stage, Trainee& trainee, const ExtraValidation& extra);
  nlohmann::json validate(int stage, Trainee& trainee, const ExtraValidation& extra);
  void save(const std::map<int, Trainee*>& trainees);
  void require_same_run_on_every_rank() const;
  bool lead() const { return ranks_->rank() == 0; }
  double elapsed() const;

  RunFiles files_;
  const data::Cache& cache_;
  LoopOptions opt_;
  SingleRank single_;
  Ranks* ranks_;
  nlohmann::json meta_;
  std::map<int, long> done_;
  State carried_;             // state of stages not trained in this invocation
  std::map<int, Trainee*> trainees_;
  double time_offset_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::unique_ptr<MetricsLog> log_;
};

}  // namespace dancenet::train
