// The real model as a Trainee: one stage's StageModel with its two Adam optimisers,
// stepped by the model module's train_step (train/step.hpp). Builds the decoder inputs
// from a window batch exactly as the reference's make_batch does:
//   stage 1: dec_in[:,0] = start pose, dec_in[:,t] = target[:,t−1]
//   stage 2: dec_in[:,m,j] = [target[:,m−1,j] (56; zeros at m = 0), key[:,m,j], key[:,m+1,j]]
// and passes the padding as per-row lengths. Targets and decoder inputs are standardised
// with the model's normalisation (model().norm, identity unless set, e.g. from
// stage_norm()); during training the config's scheduled sampling and key-pose noise apply.
#pragma once

#include "dancenet/core/optim.hpp"
#include "dancenet/model/config.hpp"
#include "dancenet/model/stage_model.hpp"
#include "dancenet/train/trainee.hpp"

#include <memory>

namespace dancenet::train {

class ModelTrainee : public Trainee {
 public:
  // A fresh stage model initialised from `seed`.
  ModelTrainee(const model::ModelConfig& config, int stage, uint64_t seed);
  Losses step(const WindowBatch& batch, float lr, const StepOptions& options) override;
  // In raw numbers (the normalisation undone), so that it compares with the mean-pose baseline.
  double reconstruction_error(const WindowBatch& batch) override;
  // Parameters under their model names, Adam moments as "<param>.exp_avg"/"<param>.exp_avg_sq",
  // and the optimisers' step counts as "sK.adam_g.steps" / "sK.adam_d.steps".
  State state() const override;
  void gather_state(Ranks& ranks) override;
  void load_state(const State& state) override;
  model::StageModel& model() { return *model_; }

 private:
  std::unique_ptr<model::StageModel> model_;
  std::unique_ptr<core::Adam> opt_g_, opt_d_;
  int stage_;
};

// The decoder input [B, T, 24, dec_in] of a window batch (layout above).
std::vector<float> decoder_input(const WindowBatch& batch);

}  // namespace dancenet::train
