// The training loop (see loop.hpp).
#include "dancenet/train/loop.hpp"

#include "dancenet/data/windows.hpp"
#include "dancenet/train/batch.hpp"
#include "dancenet/train/checkpoint.hpp"
#include "dancenet/train/metrics.hpp"
#include "dancenet/train/order.hpp"
#include "dancenet/train/plot.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <stdexcept>

namespace dancenet::train {

namespace fs = std::filesystem;
using nlohmann::json;

RunFiles::RunFiles(const std::string& rundir)
    : dir(rundir),
      checkpoint((fs::path(rundir) / "checkpoint.safetensors").string()),
      metrics((fs::path(rundir) / "metrics.jsonl").string()),
      plot((fs::path(rundir) / "loss_curve.svg").string()) {}

TrainingRun::TrainingRun(std::string rundir, const data::Cache& cache, LoopOptions options, json meta)
    : files_(rundir), cache_(cache), opt_(std::move(options)), ranks_(opt_.ranks ? opt_.ranks : &single_),
      meta_(std::move(meta)) {
  if (opt_.steps < 0) throw std::runtime_error("--steps must not be negative");
  if (opt_.batch_size < 1) throw std::runtime_error("batch size must be at least 1");
  if (opt_.log_every < 1 || opt_.validate_every < 1 || opt_.checkpoint_every < 1)
    throw std::runtime_error("log/validate/checkpoint intervals must be at least 1 step");
}

TrainingRun::~TrainingRun() = default;

long TrainingRun::steps_done(int stage) const {
  auto it = done_.find(stage);
  return it == done_.end() ? 0 : it->second;
}

double TrainingRun::elapsed() const {
  return time_offset_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void TrainingRun::save(const std::map<int, Trainee*>& trainees) {
  for (auto& [stage, t] : trainees) t->gather_state(*ranks_);  // on every rank: a collective
  if (!lead()) return;
  Checkpoint c;
  c.state = carried_;
  for (auto& [stage, t] : trainees) {
    if (!steps_done(stage)) continue;
    for (auto& [name, a] : t->state()) c.state[name] = a;
  }
  c.meta = meta_;
  json progress = json::object();
  for (auto& [stage, n] : done_) progress[std::to_string(stage)] = n;
  c.meta["progress"] = progress;
  c.meta["elapsed_s"] = elapsed();
  c.meta["seed"] = opt_.seed;
  c.meta["batch_size"] = opt_.batch_size;
  save_checkpoint(files_.checkpoint, c);
}

namespace {

// The first `limit` bytes of a file hashed (FNV-1a, continued chunk by chunk); an unreadable
// file hashes as empty.
uint64_t file_hash(const std::string& path, size_t limit = SIZE_MAX) {
  std::ifstream in(path, std::ios::binary);
  uint64_t h = data::fnv1a64(nullptr, 0);
  std::vector<char> buf(1 << 16);
  for (size_t read = 0; in && read < limit;) {
    in.read(buf.data(), std::streamsize(std::min(buf.size(), limit - read)));
    h = data::fnv1a64(buf.data(), size_t(in.gcount()), h);
    read += size_t(in.gcount());
  }
  return h;
}

}  // namespace

// Ranks that would train different runs (another config, options, data or program) would
// sum gradients that do not belong together: each rank hashes what determines its run and
// every rank compares with rank 0's.
void TrainingRun::require_same_run_on_every_rank() const {
  if (ranks_->size() == 1) return;
  const json what = {{"meta", meta_},
                     {"options", {opt_.steps, opt_.batch_size, opt_.seed, opt_.log_every, opt_.validate_every,
                                  opt_.checkpoint_every, opt_.grad_clip, opt_.adv_warmup_steps}},
                     {"cache", cache_.header()},
                     // The data section's hash is in the cache's first 40 bytes (cache.hpp).
                     {"cache_hash", file_hash(cache_.path(), 40)},
                     {"program", file_hash("/proc/self/exe")}};
  const std::string mine = std::to_string(data::fnv1a64(what.dump().data(), what.dump().size()));
  std::string lead_hash = mine;
  ranks_->broadcast(lead_hash);
  double differ = lead_hash != mine;
  ranks_->sum(std::span<double>(&differ, 1));
  if (differ > 0)
    throw AllRanksError(std::to_string(int(differ)) + " of " + std::to_string(ranks_->size()) +
                        " ranks do not train the same run as rank 0 (a different config, options, data cache or "
                        "dancenet build); start every rank with the same command, data and program");
}

void TrainingRun::run(const std::vector<int>& stages, const std::map<int, Trainee*>& trainees, bool resume,
                      const ExtraValidation& extra) {
  for (int s : stages)
    if (!trainees.count(s) || !trainees.at(s)) throw std::runtime_error("no trainee for stage " + std::to_string(s));
  trainees_ = trainees;
  if (lead()) fs::create_directories(files_.dir);
  if (resume) {
    if (!fs::exists(files_.checkpoint))
      throw std::runtime_error(files_.checkpoint + ": no checkpoint to resume from");
    Checkpoint c = load_checkpoint(files_.checkpoint);
    if (c.meta.value("seed", opt_.seed) != opt_.seed || c.meta.value("batch_size", opt_.batch_size) != opt_.batch_size)
      throw std::runtime_error(files_.checkpoint + ": the run used a different seed or batch size; resuming with "
                               "other values would not continue the same run");
    const json progress = c.meta.value("progress", json::object());
    for (auto& [k, v] : progress.items()) done_[std::stoi(k)] = v.get<long>();
    time_offset_ = c.meta.value("elapsed_s", 0.0);
    for (auto& [stage, t] : trainees)
      if (steps_done(stage)) t->load_state(c.state);
    carried_ = std::move(c.state);
    // The log must continue from the checkpoint, not from steps trained after it.
    if (lead() && fs::exists(files_.metrics)) MetricsLog::truncate_after(files_.metrics, done_);
  } else if (fs::exists(files_.checkpoint)) {
    throw std::runtime_error(files_.dir + ": already holds a run (checkpoint.safetensors); use --resume or another folder");
  } else if (lead() && fs::exists(files_.metrics)) {
    fs::remove(files_.metrics);
  }
  // After every rank has read the checkpoint: rank 0 writes the next one only after a step,
  // which needs every rank.
  require_same_run_on_every_rank();
  start_ = std::chrono::steady_clock::now();
  if (lead()) log_ = std::make_unique<MetricsLog>(files_.metrics);
  auto finish = [&] {
    if (!lead()) return;
    log_.reset();
    write_loss_curve(files_.metrics, files_.plot);
  };
  try {
    for (int s : stages) train_stage(s, *trainees.at(s), extra);
  } catch (...) {
    finish();
    throw;
  }
  finish();
}

json TrainingRun::validate(int stage, Trainee& trainee, const ExtraValidation& extra) {
  const auto windows = split_windows(cache_, data::Split::kTest);
  json line = {{"step", steps_done(stage)}, {"stage", stage}, {"split", "test"}, {"time_s", elapsed()}};
  if (windows.empty()) {
    line["note"] = "no test windows";
    return line;
  }
  const FeatureNorm norm = FeatureNorm::from_cache(cache_);
  const data::Stats mean = cache_.stats(stage == 1 ? "key_poses" : "curves");
  // Batch k is validated by rank k mod ranks; the sums are gathered.
  double sums[3] = {0, 0, 0};  // error, baseline error, entries
  double &err = sums[0], &base = sums[1], &count = sums[2];
  for (size_t i = size_t(ranks_->rank()) * opt_.batch_size; i < windows.size();
       i += size_t(ranks_->size()) * opt_.batch_size) {
    std::vector<int> idx(std::min<size_t>(opt_.batch_size, windows.size() - i));
    std::iota(idx.begin(), idx.end(), static_cast<int>(i));
    const WindowBatch b = make_batch(cache_, norm, stage, windows, idx);
    const int per = data::kJoints * b.out_dim;
    double valid = 0;
    for (size_t r = 0; r < b.mask.size(); ++r) {
      if (!b.mask[r]) continue;
      valid += per;
      for (int k = 0; k < per; ++k) base += std::pow(b.target[r * per + k] - mean.mean[k], 2);
    }
    err += trainee.reconstruction_error(b) * valid;
    count += valid;
  }
  ranks_->sum(sums);
  line["rec_error"] = err / count;
  line["baseline_rec_error"] = base / count;
  if (extra && lead()) {
    const json figures = extra(stage, trainee);  // named: items() of a temporary would dangle in the loop
    for (auto& [k, v] : figures.items()) line[k] = v;
  }
  return line;
}

void TrainingRun::train_stage(int stage, Trainee& trainee, const ExtraValidation& extra) {
  const auto windows = split_windows(cache_, data::Split::kTrain);
  const FeatureNorm norm = FeatureNorm::from_cache(cache_);
  const DataOrder order(static_cast<int>(windows.size()), opt_.batch_size, opt_.seed, stage);
  const RowSlice rows = row_slice(opt_.batch_size, ranks_->rank(), ranks_->size());
  const long first = steps_done(stage);
  data::Progress progress("train stage " + std::to_string(stage), opt_.steps, stderr,
                          lead() ? opt_.progress : data::Progress::Mode::kSilent, opt_.line_interval_s);
  progress.rebase(first);
  Losses sum;
  int in_sum = 0;
  char detail[160] = "";
  for (long step = first; step < opt_.steps; ++step) {
    const std::vector<int> idx = order.batch_at(step);
    const std::span<const int> mine(idx.data() + rows.first, rows.count);
    const WindowBatch batch = make_batch(cache_, norm, stage, windows, mine);
    const float lr = static_cast<float>(opt_.schedule.lr_at(step));
    StepOptions so;
    so.grad_clip = opt_.grad_clip;
    so.adv_weight = float(opt_.adv_weight[stage - 1]);
    uint64_t mix = opt_.seed ^ (uint64_t(stage) << 56) ^ uint64_t(step);
    so.noise_seed = splitmix64(mix);  // a function of (seed, stage, step): resume sees the same draws
    if (ranks_->size() > 1) {
      long steps_all = 0, steps_mine = 0;
      for (int k = 0; k < opt_.batch_size; ++k) {
        const int n = valid_steps(windows[idx[k]], stage);
        steps_all += n;
        if (k >= rows.first && k < rows.first + rows.count) steps_mine += n;
      }
      so.rows = rows;
      so.ranks = ranks_;
      so.row_share = double(rows.count) / opt_.batch_size;
      so.step_share = double(steps_mine) / double(steps_all);
    }
    if (step < opt_.adv_warmup_steps) so.adv_weight *= float(step) / float(opt_.adv_warmup_steps);
    const Losses l = trainee.step(batch, lr, so);
    if (!std::isfinite(l.loss_g) || !std::isfinite(l.loss_d) || !std::isfinite(l.loss_rec)) {
      progress.finish(detail);
      const bool saved = std::filesystem::exists(files_.checkpoint);
      throw AllRanksError("stage " + std::to_string(stage) + " step " + std::to_string(step + 1) +
                               ": loss is not finite (loss_g " + std::to_string(l.loss_g) + ", loss_d " +
                               std::to_string(l.loss_d) + "); training stopped. " +
                               (saved ? "The last good checkpoint is " + files_.checkpoint + " (stage " +
                                            std::to_string(stage) + " step " + std::to_string(steps_done(stage)) + ")"
                                      : std::string("No checkpoint was written yet")) +
                               "; try a lower learning rate or --resume from it");
    }
    done_[stage] = step + 1;
    sum.loss_g += l.loss_g, sum.loss_d += l.loss_d, sum.loss_rec += l.loss_rec, ++in_sum;
    const bool last = step + 1 == opt_.steps;
    if (((step + 1) % opt_.log_every == 0 || last) && lead()) {
      log_->append({{"step", step + 1},
                    {"stage", stage},
                    {"loss_g", sum.loss_g / in_sum},
                    {"loss_d", sum.loss_d / in_sum},
                    {"loss_rec", sum.loss_rec / in_sum},
                    {"lr", lr},
                    {"time_s", elapsed()}});
      std::snprintf(detail, sizeof detail, "loss_g %.4g  loss_d %.4g  rec %.4g  lr %.3g", sum.loss_g / in_sum,
                    sum.loss_d / in_sum, sum.loss_rec / in_sum, lr);
      sum = {};
      in_sum = 0;
    }
    if ((step + 1) % opt_.validate_every == 0 || last) {
      const json line = validate(stage, trainee, extra);  // on every rank: each validates its share
      if (lead()) log_->append(line);
    }
    if ((step + 1) % opt_.checkpoint_every == 0 || last) save(trainees_);
    progress.update(step + 1, detail);
  }
  if (first >= opt_.steps) save(trainees_);  // nothing to do: still leave a consistent checkpoint
  progress.finish(detail);
}

}  // namespace dancenet::train
