// End to end on the real model: a few synthetic songs → prepare → tiny-config training of
// both stages for a few dozen steps; the reconstruction loss must fall, and the command
// line must produce the run folder and resume it.
#include "dancenet/model/config.hpp"
#include "dancenet/train/loop.hpp"
#include "dancenet/train/metrics.hpp"
#include "dancenet/train/model_trainee.hpp"
#include "train/train_fixture.hpp"

#include "common/command.hpp"
#include "common/one_line.hpp"
#include "common/synth_corpus.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

namespace dancenet::train {
namespace {

namespace fs = std::filesystem;

// Four 12-second synthetic songs, prepared into windows of 16 beats with the paper's curve
// fit (made once).
const test::SynthCorpus& corpus() {
  return test::synth_corpus({4, 12, 5}, test::SynthPrepare{{16, 8}, 0.25, motion::FitMethod::kPaper});
}
const std::string& tiny_cache() { return corpus().cache; }

std::string tiny_config() { return std::string(DANCENET_SOURCE_DIR) + "/configs/tiny.json"; }

// Losses per stage from a run's metrics: training reconstruction means and test errors.
struct StageCurves {
  std::vector<double> rec, test;
};
StageCurves curves(const std::string& metrics, int stage) {
  StageCurves c;
  for (const auto& l : MetricsLog::read(metrics)) {
    if (l["stage"] != stage) continue;
    if (l.contains("split")) {
      c.test.push_back(l["rec_error"]);
      EXPECT_GT(l["baseline_rec_error"].get<double>(), 0.0);
    } else {
      c.rec.push_back(l["loss_rec"]);
      EXPECT_TRUE(std::isfinite(l["loss_g"].get<double>()));
      EXPECT_TRUE(std::isfinite(l["loss_d"].get<double>()));
    }
  }
  return c;
}

LoopOptions e2e_options(double lr) {
  LoopOptions o;
  o.steps = 40;
  o.batch_size = 4;
  o.log_every = 5;
  o.validate_every = 20;
  o.checkpoint_every = 40;
  o.schedule = {lr, 0.1, {}};
  o.progress = data::Progress::Mode::kSilent;
  return o;
}

TEST(EndToEnd, TinyModelLossFallsOnBothStages) {
  const data::Cache cache = data::Cache::open(tiny_cache());
  const model::ModelConfig cfg = model::ModelConfig::load(tiny_config());
  // Stage 1 at a higher rate than the paper's so a few dozen steps halve the error; stage 2
  // at the paper's 2e-4 (faster rates let its discriminator win within these steps, and
  // the adversarial term then pushes the reconstruction back up).
  ModelTrainee s1(cfg, 1, 1), s2(cfg, 2, 2);
  const test::TempDir dir1, dir2;
  TrainingRun run1(dir1.path(), cache, e2e_options(2e-3), {{"config", cfg.json}});
  run1.run({1}, {{1, &s1}}, false);
  TrainingRun run2(dir2.path(), cache, e2e_options(2e-4), {{"config", cfg.json}});
  run2.run({2}, {{2, &s2}}, false);
  const StageCurves c1 = curves(run1.files().metrics, 1), c2 = curves(run2.files().metrics, 2);
  ASSERT_EQ(c1.rec.size(), 8u);
  ASSERT_EQ(c2.rec.size(), 8u);
  EXPECT_LT(c1.rec.back(), 0.5 * c1.rec.front());
  EXPECT_LT(c2.rec.back(), 0.85 * c2.rec.front());
  ASSERT_EQ(c1.test.size(), 2u);
  EXPECT_LT(c1.test.back(), c1.test.front());
  ASSERT_EQ(c2.test.size(), 2u);
  EXPECT_TRUE(fs::exists(run1.files().plot));
}

TEST(EndToEnd, TheNormalisationComesFromTheTrainingSplit) {
  const data::Cache cache = data::Cache::open(tiny_cache());
  const model::StageNorm n1 = stage_norm(cache, 1), n2 = stage_norm(cache, 2);
  const data::Stats keys = cache.stats("key_poses");
  ASSERT_EQ(n1.output.channels(), data::kPoseDim);
  ASSERT_EQ(n2.output.channels(), data::kCurveDim);
  EXPECT_EQ(n2.key.mean, n1.output.mean);
  for (int c = 0; c < data::kPoseDim; ++c) {
    EXPECT_NEAR(n1.output.mean[c], keys.mean[c], 1e-4) << c;
    if (keys.std[c] >= 1e-3f && keys.std[c] != 1.0f) EXPECT_NEAR(n1.output.std[c], keys.std[c], 1e-3 * keys.std[c]) << c;
  }
}

TEST(EndToEnd, TheDiversityTermRewardsOutputsThatDependOnTheCode) {
  // Two identical trainees on one batch, one with the mode-seeking weight: its generator
  // loss is lower by w·tanh(|Δout| / |Δz|) > 0, because different codes give different poses.
  const data::Cache cache = data::Cache::open(tiny_cache());
  model::ModelConfig cfg = model::ModelConfig::load(tiny_config());
  cfg.noise.dim = 4;
  const auto windows = split_windows(cache, data::Split::kTrain);
  const std::vector<int> rows = {0, 1, 2, 3};
  const WindowBatch b = make_batch(cache, FeatureNorm::from_cache(cache), 1, windows, rows);
  StepOptions so;
  so.noise_seed = 5;
  cfg.training.diversity = 1e-9;
  ModelTrainee faint(cfg, 1, 4);
  cfg.training.diversity = 1.0;
  ModelTrainee strong(cfg, 1, 4);
  const double lf = faint.step(b, 1e-3f, so).loss_g, ls = strong.step(b, 1e-3f, so).loss_g;
  EXPECT_LT(ls, lf - 1e-4);
  EXPECT_GT(ls, lf - 1.0 - 1e-6);  // tanh saturates at 1
}

TEST(EndToEnd, ModelResumeIsBitIdentical) {
  const data::Cache cache = data::Cache::open(tiny_cache());
  const model::ModelConfig cfg = model::ModelConfig::load(tiny_config());
  LoopOptions o;
  o.batch_size = 2;
  o.progress = data::Progress::Mode::kSilent;
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  o.steps = 6;
  ModelTrainee a(cfg, 1, 3);
  TrainingRun(dir + "/one", cache, o, {}).run({1}, {{1, &a}}, false);
  o.steps = 3;
  {
    ModelTrainee b(cfg, 1, 3);
    TrainingRun(dir + "/two", cache, o, {}).run({1}, {{1, &b}}, false);
  }
  o.steps = 6;
  ModelTrainee c(cfg, 1, 3);
  TrainingRun(dir + "/two", cache, o, {}).run({1}, {{1, &c}}, true);
  EXPECT_EQ(a.state(), c.state());
}

TEST(EndToEnd, ANonFiniteLossLeavesTheWeightsAndSkipsTheUpdate) {
  // A NaN in the targets makes both losses NaN: the step reports it and changes nothing,
  // so the NaN guard of the loop stops on weights that are still the last good ones.
  const data::Cache cache = data::Cache::open(tiny_cache());
  const model::ModelConfig cfg = model::ModelConfig::load(tiny_config());
  const auto windows = split_windows(cache, data::Split::kTrain);
  const std::vector<int> rows = {0, 1};
  WindowBatch b = make_batch(cache, FeatureNorm::from_cache(cache), 1, windows, rows);
  ModelTrainee t(cfg, 1, 4);
  StepOptions clipped;
  clipped.grad_clip = 0.5;
  const Losses good = t.step(b, 1e-3f, clipped);
  EXPECT_TRUE(std::isfinite(good.loss_g) && std::isfinite(good.loss_d));
  const State before = t.state();
  b.target[3] = std::numeric_limits<float>::quiet_NaN();
  const Losses bad = t.step(b, 1e-3f, clipped);
  EXPECT_FALSE(std::isfinite(bad.loss_g) && std::isfinite(bad.loss_d));
  EXPECT_EQ(t.state(), before);
}

TEST(EndToEnd, CommandLineTrainsResumesAndReportsBadInput) {
  using test::run_dancenet;
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  const std::string common = "train --config " + tiny_config() + " --data " + tiny_cache() + " --out " + dir +
                             "/run --batch-size 2 --log-every 2 --validate-every 4 --checkpoint-every 4";
  const test::CommandResult first = run_dancenet(common + " --stage 1 --steps 4");
  ASSERT_EQ(first.status, 0) << first;
  EXPECT_TRUE(fs::exists(dir + "/run/checkpoint.safetensors"));
  EXPECT_TRUE(fs::exists(dir + "/run/loss_curve.svg"));
  // Without --resume the run folder is protected; with it, training goes on to 6 steps.
  EXPECT_NE(run_dancenet(common + " --stage 1 --steps 6").status, 0);
  const test::CommandResult resumed = run_dancenet(common + " --stage 1 --steps 6 --resume");
  ASSERT_EQ(resumed.status, 0) << resumed;
  long last = 0;
  for (const auto& l : MetricsLog::read(dir + "/run/metrics.jsonl"))
    if (!l.contains("split")) last = l["step"];
  EXPECT_EQ(last, 6);
  // Stage 2 on top, then the model scored by `eval` with the nearest-style check.
  const test::CommandResult second = run_dancenet(common + " --stage 2 --steps 2 --resume");
  ASSERT_EQ(second.status, 0) << second;
  const std::string& vocabulary = corpus().vocabulary;
  const std::string eval = "eval --model " + dir + "/run/model.safetensors --data " + tiny_cache();
  const test::CommandResult scored = run_dancenet(eval + " --split train --vocabulary " + vocabulary + " --json");
  ASSERT_EQ(scored.status, 0) << scored;
  const auto j = nlohmann::json::parse(scored.out);
  EXPECT_EQ(j["style_accuracy"]["songs"], 3);
  EXPECT_EQ(j["style_accuracy"]["ground_truth"], 1.0);
  EXPECT_GE(j["style_accuracy"]["generated"].get<double>(), 0.0);
  const test::CommandResult no_vocabulary = run_dancenet(eval + " --vocabulary /nonexistent.json");
  EXPECT_NE(no_vocabulary.status, 0);  // CLI11's option error: exit status 105, a line pointing to --help
  EXPECT_NE(no_vocabulary.err.find("/nonexistent.json"), std::string::npos) << no_vocabulary;
  EXPECT_TRUE(test::fails_with_one_clear_line(
      run_dancenet("train --config " + tiny_config() + " --data /nonexistent.cache --out " + dir + "/x"),
      "dancenet: /nonexistent.cache"));
}

}  // namespace
}  // namespace dancenet::train
