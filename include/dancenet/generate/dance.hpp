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
#include "dancenet/motion/hermite.hpp"
#include "dancenet/motion/motion.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <optional>

namespace dancenet::generate {

struct DanceOptions {
  float fps = 30.0f;                       // output frame rate (30 or 60)
  uint64_t seed = 0;                       // varies the start pose and the sampling
  // Spread of the key-pose sampling, in units of the dataset's key-pose spread (0: the
  // model's mean prediction at every beat). See key_pose_sampler in dance.cpp; README has
  // the measured trade-off (more varied, less smooth), hence off by default.
  float variation = 0.0f;
  // Curve slopes from the predicted knots (motion::knot_slopes) rather than the predicted
  // slopes, which mean-squared-error training shrinks so the body eases into every knot
  // (docs/train.md has the figures).
  bool knot_slopes = true;
  // Root travel from the supporting foot (motion::root_from_support_foot) rather than as
  // predicted: the predicted root drifts while the feet slide.
  bool root_from_feet = true;
  std::optional<Eigen::VectorXf> start_pose;  // a 168-number pose vector; default: rest pose
};

struct Dance {
  motion::Motion motion;    // frame k at k/fps seconds of the song; beats = the song's beats
  motion::CurveFit curves;  // the generated curves, times in seconds of the song
  double tempo_bpm = 0;
};

// The start pose for a seed: the SMPL rest pose standing on the floor, with every joint
// turned by a small seed-dependent rotation (seed 0: the plain rest pose).
Eigen::VectorXf start_pose_for_seed(uint64_t seed);

// Generates a dance for a song's analysis and beats. Needs a checkpoint with both stages
// and their feature statistics; throws std::runtime_error when it lacks them, or when the
// song has fewer than 2 beats.
Dance generate_dance(const model::Checkpoint& model, const audio::Analysis& song,
                     const audio::BeatTrack& beats, const DanceOptions& options = {});

// The same from features computed already (e.g. a prepared cache's song): raw, not
// standardised, per-beat features L×52 and per-interval features (L−1)×(S·52) at `beats`;
// the dance runs from 0 to `duration_s`.
Dance generate_dance(const model::Checkpoint& model, const audio::Matrix& beat_features,
                     const audio::Matrix& interval_features, const std::vector<double>& beats,
                     double duration_s, const DanceOptions& options = {});

// Key poses (L × 168 pose vectors) at `beats` and curve numbers ((L−1) × 1344, the cache's
// layout) → curves from 0 to `duration_s`: the key poses held before the first beat and
// after the last, inner knots clamped to 0 < u2 < u3 < 1. Used for generated dances and for
// a cache's ground truth alike.
motion::CurveFit curves_from_layout(const float* key_poses, const float* curves,
                                    const std::vector<double>& beats, double duration_s);

}  // namespace dancenet::generate
