// Song → dance with a trained model: the generation half of DanceNet3D's pipeline.
//
// Beats and features of the song (audio module) → stage 1 generates one key pose per beat,
// autoregressively from a start pose → stage 2 generates the 8 Hermite numbers of every
// pose parameter for every interval between consecutive beats, given the key poses at
// both ends → the curves are evaluated at the output frame rate (motion module).
// The model's outputs use the cache's layouts (data/cache.hpp): key poses are pose vectors
// (168 = 24×7), curve numbers are joint·56 + channel·8 + k with k = (u2,p2,u3,p3,s1..s4).
#pragma once

#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/features.hpp"
#include "dancenet/model/checkpoint.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/hermite.hpp"
#include "dancenet/motion/motion.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <vector>

namespace dancenet::audio {
struct BarModel;  // audio/bars.hpp
}

namespace dancenet::generate {

struct DanceOptions {
  float fps = 30.0f;                       // output frame rate (30 or 60)
  // Varies the start pose, the sampling and, for a model with a noise code (config "noise"),
  // the code of every phrase: seed 0 is the plain rest pose and the zero code.
  uint64_t seed = 0;
  // Spread of the key-pose sampling, in units of the dataset's key-pose spread (0: the
  // model's mean prediction at every beat). See key_pose_sampler in dance.cpp. Fed its own
  // mean predictions, stage 1 moves its key poses only 2–4 cm a beat where the training
  // dances move 17–21 cm, and stage 2 makes up the motion with an out-and-back excursion in
  // every beat; drawing around the prediction makes each beat a new pose (README has the
  // measured effect on real songs and on the synthetic test split).
  float variation = 0.25f;
  // Curve slopes from the predicted knots (motion::knot_slopes) rather than the predicted
  // slopes, which mean-squared-error training shrinks so the body eases into every knot
  // (docs/train.md has the figures).
  bool knot_slopes = true;
  // Root travel from the supporting foot (motion::root_from_support_foot) rather than as
  // predicted: the predicted root drifts while the feet slide.
  bool root_from_feet = true;
  // Feet planted where they bear weight (motion::plant_feet: the legs solved by IK so a
  // foot on the floor stays put until the body pulls it along), written into the curves.
  bool plant_feet = true;
  std::optional<Eigen::VectorXf> start_pose;  // a 168-number pose vector; default: rest pose
  // The bars of Dance::bars (nullptr: the shipped model); read only where the song's analysis
  // is given (the features-only overloads and dance_from_layout find no bars).
  const audio::BarModel* bar_model = nullptr;
};

struct Dance {
  motion::Motion motion;    // frame k at k/fps seconds of the song; beats = the song's beats
  motion::CurveFit curves;  // the generated curves, times in seconds of the song
  double tempo_bpm = 0;
  // The song's bars at the dance's beats (audio::track_bars with DanceOptions::bar_model), for
  // the files that mark them (.json); empty for a dance made from features alone.
  motion::MusicBars bars;
};

// The start pose for a seed: the SMPL rest pose standing on the floor, with every joint
// turned by a small seed-dependent rotation (seed 0: the plain rest pose).
Eigen::VectorXf start_pose_for_seed(uint64_t seed);

// The two stage models and what generation needs besides them: a loaded checkpoint's
// (dance_model) or the models being trained (`dancenet train`'s validation on free-running
// dances, generate/validation.hpp). It borrows the models and statistics, which must
// outlive it.
struct DanceModel {
  const model::StageModel* stage1 = nullptr;       // key poses; null: absent
  const model::StageModel* stage2 = nullptr;       // curves; null: absent
  const model::FeatureStats* features1 = nullptr;  // standardise stage 1's per-beat features
  const model::FeatureStats* features2 = nullptr;  // and stage 2's per-interval features
  // The dataset's per-channel key-pose spread (168 numbers), the unit of DanceOptions::
  // variation; empty (a model from before it was stored): no sampling.
  std::vector<float> key_pose_std;
};

// A checkpoint as a DanceModel: its stages, feature statistics and "key_pose_std" metadata.
// Throws std::runtime_error when that metadata is not a list of numbers.
DanceModel dance_model(const model::Checkpoint& checkpoint);

// Stage 1: one key pose per beat, free-running from options.start_pose (else
// start_pose_for_seed(options.seed)), drawn around the prediction when options.variation > 0.
// `beat_features` are raw (not standardised), L × 52. Returns L × 168 pose vectors, row-major
// (the cache's key-pose layout), quaternions unit and on one hemisphere from beat to beat.
// Throws std::runtime_error when the model lacks stage 1 or its statistics, the features do
// not match those, or the start pose is not 168 numbers.
std::vector<float> generate_key_poses(const DanceModel& model, const audio::Matrix& beat_features,
                                      const DanceOptions& options = {});

// Stage 2: the curve numbers of the L − 1 intervals between `key_poses` (L × 168, e.g.
// generate_key_poses' or a cache's ground truth), from raw per-interval features
// (L−1) × (S·52). Returns (L−1) × 1344 numbers in the cache's curve layout. Throws
// std::runtime_error when the model lacks stage 2 or its statistics, or the features do not
// match those.
// `seed` draws the noise codes of a model that has them (DanceOptions::seed).
std::vector<float> generate_curves(const DanceModel& model, const audio::Matrix& interval_features,
                                   const float* key_poses, uint64_t seed = 0);

// Key poses and curve numbers at `beats` → the dance as generation makes it: curves_from_layout,
// slopes through the knots (options.knot_slopes), evaluated at options.fps from 0 to
// `duration_s`, root travel from the supporting foot (options.root_from_feet), feet planted
// (options.plant_feet); tempo_bpm 0.
// Throws std::runtime_error when fewer than 2 beats or options.fps is outside (0, 240].
Dance dance_from_layout(const float* key_poses, const float* curves, const std::vector<double>& beats,
                        double duration_s, const DanceOptions& options = {});

// Generates a dance for a song's analysis and beats: generate_key_poses, generate_curves and
// dance_from_layout, then the song's bars at the beats (Dance::bars: audio::track_bars with
// options.bar_model). Needs a checkpoint with both stages and their feature statistics;
// throws std::runtime_error when it lacks them, or when the song has fewer than 2 beats.
Dance generate_dance(const model::Checkpoint& model, const audio::Analysis& song,
                     const audio::BeatTrack& beats, const DanceOptions& options = {});

// The same from features computed already (e.g. a prepared cache's song): raw, not
// standardised, per-beat features L×52 and per-interval features (L−1)×(S·52) at `beats`;
// the dance runs from 0 to `duration_s`. The Checkpoint overload forwards to the DanceModel one.
Dance generate_dance(const DanceModel& model, const audio::Matrix& beat_features,
                     const audio::Matrix& interval_features, const std::vector<double>& beats,
                     double duration_s, const DanceOptions& options = {});
Dance generate_dance(const model::Checkpoint& model, const audio::Matrix& beat_features,
                     const audio::Matrix& interval_features, const std::vector<double>& beats,
                     double duration_s, const DanceOptions& options = {});

// The dance's pose at each of its beats (motion.beats), read from its curves, which hold the
// key poses after every post-processing step: L × 168 pose vectors, row-major (the cache's
// key-pose layout), quaternions unit. The positions of joints other than the root are the
// model's auxiliary prediction (post-processing revises only the root and the rotations).
std::vector<float> key_poses(const Dance& dance);

// Key poses (L × 168 pose vectors) at `beats` and curve numbers ((L−1) × 1344, the cache's
// layout) → curves from 0 to `duration_s`: the key poses held before the first beat and
// after the last, inner knots clamped to 0 < u2 < u3 < 1. Used for generated dances and for
// a cache's ground truth alike.
motion::CurveFit curves_from_layout(const float* key_poses, const float* curves,
                                    const std::vector<double>& beats, double duration_s);

}  // namespace dancenet::generate
