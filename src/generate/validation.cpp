// Validation on free-running dances (see validation.hpp).
#include "dancenet/generate/validation.hpp"

#include "dancenet/eval/beats.hpp"
#include "dancenet/eval/distribution.hpp"
#include "dancenet/eval/evaluate.hpp"
#include "dancenet/eval/features.hpp"
#include "dancenet/eval/fid.hpp"
#include "dancenet/eval/from_motion.hpp"
#include "dancenet/eval/pfc.hpp"
#include "dancenet/generate/cache_song.hpp"
#include "dancenet/motion/pose.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace dancenet::generate {
namespace {

using nlohmann::json;
using PoseRows = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

model::FeatureStats feature_stats(const data::Stats& s) { return {s.mean, s.std}; }

json optional_json(const std::optional<double>& v) { return v ? json(*v) : json(); }

std::optional<double> median_of(const eval::SetStats& s, const std::string& figure) {
  for (const auto& [name, summary] : s.summary)
    if (name == figure && summary) return summary->median;
  return std::nullopt;
}

json ratio(const std::optional<double>& a, const std::optional<double>& b) {
  return a && b && *b > 0 ? json(*a / *b) : json();
}

bool finite(const motion::Motion& m) {
  for (const auto& p : m.root_positions)
    if (!p.allFinite()) return false;
  for (const auto& q : m.local_rotations)
    if (!q.coeffs().allFinite()) return false;
  return true;
}

// Key poses as a motion of one frame per beat at the statistics' rate, with a beat on every
// frame: motion_stats' pose variance and key-pose clustering then apply to the beat-rate
// sequence itself (its speed-like figures mean nothing here and are not read).
motion::Motion beat_rate_motion(const std::vector<float>& key_poses) {
  const int L = int(key_poses.size() / data::kPoseDim);
  const Eigen::MatrixXf rows = Eigen::Map<const PoseRows>(key_poses.data(), L, data::kPoseDim);
  motion::Motion m = motion::from_pose_vectors(rows, motion::smpl_skeleton(), float(eval::kStatsFps));
  for (int t = 0; t < L; ++t) m.beats.push_back(t / eval::kStatsFps);
  return m;
}

eval::SetStats key_pose_stats(const std::vector<std::vector<float>>& key_poses, const std::vector<data::SongView>& songs) {
  std::vector<std::pair<std::string, eval::MotionStats>> per_song;
  for (size_t i = 0; i < key_poses.size(); ++i)
    per_song.emplace_back(songs[i].name, eval::motion_stats(beat_rate_motion(key_poses[i]), songs[i].name));
  return eval::set_stats(std::move(per_song));
}

}  // namespace

FreeValidation::FreeValidation(const data::Cache& cache, std::optional<eval::StyleVocabulary> vocabulary,
                               std::string vocabulary_name)
    : cache_(cache),
      beat_stats_(feature_stats(cache.stats("beat_features"))),
      interval_stats_(feature_stats(cache.stats("interval_features"))),
      vocabulary_(std::move(vocabulary)) {
  for (int i = 0; i < cache.num_songs(); ++i) {
    const data::SongView s = cache.song(i);
    if (s.split != data::Split::kTest) continue;
    if (vocabulary_ && s.style.empty())
      throw std::runtime_error(cache.path() + ": test song '" + s.name + "' has no style label for the vocabulary " +
                               vocabulary_name);
    if (vocabulary_ && !vocabulary_->styles.count(s.style))
      throw std::runtime_error(vocabulary_name + ": no style '" + s.style + "' (the style of test song '" + s.name + "')");
    songs_.push_back(s);
  }
}

json FreeValidation::key_pose_figures(const std::vector<std::vector<float>>& key_poses, const std::string& prefix) {
  if (key_poses.size() != songs_.size())
    throw std::runtime_error("free validation: " + std::to_string(key_poses.size()) + " key-pose sequences for " +
                             std::to_string(songs_.size()) + " test songs");
  for (size_t i = 0; i < key_poses.size(); ++i) {
    if (key_poses[i].size() != size_t(songs_[i].beats) * data::kPoseDim)
      throw std::runtime_error("free validation: song '" + songs_[i].name + "' has " + std::to_string(songs_[i].beats) +
                               " beats but " + std::to_string(key_poses[i].size()) + " key-pose numbers");
    if (!std::all_of(key_poses[i].begin(), key_poses[i].end(), [](float v) { return std::isfinite(v); }))
      return {{prefix + "note", "the key poses of song '" + songs_[i].name + "' are not finite"}};
  }
  if (!truth_key_poses_) {
    std::vector<std::vector<float>> truth;
    for (const data::SongView& s : songs_) truth.emplace_back(s.key_poses, s.key_poses + size_t(s.beats) * data::kPoseDim);
    truth_key_poses_ = key_pose_stats(truth, songs_);
  }
  const eval::SetStats made = key_pose_stats(key_poses, songs_);
  const auto var = median_of(made, "pose_var_m2"), truth_var = median_of(*truth_key_poses_, "pose_var_m2");
  return {{prefix + "kp_var_m2", optional_json(var)},
          {prefix + "kp_var_ratio", ratio(var, truth_var)},
          {prefix + "distinct_key_poses", optional_json(median_of(made, "distinct_key_poses"))},
          {"gt.kp_var_m2", optional_json(truth_var)},
          {"gt.distinct_key_poses", optional_json(median_of(*truth_key_poses_, "distinct_key_poses"))}};
}

FreeValidation::Scored FreeValidation::score(const std::vector<motion::Motion>& dances) const {
  const eval::EvalOptions o;  // evaluate()'s defaults, so the figures are its own
  Scored s;
  std::vector<std::pair<std::string, eval::MotionStats>> per_song;
  std::vector<Eigen::VectorXd> kinetic;
  for (size_t i = 0; i < dances.size(); ++i) {
    per_song.emplace_back(songs_[i].name, eval::motion_stats(dances[i], songs_[i].name));
    s.sequences.push_back(eval::sequence_from_motion(dances[i], songs_[i].name));
    kinetic.push_back(eval::kinetic_features(eval::prepare_for_features(s.sequences.back(), o.features), o.features.kinetic));
  }
  s.stats = eval::set_stats(std::move(per_song));
  s.kinetic.resize(Eigen::Index(kinetic.size()), kinetic.empty() ? 0 : kinetic.front().size());
  for (size_t i = 0; i < kinetic.size(); ++i) s.kinetic.row(Eigen::Index(i)) = kinetic[i].transpose();
  return s;
}

json FreeValidation::set_metrics(const Scored& dances, const std::string& prefix, bool with_fid) const {
  const eval::EvalOptions o;
  double bc = 0;
  for (const eval::Sequence& d : dances.sequences) bc += eval::beat_consistency(d, o.beat_sigma_frames);
  json out = {{prefix + "BC", bc / double(dances.sequences.size())},
              {prefix + "PFC", eval::physical_foot_contact(dances.sequences)},
              {prefix + "PVar", eval::position_variance(dances.sequences)}};
  if (with_fid) out[prefix + "FID_k"] = eval::feature_scores(dances.kinetic, truth_->kinetic, "FID_k").fid;
  return out;
}

json FreeValidation::dance_figures(const std::vector<motion::Motion>& dances, const std::string& prefix, bool with_style) {
  if (dances.size() != songs_.size())
    throw std::runtime_error("free validation: " + std::to_string(dances.size()) + " dances for " +
                             std::to_string(songs_.size()) + " test songs");
  for (size_t i = 0; i < dances.size(); ++i)
    if (!finite(dances[i])) return {{prefix + "note", "the dance of song '" + songs_[i].name + "' is not finite"}};
  if (!truth_) {
    std::vector<motion::Motion> truth;
    for (const data::SongView& s : songs_) truth.push_back(ground_truth_dance(s));
    truth_ = score(truth);
    for (const std::string& figure : eval::motion_stat_names())
      truth_figures_["gt." + figure] = optional_json(median_of(truth_->stats, figure));
  }
  const Scored made = score(dances);
  json out;
  for (const std::string& figure : eval::motion_stat_names())
    out[prefix + figure] = optional_json(median_of(made.stats, figure));
  out[prefix + "pose_var_ratio"] = ratio(median_of(made.stats, "pose_var_m2"), median_of(truth_->stats, "pose_var_m2"));
  if (songs_.size() >= 2) {
    if (!truth_figures_.contains("gt.BC")) truth_figures_.update(set_metrics(*truth_, "gt.", false));
    out.update(set_metrics(made, prefix, true));
  } else {
    out[prefix + "note"] = "BC, FID_k, PFC and PVar need at least 2 test songs, the split has " +
                           std::to_string(songs_.size());
  }
  if (with_style && vocabulary_) {
    std::vector<std::string> styles;  // the labels the constructor checked against the vocabulary
    for (const data::SongView& s : songs_) styles.push_back(s.style);
    out[prefix + "style_accuracy"] = eval::style_accuracy(made.sequences, styles, *vocabulary_);
    if (!truth_figures_.contains("gt.style_accuracy"))
      truth_figures_["gt.style_accuracy"] = eval::style_accuracy(truth_->sequences, styles, *vocabulary_);
  }
  out.update(truth_figures_);
  return out;
}

json FreeValidation::figures(int stage, const model::StageModel* stage1, const model::StageModel* stage2) {
  if (stage != 1 && stage != 2) throw std::runtime_error("free validation: stage " + std::to_string(stage) + " is not 1 or 2");
  if (!(stage == 1 ? stage1 : stage2))
    throw std::runtime_error("free validation: no model for stage " + std::to_string(stage) + ", the stage validated");
  if (songs_.empty()) return {{"free.note", "no test songs"}};
  const auto start = std::chrono::steady_clock::now();
  const DanceModel model{stage1, stage2, &beat_stats_, &interval_stats_, {}};
  auto from_start_pose = [](const data::SongView& s) {
    DanceOptions o;
    o.start_pose = Eigen::Map<const Eigen::VectorXf>(s.start_pose, data::kPoseDim);
    return o;
  };
  // The end-to-end figures first, so that where names meet ("gt.distinct_key_poses") the
  // validated stage's own definition stands.
  json out = json::object();
  if (stage1 && stage2) {
    std::vector<motion::Motion> dances;
    for (const data::SongView& s : songs_) dances.push_back(generate_song_dance(model, cache_, s, from_start_pose(s)).motion);
    out.update(dance_figures(dances, "e2e.", true));
  }
  if (stage == 1) {
    std::vector<std::vector<float>> keys;
    for (const data::SongView& s : songs_) keys.push_back(generate_key_poses(model, song_beat_features(s), from_start_pose(s)));
    out.update(key_pose_figures(keys, "free."));
  } else {
    std::vector<motion::Motion> dances;
    for (const data::SongView& s : songs_) {
      const std::vector<float> curves = generate_curves(model, song_interval_features(cache_, s), s.key_poses);
      const std::vector<double> beats = song_beats(s);
      DanceOptions o;
      o.fps = s.fps;
      dances.push_back(dance_from_layout(s.key_poses, curves.data(), beats, beats.back(), o).motion);
    }
    out.update(dance_figures(dances, "free.", false));
  }
  out["free.time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace dancenet::generate
