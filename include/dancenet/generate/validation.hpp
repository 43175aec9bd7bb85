// Validation on free-running dances: what `dancenet train` logs beside the teacher-forced
// reconstruction error at every --validate-every steps (metrics.jsonl, docs/train.md). The
// teacher-forced error punishes a model that samples rather than averages and says nothing
// about the dance that generation produces; these figures score that dance.
//
// Every song of the cache's test split, whole (not windows), is generated free-running with
// the stage models as they are, exactly as `dancenet generate` would (dance.hpp: features
// standardised with the cache's statistics, variation 0, knot slopes, root from the feet),
// at the song's frame rate, and scored against its ground truth (cache_song.hpp):
//   stage 1  key poses from the song's cached start pose. "free.kp_var_m2": the median over
//            songs of the key-pose variance, eval's pose_var_m2 (motion_stats.hpp: 15 main
//            joints, root-relative, by forward kinematics of the pose vectors' rotations
//            and root position) applied to the beat-rate sequence, one frame per beat;
//            "free.kp_var_ratio" = free.kp_var_m2 / gt.kp_var_m2; "free.distinct_key_poses"
//            (median; motion_stats' clustering of the poses at the beats).
//   stage 2  curves between the ground-truth key poses. The medians over songs of every
//            motion statistic ("free.speed_mps", "free.stops_per_s", "free.pose_var_m2",
//            "free.distinct_key_poses", "free.planted_ankle_speed_mps", "free.beat_align";
//            null where no song has it), "free.pose_var_ratio" = free.pose_var_m2 /
//            gt.pose_var_m2, and eval::evaluate's "free.BC", "free.FID_k", "free.PFC",
//            "free.PVar" against the ground-truth dances, with its default options (with
//            ≥ 2 test songs; otherwise "free.note" says why they are missing).
//   both     when both stages are given, whichever is validated: the end-to-end dance
//            (stage 1 free-running from the start pose, then stage 2 on its key poses, as
//            `eval --model --data` generates it: generate_song_dance), "e2e." + every
//            stage-2 figure, and "e2e.style_accuracy" (the share of songs whose dance is
//            nearest its song's style, eval/style.hpp) with a style vocabulary.
// The ground truth's figures, "gt." + the same names (BC, PFC and PVar of its own; FID_k is
// 0 by definition; "gt.style_accuracy"), are computed once and reused; where a stage-1 line
// has both, "gt.distinct_key_poses" is the key poses'. "free.time_s": the seconds one call
// took.
#pragma once

#include "dancenet/data/cache.hpp"
#include "dancenet/eval/motion_stats.hpp"
#include "dancenet/eval/sequence.hpp"
#include "dancenet/eval/style.hpp"
#include "dancenet/generate/dance.hpp"
#include "dancenet/model/checkpoint.hpp"
#include "dancenet/model/stage_model.hpp"
#include "dancenet/motion/motion.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace dancenet::generate {

class FreeValidation {
 public:
  // The test split of `cache` (which must outlive this). With a `vocabulary` (read from the
  // file `vocabulary_name`), every test song must carry a style label that it lists; throws
  // std::runtime_error naming the song or the style otherwise.
  explicit FreeValidation(const data::Cache& cache, std::optional<eval::StyleVocabulary> vocabulary = std::nullopt,
                          std::string vocabulary_name = "");

  // The figures (above) for validating `stage` (1 or 2), with the stage models trained so
  // far: null for a stage not trained; the one of `stage` must be given. End-to-end figures
  // when both are. {"free.note": "no test songs"} when the split is empty. A model whose
  // free-running output is not finite gets a "free.note" / "e2e.note" instead of figures.
  // Throws std::runtime_error for another stage or without its model.
  nlohmann::json figures(int stage, const model::StageModel* stage1, const model::StageModel* stage2);

  // The test songs, in cache order.
  const std::vector<data::SongView>& songs() const { return songs_; }

  // figures() in parts, for dances made elsewhere too (the ground truth scores ratios of 1).
  // Both throw std::runtime_error unless there is one sequence per test song (of its beats).
  //
  // The key-pose figures of one L × 168 array per test song (songs() order), keys prefixed
  // with `prefix` ("free.", "e2e."), and the ground truth's ("gt."); a "<prefix>note"
  // instead when a number is not finite.
  nlohmann::json key_pose_figures(const std::vector<std::vector<float>>& key_poses, const std::string& prefix);
  // The dance figures of one dance per test song (at the song's frame rate, from 0 to its
  // last beat), against and beside the ground-truth dances'; the style accuracies too when
  // `with_style` and a vocabulary was given. A "<prefix>note" instead when a dance is not
  // finite.
  nlohmann::json dance_figures(const std::vector<motion::Motion>& dances, const std::string& prefix, bool with_style);

 private:
  // Per-dance motion statistics, the eval module's view of the dances and their kinetic
  // features (one row per dance, evaluate()'s preprocessing).
  struct Scored {
    eval::SetStats stats;
    std::vector<eval::Sequence> sequences;
    Eigen::MatrixXd kinetic;
  };
  Scored score(const std::vector<motion::Motion>& dances) const;
  // BC, PFC, PVar and (`with_fid`) FID_k against the ground truth, as eval::evaluate
  // computes them with its default options; evaluate itself would also compute NPSS, PFD,
  // VFD and FID_g and score the ground truth again, most of its time.
  nlohmann::json set_metrics(const Scored& dances, const std::string& prefix, bool with_fid) const;

  const data::Cache& cache_;
  std::vector<data::SongView> songs_;
  model::FeatureStats beat_stats_, interval_stats_;
  std::optional<eval::StyleVocabulary> vocabulary_;
  // The ground truth's, computed on first use.
  std::optional<eval::SetStats> truth_key_poses_;
  std::optional<Scored> truth_;
  nlohmann::json truth_figures_ = nlohmann::json::object();  // "gt." dance figures, as they are computed
};

}  // namespace dancenet::generate
