// Validation on free-running dances (generate/validation.hpp) on a small synthetic cache with
// the tiny config: the ground truth scored as if generated gets ratios of 1 and the ground
// truth's own figures, a model with constant outputs gets no key-pose variance, the dance
// metrics are eval::evaluate's, every figure of both stages is there and finite, and `dancenet
// train` logs them (and their points in the plot) unless --free-validation off.
#include "common/command.hpp"
#include "common/files.hpp"
#include "common/one_line.hpp"
#include "common/synth_corpus.hpp"
#include "common/temp_dir.hpp"

#include "dancenet/eval/evaluate.hpp"
#include "dancenet/eval/from_motion.hpp"
#include "dancenet/generate/cache_song.hpp"
#include "dancenet/generate/validation.hpp"
#include "dancenet/model/config.hpp"
#include "dancenet/train/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace dancenet::generate {
namespace {

// Six 8-second synthetic songs, half of them held out, in windows of 16 beats (made once).
const test::SynthCorpus& corpus() { return test::synth_corpus({6, 8, 7}, test::SynthPrepare{{16, 8}, 0.5}); }
const std::string& cache_path() { return corpus().cache; }
const std::string& vocabulary_path() { return corpus().vocabulary; }
std::string tiny_config() { return std::string(DANCENET_SOURCE_DIR) + "/configs/tiny.json"; }

// The figure `key` of `j`, which must be a finite number.
double finite_figure(const nlohmann::json& j, const std::string& key) {
  EXPECT_TRUE(j.contains(key) && j[key].is_number()) << key << " in " << j.dump();
  const double v = j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
  EXPECT_TRUE(std::isfinite(v)) << key << " in " << j.dump();
  return v;
}

const std::vector<std::string> kDanceFigures = {"speed_mps", "stops_per_s", "pose_var_m2", "distinct_key_poses",
                                                "planted_ankle_speed_mps", "beat_align", "BC", "PFC", "PVar"};

TEST(FreeValidation, GroundTruthScoredAsGeneratedMatchesItself) {
  const data::Cache cache = data::Cache::open(cache_path());
  FreeValidation v(cache, eval::read_style_vocabulary(vocabulary_path()), vocabulary_path());
  ASSERT_GE(v.songs().size(), 2u);
  std::vector<std::vector<float>> keys;
  std::vector<motion::Motion> dances;
  for (const data::SongView& s : v.songs()) {
    keys.emplace_back(s.key_poses, s.key_poses + size_t(s.beats) * data::kPoseDim);
    dances.push_back(ground_truth_dance(s));
  }
  const nlohmann::json k = v.key_pose_figures(keys, "free.");
  EXPECT_DOUBLE_EQ(finite_figure(k, "free.kp_var_ratio"), 1.0);
  EXPECT_GT(finite_figure(k, "gt.kp_var_m2"), 1e-4);  // the synthetic dances do change pose
  EXPECT_DOUBLE_EQ(finite_figure(k, "free.distinct_key_poses"), finite_figure(k, "gt.distinct_key_poses"));

  const nlohmann::json d = v.dance_figures(dances, "e2e.", true);
  EXPECT_DOUBLE_EQ(finite_figure(d, "e2e.pose_var_ratio"), 1.0);
  for (const std::string& f : kDanceFigures)
    EXPECT_DOUBLE_EQ(finite_figure(d, "e2e." + f), finite_figure(d, "gt." + f)) << f;
  EXPECT_NEAR(finite_figure(d, "e2e.FID_k"), 0.0, 1e-6);
  EXPECT_FALSE(d.contains("gt.FID_k"));  // 0 by definition
  EXPECT_DOUBLE_EQ(finite_figure(d, "e2e.style_accuracy"), finite_figure(d, "gt.style_accuracy"));
  EXPECT_GT(d["gt.style_accuracy"].get<double>(), 0.5);
}

TEST(FreeValidation, AModelWithConstantOutputsHasNoKeyPoseVariance) {
  const data::Cache cache = data::Cache::open(cache_path());
  const model::ModelConfig cfg = model::ModelConfig::load(tiny_config());
  model::StageModel s1(cfg, 1, 3);
  for (auto [name, weights] : s1.generator_params.items()) std::fill(weights.data(), weights.data() + weights.numel(), 0.0f);
  FreeValidation v(cache);
  const nlohmann::json j = v.figures(1, &s1, nullptr);
  EXPECT_NEAR(finite_figure(j, "free.kp_var_ratio"), 0.0, 1e-9);
  EXPECT_NEAR(finite_figure(j, "free.kp_var_m2"), 0.0, 1e-12);
  EXPECT_GT(finite_figure(j, "gt.kp_var_m2"), 1e-4);
  // One pose on every beat: a single cluster, 1 / beats of the song.
  EXPECT_LT(finite_figure(j, "free.distinct_key_poses"), 0.1);
  EXPECT_GT(finite_figure(j, "gt.distinct_key_poses"), 0.2);
  EXPECT_GE(finite_figure(j, "free.time_s"), 0.0);
  EXPECT_FALSE(j.contains("e2e.pose_var_ratio")) << "no end-to-end dance without stage 2";
}

TEST(FreeValidation, EveryFigureOfBothStagesIsThereAndFinite) {
  const data::Cache cache = data::Cache::open(cache_path());
  const model::ModelConfig cfg = model::ModelConfig::load(tiny_config());
  const model::StageModel s1(cfg, 1, 1), s2(cfg, 2, 2);
  FreeValidation v(cache, eval::read_style_vocabulary(vocabulary_path()), vocabulary_path());
  const nlohmann::json stage2 = v.figures(2, nullptr, &s2);
  for (const std::string& f : kDanceFigures) {
    finite_figure(stage2, "free." + f);
    finite_figure(stage2, "gt." + f);
  }
  finite_figure(stage2, "free.FID_k");
  finite_figure(stage2, "free.pose_var_ratio");
  EXPECT_FALSE(stage2.contains("free.style_accuracy")) << "style needs the end-to-end dance's key poses";
  EXPECT_FALSE(stage2.contains("e2e.BC"));

  const nlohmann::json both = v.figures(2, &s1, &s2);
  for (const std::string& f : kDanceFigures) finite_figure(both, "e2e." + f);
  finite_figure(both, "e2e.FID_k");
  finite_figure(both, "e2e.pose_var_ratio");
  const double style = finite_figure(both, "e2e.style_accuracy");
  EXPECT_TRUE(style >= 0 && style <= 1) << style;
  finite_figure(both, "gt.style_accuracy");
  // Stage 2 on the ground-truth key poses is not the end-to-end dance.
  EXPECT_NE(both["free.pose_var_m2"], both["e2e.pose_var_m2"]);
  EXPECT_EQ(both["free.pose_var_m2"], stage2["free.pose_var_m2"]);

  const nlohmann::json stage1 = v.figures(1, &s1, &s2);
  finite_figure(stage1, "free.kp_var_ratio");
  EXPECT_EQ(stage1["e2e.BC"], both["e2e.BC"]);
  EXPECT_THROW(v.figures(2, &s1, nullptr), std::runtime_error);
}

// BC, FID_k, PFC and PVar are computed from eval's parts, not eval::evaluate (which would also
// score NPSS, PFD, VFD and FID_g): they must be evaluate's numbers.
TEST(FreeValidation, DanceMetricsAreEvaluatesOwn) {
  const data::Cache cache = data::Cache::open(cache_path());
  const model::ModelConfig cfg = model::ModelConfig::load(tiny_config());
  const model::StageModel s1(cfg, 1, 4), s2(cfg, 2, 5);
  const model::FeatureStats f1{cache.stats("beat_features").mean, cache.stats("beat_features").std};
  const model::FeatureStats f2{cache.stats("interval_features").mean, cache.stats("interval_features").std};
  const DanceModel m{&s1, &s2, &f1, &f2, {}};
  FreeValidation v(cache);
  std::vector<motion::Motion> dances;
  std::vector<eval::Sequence> made, truth;
  for (const data::SongView& s : v.songs()) {
    dances.push_back(generate_song_dance(m, cache, s).motion);
    made.push_back(eval::sequence_from_motion(dances.back(), s.name));
    truth.push_back(eval::sequence_from_motion(ground_truth_dance(s), s.name));
  }
  const nlohmann::json j = v.dance_figures(dances, "x.", false);
  const eval::EvalTable table = eval::evaluate(made, truth);
  for (const std::string metric : {"BC", "FID_k", "PFC", "PVar"})
    EXPECT_NEAR(finite_figure(j, "x." + metric), table.generated.at(metric), 1e-9 * (1 + std::abs(table.generated.at(metric))))
        << metric;
  for (const std::string metric : {"BC", "PFC", "PVar"})
    EXPECT_NEAR(finite_figure(j, "gt." + metric), table.ground_truth.at(metric), 1e-9 * (1 + table.ground_truth.at(metric)))
        << metric;
}

TEST(FreeValidation, NonFiniteDancesAndMissingStylesAreReported) {
  const data::Cache cache = data::Cache::open(cache_path());
  FreeValidation v(cache);
  std::vector<motion::Motion> dances;
  for (const data::SongView& s : v.songs()) dances.push_back(ground_truth_dance(s));
  dances.back().root_positions[1].x() = NAN;
  const nlohmann::json j = v.dance_figures(dances, "free.", false);
  ASSERT_TRUE(j.contains("free.note")) << j.dump();
  EXPECT_NE(j["free.note"].get<std::string>().find("not finite"), std::string::npos);
  EXPECT_FALSE(j.contains("free.BC"));

  eval::StyleVocabulary other;
  other.styles["no-such-style"] = {eval::JointRotations(24, Eigen::Quaterniond::Identity())};
  EXPECT_TRUE(test::throws_one_clear_line([&] { FreeValidation(cache, other, "other.json"); }, "other.json", "no style '"));
}

// The command line: stage 1, then stage 2 resumed on top with a vocabulary (so end to end);
// every validation line carries its stage's figures, the plot their points; off, none.
TEST(FreeValidationCommand, TrainLogsTheFiguresOfEachStage) {
  const test::TempDir tmp;
  const std::string common = "train --config " + tiny_config() + " --data " + cache_path() +
                             " --batch-size 2 --log-every 2 --validate-every 2 --checkpoint-every 2";
  const std::string run = common + " --out " + tmp.file("run");
  ASSERT_EQ(test::run_dancenet(run + " --stage 1 --steps 2").status, 0);
  const test::CommandResult second = test::run_dancenet(run + " --stage 2 --steps 2 --resume --vocabulary " + vocabulary_path());
  ASSERT_EQ(second.status, 0) << second;
  int lines = 0;
  for (const auto& l : train::MetricsLog::read(tmp.file("run/metrics.jsonl"))) {
    if (!l.contains("split")) continue;
    ++lines;
    if (l["stage"] == 1) {
      finite_figure(l, "free.kp_var_ratio");
      EXPECT_FALSE(l.contains("e2e.BC"));
    } else {
      finite_figure(l, "free.pose_var_ratio");
      finite_figure(l, "e2e.pose_var_ratio");
      finite_figure(l, "e2e.style_accuracy");
    }
  }
  EXPECT_EQ(lines, 2);
  const std::string svg = test::read_bytes(tmp.file("run/loss_curve.svg"));
  EXPECT_NE(svg.find("key-pose var / gt (free)"), std::string::npos);
  EXPECT_NE(svg.find("pose var / gt (e2e)"), std::string::npos);

  ASSERT_EQ(test::run_dancenet(common + " --out " + tmp.file("off") + " --stage 1 --steps 2 --free-validation off").status, 0);
  for (const auto& l : train::MetricsLog::read(tmp.file("off/metrics.jsonl"))) EXPECT_FALSE(l.contains("free.kp_var_ratio"));
  const test::CommandResult refused =
      test::run_dancenet(common + " --out " + tmp.file("x") + " --free-validation off --vocabulary " + vocabulary_path());
  EXPECT_NE(refused.status, 0);
  EXPECT_NE(refused.err.find("--vocabulary needs --free-validation on"), std::string::npos) << refused;
}

}  // namespace
}  // namespace dancenet::generate
