// The training loop on a stand-in trainee: losses fall, metrics/validation/checkpoints/plot
// are written, a resumed run equals an uninterrupted one bit for bit, a NaN loss stops the
// run and keeps the last good checkpoint, and runs refuse to clobber or mis-resume.
#include "dancenet/train/checkpoint.hpp"
#include "dancenet/train/loop.hpp"
#include "dancenet/train/metrics.hpp"
#include "train/fake_trainee.hpp"
#include "train/train_fixture.hpp"

#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace dancenet::train {
namespace {

namespace fs = std::filesystem;
using testing::FakeTrainee;

LoopOptions quiet(long steps) {
  LoopOptions o;
  o.steps = steps;
  o.batch_size = 3;
  o.seed = 5;
  o.log_every = 5;
  o.validate_every = 10;
  o.checkpoint_every = 10;
  o.schedule = {0.01, 0.1, {30}};
  o.progress = data::Progress::Mode::kSilent;
  return o;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(Loop, LossFallsAndEverythingIsWritten) {
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  const data::Cache cache = data::Cache::open(testing::fake_cache(dir));
  FakeTrainee s1(1, 52, 168);
  TrainingRun run(dir + "/run", cache, quiet(40), {{"config", {{"name", "fake"}}}});
  run.run({1}, {{1, &s1}}, false);
  EXPECT_EQ(run.steps_done(1), 40);
  const auto lines = MetricsLog::read(run.files().metrics);
  std::vector<nlohmann::json> train, test;
  for (const auto& l : lines) (l.value("split", "") == "test" ? test : train).push_back(l);
  ASSERT_EQ(train.size(), 8u);
  ASSERT_EQ(test.size(), 4u);
  for (const char* key : {"step", "stage", "loss_g", "loss_d", "loss_rec", "lr", "time_s"})
    EXPECT_TRUE(train[0].contains(key)) << key;
  EXPECT_EQ(train.back()["step"], 40);
  EXPECT_FLOAT_EQ(train.back()["lr"].get<float>(), 0.001f);  // past the milestone
  EXPECT_LT(train.back()["loss_rec"].get<double>(), 0.7 * train.front()["loss_rec"].get<double>());
  EXPECT_LT(test.back()["rec_error"].get<double>(), test.front()["rec_error"].get<double>());
  EXPECT_GT(test.back()["baseline_rec_error"].get<double>(), 0.0);
  const Checkpoint c = load_checkpoint(run.files().checkpoint);
  EXPECT_EQ(c.meta["progress"]["1"], 40);
  EXPECT_EQ(c.meta["config"]["name"], "fake");
  EXPECT_EQ(c.state.at("s1.fake.w").values, s1.weights());
  const std::string svg = read_text(run.files().plot);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  EXPECT_NE(svg.find("stage 1"), std::string::npos);
}

TEST(Loop, AdversarialWeightRampsUpAndClippingIsPassedOn) {
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  const data::Cache cache = data::Cache::open(testing::fake_cache(dir));
  FakeTrainee s1(1, 52, 168);
  LoopOptions o = quiet(12);
  o.adv_weight = {0.5, 0.5};
  o.adv_warmup_steps = 8;
  o.grad_clip = 2.5;
  TrainingRun(dir + "/run", cache, o, {}).run({1}, {{1, &s1}}, false);
  ASSERT_EQ(s1.options.size(), 12u);
  for (int k = 0; k < 12; ++k) {
    EXPECT_FLOAT_EQ(s1.options[k].adv_weight, k < 8 ? 0.5f * k / 8.0f : 0.5f) << "step " << k;
    EXPECT_EQ(s1.options[k].grad_clip, 2.5);
  }
}

TEST(Loop, ResumeIsBitIdenticalToOneRun) {
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  const data::Cache cache = data::Cache::open(testing::fake_cache(dir));
  // One go: both stages, 20 steps each.
  FakeTrainee a1(1, 52, 168), a2(2, 208, 1344);
  TrainingRun(dir + "/one", cache, quiet(20), {}).run({1, 2}, {{1, &a1}, {2, &a2}}, false);
  // Interrupted: 10 steps, then a fresh process resumes to 20 (stage 1 then stage 2).
  {
    FakeTrainee b1(1, 52, 168), b2(2, 208, 1344);
    TrainingRun(dir + "/two", cache, quiet(10), {}).run({1, 2}, {{1, &b1}, {2, &b2}}, false);
  }
  FakeTrainee c1(1, 52, 168), c2(2, 208, 1344);
  TrainingRun again(dir + "/two", cache, quiet(20), {});
  again.run({1, 2}, {{1, &c1}, {2, &c2}}, true);
  EXPECT_EQ(c1.weights(), a1.weights());
  EXPECT_EQ(c2.weights(), a2.weights());
  const Checkpoint one = load_checkpoint(dir + "/one/checkpoint.safetensors");
  const Checkpoint two = load_checkpoint(dir + "/two/checkpoint.safetensors");
  EXPECT_EQ(one.state, two.state);
  // The resumed log holds every step once and the same losses as the single run's (in
  // another order: the first invocation trained both stages to 10 steps).
  auto losses = [](const std::string& path) {
    std::vector<std::tuple<int, long, double>> out;
    for (const auto& l : MetricsLog::read(path))
      if (!l.contains("split")) out.emplace_back(l["stage"], l["step"], l["loss_rec"]);
    std::sort(out.begin(), out.end());
    return out;
  };
  EXPECT_EQ(losses(dir + "/one/metrics.jsonl"), losses(dir + "/two/metrics.jsonl"));
}

TEST(Loop, NanLossStopsAndKeepsTheLastGoodCheckpoint) {
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  const data::Cache cache = data::Cache::open(testing::fake_cache(dir));
  FakeTrainee s1(1, 52, 168);
  s1.nan_at = 14;  // the 15th step
  TrainingRun run(dir + "/run", cache, quiet(40), {});
  try {
    run.run({1}, {{1, &s1}}, false);
    FAIL() << "a NaN loss did not stop the run";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("step 15"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not finite"), std::string::npos) << msg;
    EXPECT_NE(msg.find("checkpoint.safetensors"), std::string::npos) << msg;
  }
  EXPECT_EQ(load_checkpoint(run.files().checkpoint).meta["progress"]["1"], 10);
  EXPECT_TRUE(fs::exists(run.files().plot));
  // And the run resumes from it.
  FakeTrainee again(1, 52, 168);
  TrainingRun resumed(dir + "/run", cache, quiet(20), {});
  resumed.run({1}, {{1, &again}}, true);
  EXPECT_EQ(resumed.steps_done(1), 20);
}

TEST(Loop, RefusesToClobberOrMisResume) {
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  const data::Cache cache = data::Cache::open(testing::fake_cache(dir));
  FakeTrainee s1(1, 52, 168);
  EXPECT_THROW(TrainingRun(dir + "/run", cache, quiet(5), {}).run({1}, {{1, &s1}}, true), std::runtime_error);
  TrainingRun(dir + "/run", cache, quiet(5), {}).run({1}, {{1, &s1}}, false);
  EXPECT_THROW(TrainingRun(dir + "/run", cache, quiet(5), {}).run({1}, {{1, &s1}}, false), std::runtime_error);
  LoopOptions other = quiet(10);
  other.batch_size = 4;
  EXPECT_THROW(TrainingRun(dir + "/run", cache, other, {}).run({1}, {{1, &s1}}, true), std::runtime_error);
}

TEST(Checkpoint, RoundTripAndBrokenFiles) {
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  Checkpoint c;
  c.state["s1.a"] = {{2, 3}, {1, 2, 3, 4, 5, 6}};
  c.state["s1.b"] = {{1}, {-0.5f}};
  c.meta = {{"config", {{"name", "tiny"}, {"lr", 0.5}}}, {"note", "hello"}};
  const std::string path = dir + "/c.safetensors";
  save_checkpoint(path, c);
  const Checkpoint r = load_checkpoint(path);
  EXPECT_EQ(r.state, c.state);
  EXPECT_EQ(r.meta["config"]["name"], "tiny");
  EXPECT_EQ(r.meta["note"], "hello");
  std::string bytes = read_text(path);
  std::ofstream(dir + "/t.safetensors", std::ios::binary).write(bytes.data(), bytes.size() - 5);
  EXPECT_THROW(load_checkpoint(dir + "/t.safetensors"), std::runtime_error);
  std::ofstream(dir + "/e.safetensors", std::ios::binary);
  EXPECT_THROW(load_checkpoint(dir + "/e.safetensors"), std::runtime_error);
  EXPECT_THROW(load_checkpoint(dir + "/absent"), std::runtime_error);
}

TEST(Metrics, TruncateKeepsEarlierStagesAndStepsAndSkipsTornLines) {
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  const std::string path = dir + "/m.jsonl";
  {
    MetricsLog log(path);
    for (int stage = 1; stage <= 2; ++stage)
      for (int step = 5; step <= 20; step += 5) log.append({{"stage", stage}, {"step", step}});
  }
  std::ofstream(path, std::ios::app) << "{\"stage\": 2, \"st";  // torn by a kill
  EXPECT_EQ(MetricsLog::read(path).size(), 8u);
  MetricsLog::truncate_after(path, {{1, 15}, {2, 10}});
  const auto kept = MetricsLog::read(path);
  ASSERT_EQ(kept.size(), 5u);
  EXPECT_EQ(kept[2]["step"], 15);
  EXPECT_EQ(kept.back()["stage"], 2);
  EXPECT_EQ(kept.back()["step"], 10);
}

}  // namespace
}  // namespace dancenet::train
