// The model behind the Trainee interface (see model_trainee.hpp).
#include "dancenet/train/model_trainee.hpp"

#include "dancenet/core/autograd.hpp"
#include "dancenet/core/ops.hpp"
#include "dancenet/core/rng.hpp"
#include "dancenet/model/key_line.hpp"
#include "dancenet/train/sharded_update.hpp"
#include "dancenet/train/step.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace dancenet::train {

using core::Tensor;
using data::kJoints;

std::vector<float> decoder_input(const WindowBatch& b) {
  const int B = b.batch, T = b.length, J = kJoints;
  if (b.stage == 1) {
    std::vector<float> d(size_t(B) * T * J * 7, 0.0f);
    for (int i = 0; i < B; ++i) {
      float* row = d.data() + size_t(i) * T * J * 7;
      std::memcpy(row, b.start_pose.data() + size_t(i) * J * 7, sizeof(float) * J * 7);
      std::memcpy(row + J * 7, b.target.data() + size_t(i) * T * J * 7, sizeof(float) * (T - 1) * J * 7);
    }
    return d;
  }
  const int out = b.out_dim, din = out + 14;
  std::vector<float> d(size_t(B) * T * J * din, 0.0f);
  for (int i = 0; i < B; ++i)
    for (int m = 0; m < T; ++m)
      for (int j = 0; j < J; ++j) {
        float* x = d.data() + ((size_t(i) * T + m) * J + j) * din;
        if (m > 0) std::memcpy(x, b.target.data() + ((size_t(i) * T + m - 1) * J + j) * out, sizeof(float) * out);
        std::memcpy(x + out, b.keyposes.data() + ((size_t(i) * (T + 1) + m) * J + j) * 7, sizeof(float) * 7);
        std::memcpy(x + out + 7, b.keyposes.data() + ((size_t(i) * (T + 1) + m + 1) * J + j) * 7, sizeof(float) * 7);
      }
  return d;
}

namespace {

// The targets as the model predicts them: stage 2's curve numbers relative to the line
// between their key poses when the config asks for it (model/key_line.hpp); raw otherwise.
WindowBatch as_predicted(WindowBatch b, const model::ModelConfig& cfg) {
  if (b.stage == 2)
    for (int i = 0; i < b.batch; ++i)
      model::subtract_key_line(b.target.data() + size_t(i) * b.length * data::kCurveDim,
                               b.keyposes.data() + size_t(i) * (b.length + 1) * data::kPoseDim, b.length, data::kPoseDim,
                               cfg.training.residual_knots);
  return b;
}

// The batch in the model's standardised space (normalisation.hpp); padding stays zero.
WindowBatch standardised(WindowBatch b, const model::StageNorm& norm) {
  norm.output.standardise(b.target.data(), b.target.size() / norm.output.channels());
  if (b.stage == 1)
    norm.output.standardise(b.start_pose.data(), b.batch);
  else
    norm.key.standardise(b.keyposes.data(), b.keyposes.size() / norm.key.channels());
  for (size_t r = 0; r < b.mask.size(); ++r)
    if (!b.mask[r]) std::fill_n(b.target.begin() + r * kJoints * b.out_dim, kJoints * b.out_dim, 0.0f);
  return b;
}

// The rows of the global batch (step.hpp's StepOptions::rows) and where this batch's begin.
struct GlobalRows {
  int first = 0, total = 0;
  GlobalRows(const WindowBatch& b, const StepOptions& o)
      : first(o.rows.total ? o.rows.first : 0), total(o.rows.total ? o.rows.total : b.batch) {}
  int local(int row, const WindowBatch& b) const { return row >= first && row < first + b.batch ? row - first : -1; }
};

// Stage 2 learns to join key poses that are off by a little, as generated ones are: every
// key pose of the window moves by N(0, σ²) in standardised units (constant channels stay).
// The draws are those of every row of the global batch, in order; this batch makes its own
// rows' and skips the others'.
void jitter_key_poses(WindowBatch& b, const model::ChannelNorm& key, float sigma, core::Rng& rng,
                      const GlobalRows& rows) {
  const int C = key.channels();
  const size_t per = b.keyposes.size() / b.batch;
  uint64_t draws = 0;  // per row
  for (size_t k = 0; k < per; ++k) draws += key.std[k % C] > 0;
  for (int g = 0; g < rows.total; ++g) {
    const int i = rows.local(g, b);
    if (i < 0) {  // another rank's row: its draws are skipped, not made (the numbers are counter-based)
      rng.skip(draws);
      continue;
    }
    for (size_t k = 0; k < per; ++k)
      if (key.std[k % C] > 0) b.keyposes[i * per + k] += sigma * rng.normal();
  }
}

// Exposure bias: each decoder input that is the previous step's ground truth is replaced,
// with probability `share`, by the model's own (teacher-forced, detached) prediction of
// that step, so the decoder learns to continue from its own outputs, as it must when it
// generates. pred [B, T, J, out]; dec_in [B, T, J, dec_in] with the fed-back output first.
// The draws are made for every row of the global batch, in order.
void feed_back_predictions(std::vector<float>& dec_in, const float* pred, const WindowBatch& b, int din,
                           double share, core::Rng& rng, const GlobalRows& rows) {
  const int J = kJoints, out = b.out_dim;
  for (int g = 0; g < rows.total; ++g)
    for (int t = 1, i = rows.local(g, b); t < b.length; ++t) {
      if (!(rng.uniform() < share) || i < 0) continue;
      for (int j = 0; j < J; ++j)
        std::copy_n(pred + ((size_t(i) * b.length + t - 1) * J + j) * out, out,
                    dec_in.data() + ((size_t(i) * b.length + t) * J + j) * din);
    }
}

// Rows 2i + 1 become copies of rows 2i (for the diversity term's pairs, step.hpp).
void pair_rows(WindowBatch& b) {
  auto copy = [&](std::vector<float>& v) {
    if (v.empty()) return;
    const size_t per = v.size() / b.batch;
    for (int i = 0; i + 1 < b.batch; i += 2) std::copy_n(v.begin() + i * per, per, v.begin() + (i + 1) * per);
  };
  for (auto* v : {&b.music, &b.target, &b.start_pose, &b.keyposes, &b.mask}) copy(*v);
}

Batch to_model_batch(const WindowBatch& raw, const model::StageModel& model, const StepOptions* training = nullptr) {
  const model::StageDims& dims = model.dims();
  if (raw.in_dim != dims.in_dim || raw.out_dim != dims.out)
    throw std::runtime_error("the cache's features (" + std::to_string(raw.in_dim) + " per step) do not fit stage " +
                             std::to_string(raw.stage) + " of the config (" + std::to_string(dims.in_dim) + ")");
  const model::ModelConfig& cfg = model.config();
  WindowBatch b = standardised(as_predicted(raw, cfg), model.norm);
  const auto& tc = cfg.training;
  const bool paired = training && tc.diversity > 0 && cfg.noise.dim > 0 && b.batch >= 2;
  if (paired) pair_rows(b);
  core::Rng rng(training ? training->noise_seed ^ 0x5c4ed5a3b1e5ull : 0);
  const GlobalRows rows(b, training ? *training : StepOptions{});
  if (training && b.stage == 2 && tc.key_noise > 0) jitter_key_poses(b, model.norm.key, float(tc.key_noise), rng, rows);
  Batch m;
  const int64_t B = b.batch, T = b.length;
  m.music = Tensor::from_vector(b.music, {B, T, b.in_dim});
  m.target = Tensor::from_vector(b.target, {B, T, kJoints, b.out_dim});
  std::vector<float> dec_in = decoder_input(b);
  bool padded = false;
  for (int i = 0; i < b.batch; ++i) {
    int n = 0;
    while (n < T && b.mask[size_t(i) * T + n] > 0) ++n;
    m.lengths.push_back(n);
    padded |= n < T;
  }
  if (!padded) m.lengths.clear();
  m.paired = paired;
  if (cfg.noise.dim > 0 && training) {  // validation (no training options) uses the zero code, the central dance
    m.noise = model::phrase_noise(rows.total, b.length, cfg.noise.dim, cfg.noise.phrase_steps,
                                  training->noise_seed ^ 0x6e6f697365ull);
    if (rows.total != b.batch) {  // this batch's rows of the global batch's codes
      std::vector<int64_t> mine(b.batch);
      for (int i = 0; i < b.batch; ++i) mine[i] = rows.first + i;
      m.noise = core::index_select(m.noise, 0, mine);
    }
  }
  const double share = tc.scheduled_sampling[b.stage - 1];
  if (training && share > 0) {
    core::NoGradGuard no_grad;
    const Tensor teacher = Tensor::from_vector(dec_in, {B, T, kJoints, dims.dec_in});
    const Tensor pred = model.forward(m.music, teacher, m.lengths, m.noise).fake;
    feed_back_predictions(dec_in, pred.data(), b, dims.dec_in, share, rng, rows);
  }
  m.dec_in = Tensor::from_vector(std::move(dec_in), {B, T, kJoints, dims.dec_in});
  return m;
}

std::vector<std::pair<std::string, Tensor>> named(const State& s, const std::vector<std::string>& names) {
  std::vector<std::pair<std::string, Tensor>> out;
  for (const auto& n : names) {
    auto it = s.find(n);
    if (it == s.end()) throw std::runtime_error("checkpoint lacks " + n);
    out.emplace_back(n, Tensor::from_vector(it->second.values, it->second.shape));
  }
  return out;
}

NamedArray to_array(const Tensor& t) { return {t.shape(), std::vector<float>(t.data(), t.data() + t.numel())}; }

}  // namespace

ModelTrainee::ModelTrainee(const model::ModelConfig& config, int stage, uint64_t seed)
    : model_(std::make_unique<model::StageModel>(config, stage, seed)), stage_(stage) {
  const core::AdamOptions o = adam_options(config);
  opt_g_ = std::make_unique<core::Adam>(model_->generator_params, o);
  opt_d_ = std::make_unique<core::Adam>(model_->discriminator_params, o);
}

Losses ModelTrainee::step(const WindowBatch& batch, float lr, const StepOptions& options) {
  opt_g_->set_lr(lr);
  opt_d_->set_lr(lr * float(model_->config().training.d_lr_scale));
  const StepLosses l = train_step(*model_, *opt_g_, *opt_d_, to_model_batch(batch, *model_, &options), options);
  return {l.loss_g, l.loss_d, l.loss_g_rec};
}

double ModelTrainee::reconstruction_error(const WindowBatch& raw) {
  core::NoGradGuard no_grad;
  const WindowBatch batch = as_predicted(raw, model_->config());  // the targets in the terms of the model's outputs
  const Batch m = to_model_batch(raw, *model_);
  Tensor fake = model_->forward(m.music, m.dec_in, m.lengths, m.noise).fake;
  model_->norm.output.restore(fake.data(), fake.numel() / model_->norm.output.channels());
  const int per = kJoints * batch.out_dim;
  double sum = 0, n = 0;
  for (size_t r = 0; r < batch.mask.size(); ++r) {
    if (!batch.mask[r]) continue;
    for (int k = 0; k < per; ++k) {
      const double e = double(fake.data()[r * per + k]) - batch.target[r * per + k];
      sum += e * e;
    }
    n += per;
  }
  return n ? sum / n : 0.0;
}

State ModelTrainee::state() const {
  State s;
  for (const auto* ps : {&model_->generator_params, &model_->discriminator_params})
    for (const auto& [name, t] : ps->items()) s[name] = to_array(t);
  for (const auto* opt : {opt_g_.get(), opt_d_.get()})
    for (const auto& [name, t] : opt->state()) s[name] = to_array(t);
  const std::string p = "s" + std::to_string(stage_) + ".";
  s[p + "adam_g.steps"] = {{1}, {static_cast<float>(opt_g_->steps())}};
  s[p + "adam_d.steps"] = {{1}, {static_cast<float>(opt_d_->steps())}};
  return s;
}

void ModelTrainee::gather_state(Ranks& ranks) {
  gather_moments(ranks, *opt_g_);
  gather_moments(ranks, *opt_d_);
}

void ModelTrainee::load_state(const State& s) {
  for (auto* ps : {&model_->generator_params, &model_->discriminator_params}) {
    std::map<std::string, Tensor> values;
    for (const auto& [name, t] : ps->items()) values[name] = named(s, {name})[0].second;
    ps->load(values);
  }
  const std::string p = "s" + std::to_string(stage_) + ".";
  auto restore = [&](core::Adam& opt, const std::string& key) {
    std::vector<std::string> names;
    for (const auto& [name, t] : opt.state()) names.push_back(name);
    const auto steps = named(s, {p + key})[0].second;
    opt.load_state(named(s, names), static_cast<int64_t>(steps.data()[0]));
  };
  restore(*opt_g_, "adam_g.steps");
  restore(*opt_d_, "adam_d.steps");
}

}  // namespace dancenet::train
