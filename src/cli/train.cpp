// `dancenet train --config FILE --data CACHE --out RUNDIR [--stage 1|2|both] [--steps N]
// [--resume] [--free-validation on|off] [--vocabulary FILE]`: adversarial training of one or
// both stages on a prepared cache (train/loop.hpp for the loop, train/model_trainee.hpp for
// the model). Each validation also scores the test songs' free-running dances
// (generate/validation.hpp), which the CLI hands to the loop as its extra validation so that
// the train module stays below generate.
//
// Under mpirun or srun, every rank runs this command on its slice of each global batch
// (train/ranks.hpp); rank 0 alone writes the run folder and prints. An error that one rank
// meets ends every rank at once (MPI_Abort), reported in one line by that rank, so no rank
// waits for a partner that is gone; one that every rank meets alike (train::AllRanksError)
// is reported by rank 0 and every rank exits with status 1.
#include "cli/command.hpp"
#include "dancenet/data/cache.hpp"
#include "dancenet/eval/style.hpp"
#include "dancenet/generate/validation.hpp"
#include "dancenet/model/checkpoint.hpp"
#include "dancenet/model/config.hpp"
#include "dancenet/train/batch.hpp"
#include "dancenet/train/loop.hpp"
#include "dancenet/train/model_trainee.hpp"
#include "dancenet/train/ranks.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

namespace dancenet::cli {
namespace {

nlohmann::json stats_json(const data::Stats& s) { return {{"mean", s.mean}, {"std", s.std}}; }

struct TrainArgs {
  std::string config, data, out, stage = "both", free_validation = "on", vocabulary;
  long steps = 1000;
  bool resume = false;
  int batch_size = 8, log_every = 10, validate_every = 200, checkpoint_every = 200;
  uint64_t seed = 0;
};

int run_training(const TrainArgs& a, train::Ranks& ranks) {
  const model::ModelConfig cfg = model::ModelConfig::load(a.config);
  const data::Cache cache = data::Cache::open(a.data);
  if (cache.subwindows() != cfg.interval_subwindows)
    throw std::runtime_error(a.data + ": cache has " + std::to_string(cache.subwindows()) +
                             " sub-windows per interval, the config wants " + std::to_string(cfg.interval_subwindows));
  train::LoopOptions o;
  o.steps = a.steps;
  o.batch_size = a.batch_size;
  o.seed = a.seed;
  o.log_every = a.log_every;
  o.validate_every = a.validate_every;
  o.checkpoint_every = a.checkpoint_every;
  o.schedule.base_lr = cfg.optim.lr;
  o.schedule.gamma = cfg.optim.gamma;
  o.schedule.milestones.assign(cfg.optim.milestones.begin(), cfg.optim.milestones.end());
  o.adv_weight = cfg.training.adv_weight;
  o.adv_warmup_steps = cfg.training.adv_warmup_steps;
  o.grad_clip = cfg.training.grad_clip;
  o.ranks = &ranks;
  const nlohmann::json meta = {
      {"config", cfg.json},
      {"feature_stats",
       {{"beat_features", stats_json(cache.stats("beat_features"))},
        {"interval_features", stats_json(cache.stats("interval_features"))}}},
      {"window_beats", cache.window_spec().beats},
      {"data", a.data}};
  std::vector<int> stages = a.stage == "1" ? std::vector<int>{1} : a.stage == "2" ? std::vector<int>{2}
                                                                                   : std::vector<int>{1, 2};
  std::map<int, std::unique_ptr<train::ModelTrainee>> owned;
  std::map<int, train::Trainee*> trainees;
  for (int s : {1, 2}) {
    owned[s] = std::make_unique<train::ModelTrainee>(cfg, s, a.seed + s);
    if (cfg.training.normalise) owned[s]->model().norm = train::stage_norm(cache, s, cfg.training.residual_knots);
    trainees[s] = owned[s].get();
  }
  train::TrainingRun run(a.out, cache, o, meta);
  std::optional<generate::FreeValidation> free;
  train::ExtraValidation extra;
  if (a.free_validation == "on" && ranks.rank() == 0) {  // the loop asks rank 0 alone
    std::optional<eval::StyleVocabulary> vocabulary;
    if (!a.vocabulary.empty()) vocabulary = eval::read_style_vocabulary(a.vocabulary);
    free.emplace(cache, std::move(vocabulary), a.vocabulary);
    // A stage counts as trained once it has steps (this run's or the resumed checkpoint's).
    extra = [&](int stage, train::Trainee&) {
      auto trained = [&](int s) -> const model::StageModel* {
        return s == stage || run.steps_done(s) > 0 ? &owned[s]->model() : nullptr;
      };
      return free->figures(stage, trained(1), trained(2));
    };
  }
  run.run(stages, trainees, a.resume, extra);
  if (ranks.rank() != 0) return 0;
  // The model for `dancenet generate`/`eval`: the trained stages' weights and the feature
  // statistics, without the optimiser state (a fraction of the checkpoint's size).
  const std::string model_path = (std::filesystem::path(a.out) / "model.safetensors").string();
  std::vector<const model::StageModel*> trained;
  for (int s : {1, 2})
    if (run.steps_done(s) > 0) trained.push_back(&owned[s]->model());
  if (!trained.empty()) {
    const auto as_model_stats = [](const data::Stats& st) { return model::FeatureStats{st.mean, st.std}; };
    model::save_checkpoint(model_path, trained,
                           {{1, as_model_stats(cache.stats("beat_features"))},
                            {2, as_model_stats(cache.stats("interval_features"))}},
                           {{"data", a.data},
                            {"steps", std::to_string(run.steps_done(1)) + "," + std::to_string(run.steps_done(2))},
                            // The spread of the dataset's key poses: generation samples around
                            // the model's predictions at this scale (generate/dance.hpp).
                            {"key_pose_std", nlohmann::json(cache.stats("key_poses").std).dump()}});
    std::printf("%s: the model for generate\n", model_path.c_str());
  }
  std::printf("%s: stage 1 %ld steps, stage 2 %ld steps; metrics %s, plot %s\n", run.files().checkpoint.c_str(),
              run.steps_done(1), run.steps_done(2), run.files().metrics.c_str(), run.files().plot.c_str());
  return 0;
}

const Command command{
    "train", "Train the two stages adversarially on a prepared cache", kTrain, [](CLI::App& sub) -> Runner {
      auto a = std::make_shared<TrainArgs>();
      sub.add_option("--config", a->config, "Model config JSON (configs/tiny.json, small.json, paper.json)")
          ->required()
          ->check(CLI::ExistingFile);
      sub.add_option("--data", a->data, "Cache from `dancenet prepare`")->required();
      sub.add_option("--out", a->out, "Run folder (checkpoint, model.safetensors, metrics.jsonl, loss_curve.svg)")->required();
      sub.add_option("--stage", a->stage, "Stage to train: 1, 2 or both")
          ->capture_default_str()
          ->check(CLI::IsMember({"1", "2", "both"}));
      sub.add_option("--steps", a->steps, "Target steps per stage (a resumed run continues up to it)")
          ->capture_default_str()
          ->check(CLI::Range(0L, 100000000L));
      sub.add_flag("--resume", a->resume, "Continue the run in --out from its checkpoint");
      sub.add_option("--batch-size", a->batch_size, "Windows per step")->capture_default_str()->check(CLI::Range(1, 4096));
      sub.add_option("--seed", a->seed, "Initialisation and data-order seed")->capture_default_str();
      sub.add_option("--log-every", a->log_every, "Steps per metrics line")->capture_default_str()->check(CLI::PositiveNumber);
      sub.add_option("--validate-every", a->validate_every, "Steps between test-split validations")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      sub.add_option("--checkpoint-every", a->checkpoint_every, "Steps between checkpoints")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      sub.add_option("--free-validation", a->free_validation,
                     "Also score the test songs' free-running dances at each validation (docs/train.md)")
          ->capture_default_str()
          ->check(CLI::IsMember({"on", "off"}));
      auto* vocabulary = sub.add_option("--vocabulary", a->vocabulary,
                                        "Style vocabulary JSON (synth's vocabulary.json): end-to-end style accuracy")
                             ->check(CLI::ExistingFile);
      sub.callback([a, vocabulary] {
        if (*vocabulary && a->free_validation == "off")
          throw CLI::ValidationError("train", "--vocabulary needs --free-validation on");
      });
      return [a] {
        train::Ranks& ranks = train::world_ranks();
        if (ranks.size() == 1) return run_training(*a, ranks);
        try {
          return run_training(*a, ranks);
        } catch (const train::AllRanksError& e) {  // every rank is here: they end together, cleanly
          if (ranks.rank() == 0) std::fprintf(stderr, "dancenet: %s\n", e.what());
          return 1;
        } catch (const std::exception& e) {  // this rank alone: the others may wait on it
          std::fprintf(stderr, "dancenet: rank %d of %d: %s\n", ranks.rank(), ranks.size(), e.what());
          std::fflush(stderr);
          ranks.abort(1);
        }
      };
    }};

}  // namespace
}  // namespace dancenet::cli
