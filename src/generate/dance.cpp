// Song → dance: stage 1 key poses on the beats, stage 2 curves between them, evaluated.
#include "dancenet/generate/dance.hpp"

#include "dancenet/audio/bars.hpp"
#include "dancenet/audio/segments.hpp"
#include "dancenet/core/autograd.hpp"
#include "dancenet/core/rng.hpp"
#include "dancenet/data/cache.hpp"
#include "dancenet/model/generate.hpp"
#include "dancenet/motion/foot_plant.hpp"
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/support_foot.hpp"
#include "dancenet/motion/pose.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace dancenet::generate {
namespace {

using core::Tensor;
using data::kCurveParams;  // the cache's layouts are the model's (dance.hpp)
using data::kJoints;
using data::kPoseDim;
constexpr int kChannels = motion::kPoseStride;  // px,py,pz,qx,qy,qz,qw

// Rows standardised with a stage's statistics, as training batches are.
Tensor standardised(const audio::Matrix& rows, const model::FeatureStats& st, const std::string& what) {
  const int n = int(rows.rows()), d = int(rows.cols());
  if (int(st.mean.size()) != d || int(st.stddev.size()) != d)
    throw std::runtime_error("model: " + what + " statistics have " + std::to_string(st.mean.size()) +
                             " values, the song's features " + std::to_string(d));
  std::vector<float> v(size_t(n) * d);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < d; ++c) v[size_t(i) * d + c] = (rows(i, c) - st.mean[c]) / st.stddev[c];
  return Tensor::from_vector(std::move(v), {1, n, d});
}

// The stage's model and feature statistics, which generation cannot go without.
const model::StageModel& stage_of(const DanceModel& m, int stage) {
  const model::StageModel* s = stage == 1 ? m.stage1 : m.stage2;
  if (!s) throw std::runtime_error("model: no stage " + std::to_string(stage));
  if (!(stage == 1 ? m.features1 : m.features2))
    throw std::runtime_error("model: no feature statistics for stage " + std::to_string(stage));
  return *s;
}

void check_fps(const DanceOptions& opt) {
  if (!(opt.fps > 0 && opt.fps <= 240)) throw std::runtime_error("fps must be in (0, 240]");
}

// Unit quaternions, and each joint's rotation on the same hemisphere as at the previous
// beat: the curves interpolate quaternion components, which is only meaningful between
// nearby quaternions (training key poses are hemisphere-aligned the same way).
void normalise_key_poses(float* keys, int L) {
  for (int t = 0; t < L; ++t)
    for (int j = 0; j < kJoints; ++j) {
      float* q = keys + (size_t(t) * kJoints + j) * kChannels + 3;
      float n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      if (!(n > 1e-6f)) { q[0] = q[1] = q[2] = 0; q[3] = 1; n = 1; }
      float sign = 1.0f;
      if (t > 0) {
        const float* p = q - kJoints * kChannels;
        if (p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3] < 0) sign = -1.0f;
      }
      for (int c = 0; c < 4; ++c) q[c] *= sign / n;
    }
}

// Stage-1 sampling: a model trained on squared error predicts the mean of what may follow,
// and fed its own means it settles into a narrow, repetitive dance. Each generated key
// pose's rotations are therefore drawn around the prediction, with a spread of
// `variation` times the dataset's per-channel spread (DanceModel::key_pose_std),
// then renormalised, before the pose is kept and fed back. Positions stay as predicted
// (the pelvis must not jitter; the others are auxiliary). Seeded: same seed, same dance.
model::Sampler key_pose_sampler(const DanceModel& m, const DanceOptions& opt) {
  if (!(opt.variation > 0) || m.key_pose_std.empty()) return {};  // empty: a model from before the statistic
  const std::vector<float>& sd = m.key_pose_std;
  if (sd.size() != size_t(kPoseDim) || !std::all_of(sd.begin(), sd.end(), [](float v) { return std::isfinite(v) && v >= 0; }))
    throw std::runtime_error("model: 'key_pose_std' must hold " + std::to_string(kPoseDim) + " finite spreads");
  auto rng = std::make_shared<core::Rng>(opt.seed ^ 0x5eed5a3d1e5ull);
  return [rng, sd, v = opt.variation](int, float* out) {
    for (int j = 0; j < kJoints; ++j) {
      float* q = out + j * kChannels + 3;
      float n = 0;
      for (int c = 0; c < 4; ++c) {
        q[c] += v * sd[j * kChannels + 3 + c] * rng->normal();
        n += q[c] * q[c];
      }
      n = std::sqrt(n);
      if (n > 1e-6f)
        for (int c = 0; c < 4; ++c) q[c] /= n;
    }
  };
}

// A curve that holds one value (before the first beat, after the last).
motion::CurveInterval hold(const float* pose, double begin, double end) {
  motion::CurveInterval in{begin, end, std::vector<motion::HermiteCurve>(kJoints * kChannels)};
  for (int c = 0; c < kJoints * kChannels; ++c) {
    auto& cv = in.curves[c];
    cv.p1 = cv.p2 = cv.p3 = cv.p4 = pose[c];
  }
  return in;
}

}  // namespace

Eigen::VectorXf start_pose_for_seed(uint64_t seed) {
  const motion::Skeleton& smpl = motion::smpl_skeleton();
  motion::Motion m;
  m.skeleton = smpl;
  m.root_positions = {Eigen::Vector3f::Zero()};
  m.local_rotations.assign(smpl.joints(), Eigen::Quaternionf::Identity());
  if (seed != 0) {
    core::Rng rng(seed);
    for (int j = 1; j < smpl.joints(); ++j) {
      Eigen::Vector3f axis(rng.normal(), rng.normal(), rng.normal());
      const float angle = 0.15f * rng.normal();  // about 9° standard deviation
      if (axis.norm() > 1e-6f) m.local_rotations[j] = Eigen::AngleAxisf(angle, axis.normalized());
    }
  }
  // Stand on the floor: the lowest joint at y = 0.
  const motion::WorldPose world = motion::forward_kinematics(m);
  float lowest = 0;
  for (const auto& p : world.positions) lowest = std::min(lowest, p.y());
  m.root_positions[0].y() = -lowest;
  return motion::to_pose_vectors(m).row(0).transpose();
}

motion::CurveFit curves_from_layout(const float* key, const float* cur, const std::vector<double>& beats,
                                    double duration_s) {
  const int L = int(beats.size());
  const int P = kJoints * kChannels;
  motion::CurveFit fit;
  if (beats.front() > 1e-3) fit.intervals.push_back(hold(key, 0.0, beats.front()));
  for (int m = 0; m + 1 < L; ++m) {
    motion::CurveInterval in{beats[m], beats[m + 1], std::vector<motion::HermiteCurve>(P)};
    for (int c = 0; c < P; ++c) {
      const float* k8 = cur + (size_t(m) * P + c) * kCurveParams;  // joint·56 + channel·8 = c·8
      motion::HermiteCurve& cv = in.curves[c];
      cv.p1 = key[size_t(m) * P + c];
      cv.p4 = key[size_t(m + 1) * P + c];
      // The model's head is unconstrained; knots must stay ordered inside the interval.
      cv.u2 = std::clamp(k8[0], 0.02f, 0.96f);
      cv.p2 = k8[1];
      cv.u3 = std::clamp(k8[2], cv.u2 + 0.02f, 0.98f);
      cv.p3 = k8[3];
      cv.s1 = k8[4]; cv.s2 = k8[5]; cv.s3 = k8[6]; cv.s4 = k8[7];
    }
    fit.intervals.push_back(std::move(in));
  }
  const double end = std::max(duration_s, beats.back());
  if (end - beats.back() > 1e-3) fit.intervals.push_back(hold(key + size_t(L - 1) * P, beats.back(), end));
  return fit;
}

std::vector<float> key_poses(const Dance& d) {
  const std::vector<motion::CurveInterval>& in = d.curves.intervals;
  const int P = d.curves.parameters();
  std::vector<float> out(d.motion.beats.size() * size_t(P));
  size_t i = 0;
  for (size_t b = 0; b < d.motion.beats.size(); ++b) {
    const double t = d.motion.beats[b];
    while (i + 1 < in.size() && in[i].end_s <= t) ++i;  // the interval that starts at the beat, else ends there
    const float u = float(std::clamp((t - in[i].begin_s) / (in[i].end_s - in[i].begin_s), 0.0, 1.0));
    float* pose = out.data() + b * P;
    motion::evaluate_interval(in[i], &u, 1, pose);
    for (int j = 0; j < P / kChannels; ++j) {
      Eigen::Map<Eigen::Vector4f> q(pose + j * kChannels + 3);
      q.normalize();
    }
  }
  return out;
}

namespace {

// A corrected copy of the dance's motion written into its curves, so the exported curves and
// frames stay one dance: the root's position and the rotations of the joints in `joints` are
// refitted to the corrected frames with every knot time held (motion::refit_curves: the key
// poses stay on the beats, the curves stay C1), and the motion is re-evaluated from the
// curves. Writing only the knots' values would lose what the correction does between them (a
// planted foot held at the knots slides in between). `corrected` has the dance's frames.
void write_into_curves(Dance& d, const motion::Motion& corrected, const std::vector<int>& joints, float fps) {
  Eigen::MatrixXf target = motion::to_pose_vectors(corrected);
  motion::refit_curves(d.curves, target, fps, 0, 3);  // joint 0's position (pose-vector columns 0, 1, 2)
  const int J = d.motion.skeleton.joints();
  for (int j : joints) {
    const int q0 = j * kChannels + 3;  // the joint's x, y, z, w
    // Onto the curves' hemisphere: d.motion holds the curves' quaternions at the frames, normalised.
    for (int t = 0; t < target.rows(); ++t)
      if (target.row(t).segment<4>(q0).dot(d.motion.local_rotations[size_t(t) * J + j].coeffs()) < 0)
        target.row(t).segment<4>(q0) *= -1;
    motion::refit_curves(d.curves, target, fps, q0, 4);
  }
  const std::vector<double> beats = d.motion.beats;
  d.motion = motion::curves_to_motion(d.curves, motion::smpl_skeleton(), fps);
  d.motion.beats = beats;
}

// Root travel from the supporting foot (motion::root_from_support_foot), into the curves.
void carry_root_with_feet(Dance& d, float fps) {
  motion::Motion carried = d.motion;
  motion::root_from_support_foot(carried);
  write_into_curves(d, carried, {}, fps);
}

// Feet on the floor and planted where they bear weight, into the curves. A generated dance's
// root height is predicted beat by beat, so its soles sink below the floor at times and
// hover at others: the floor is taken where the lowest sole is in most frames (the median; a
// dancer has a foot down most of the time), the body is raised wherever a sole would be below
// it, and the feet are then planted on it (motion::plant_feet, the legs solved by IK). A
// network's feet slide faster than a dancer's, so a foot counts as down by its height (within
// 3 cm, and slower than 2 m/s: not a swing through) and is held for up to 50 cm of pull, but
// only while the leg reaches it without locking straight (99.5 % of its length, or as
// straight as the generated leg is); it is let go no faster than 2 m/s, with smooth blends.
// On the 31 real songs this takes the planted ankle from 0.24 to 0.14 m/s (README): a 10 cm
// leash with linear 4-frame blends, written only into the knots, held it at 0.24; a 30 cm
// leash with those blends snapped the ankle at each release.
void plant_generated_feet(Dance& d, float fps) {
  const std::vector<float> soles = motion::sole_heights(d.motion);
  std::vector<float> sorted = soles;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  motion::FootPlantOptions o;
  o.floor = sorted[sorted.size() / 2];
  o.contact_height = 0.03f;
  o.contact_speed = 2.0f;
  o.leash = 0.50f;
  o.release_speed = 2.0f;
  o.reach = 0.995f;
  motion::Motion grounded = d.motion;
  for (int t = 0; t < grounded.frames(); ++t) grounded.root_positions[t].y() += std::max(0.0f, o.floor - soles[t]);
  motion::plant_feet(grounded, o);
  write_into_curves(d, grounded, {1, 2, 4, 5, 7, 8}, fps);  // hips, knees, ankles
}

}  // namespace

DanceModel dance_model(const model::Checkpoint& ckpt) {
  DanceModel m{ckpt.stage1.get(), ckpt.stage2.get(), nullptr, nullptr, {}};
  if (const auto it = ckpt.feature_stats.find(1); it != ckpt.feature_stats.end()) m.features1 = &it->second;
  if (const auto it = ckpt.feature_stats.find(2); it != ckpt.feature_stats.end()) m.features2 = &it->second;
  if (const auto it = ckpt.metadata.find("key_pose_std"); it != ckpt.metadata.end()) {
    try {
      m.key_pose_std = nlohmann::json::parse(it->second).get<std::vector<float>>();
    } catch (const std::exception&) {
      throw std::runtime_error("model: 'key_pose_std' in the metadata is not a list of numbers");
    }
  }
  return m;
}

namespace {

// The noise codes of a stage for a dance (none without a noise code in the config, or at
// seed 0, which keeps the zero code: the model's central dance).
Tensor noise_codes(const model::StageModel& s, int steps, uint64_t seed) {
  const auto& n = s.config().noise;
  if (n.dim <= 0 || seed == 0) return {};
  return model::phrase_noise(1, steps, n.dim, n.phrase_steps, seed * 2 + uint64_t(s.stage()));
}

}  // namespace

std::vector<float> generate_key_poses(const DanceModel& m, const audio::Matrix& beat_features, const DanceOptions& opt) {
  const model::StageModel& s1 = stage_of(m, 1);
  const int L = int(beat_features.rows());
  const Eigen::VectorXf start = opt.start_pose ? *opt.start_pose : start_pose_for_seed(opt.seed);
  if (start.size() != kPoseDim) throw std::runtime_error("start pose must have " + std::to_string(kPoseDim) + " numbers");
  core::NoGradGuard no_grad;
  const Tensor music = standardised(beat_features, *m.features1, "stage-1 feature");
  const Tensor start1 = Tensor::from_vector(std::vector<float>(start.data(), start.data() + kPoseDim), {1, kJoints, kChannels});
  const Tensor keys =
      model::generate(s1, music, start1, key_pose_sampler(m, opt), noise_codes(s1, L, opt.seed)).output;  // [1, L, 24, 7]
  std::vector<float> out(keys.data(), keys.data() + size_t(L) * kPoseDim);
  normalise_key_poses(out.data(), L);
  return out;
}

std::vector<float> generate_curves(const DanceModel& m, const audio::Matrix& interval_features, const float* key_poses,
                                   uint64_t seed) {
  const model::StageModel& s2 = stage_of(m, 2);
  const int M = int(interval_features.rows());
  core::NoGradGuard no_grad;
  const Tensor music = standardised(interval_features, *m.features2, "stage-2 feature");
  const Tensor keys = Tensor::from_vector(std::vector<float>(key_poses, key_poses + size_t(M + 1) * kPoseDim),
                                          {1, M + 1, kJoints, kChannels});
  const Tensor curves = model::generate(s2, music, keys, {}, noise_codes(s2, M, seed)).output;  // [1, M, 24, 56]
  return std::vector<float>(curves.data(), curves.data() + size_t(M) * kPoseDim * kCurveParams);
}

Dance dance_from_layout(const float* key_poses, const float* curves, const std::vector<double>& beats,
                        double duration_s, const DanceOptions& opt) {
  if (beats.size() < 2)
    throw std::runtime_error("the song has " + std::to_string(beats.size()) + " beat(s): a dance needs at least 2");
  check_fps(opt);
  Dance d;
  d.curves = curves_from_layout(key_poses, curves, beats, duration_s);
  if (opt.knot_slopes) motion::knot_slopes(d.curves);
  d.motion = motion::curves_to_motion(d.curves, motion::smpl_skeleton(), opt.fps);
  d.motion.beats = beats;
  if (opt.root_from_feet) carry_root_with_feet(d, opt.fps);
  if (opt.plant_feet) plant_generated_feet(d, opt.fps);
  return d;
}

Dance generate_dance(const DanceModel& m, const audio::Matrix& beat_features, const audio::Matrix& interval_features,
                     const std::vector<double>& beats, double duration_s, const DanceOptions& opt) {
  const int L = int(beats.size());
  if (L < 2) throw std::runtime_error("the song has " + std::to_string(L) + " beat(s): a dance needs at least 2");
  if (beat_features.rows() != L || interval_features.rows() != L - 1)
    throw std::runtime_error("features for " + std::to_string(beat_features.rows()) + " beats and " +
                             std::to_string(interval_features.rows()) + " intervals do not match " +
                             std::to_string(L) + " beats");
  check_fps(opt);  // and both stages, before any work
  stage_of(m, 2);
  const std::vector<float> keys = generate_key_poses(m, beat_features, opt);
  const std::vector<float> curves = generate_curves(m, interval_features, keys.data(), opt.seed);
  return dance_from_layout(keys.data(), curves.data(), beats, duration_s, opt);
}

Dance generate_dance(const model::Checkpoint& ckpt, const audio::Matrix& beat_features,
                     const audio::Matrix& interval_features, const std::vector<double>& beats, double duration_s,
                     const DanceOptions& opt) {
  return generate_dance(dance_model(ckpt), beat_features, interval_features, beats, duration_s, opt);
}

Dance generate_dance(const model::Checkpoint& ckpt, const audio::Analysis& song, const audio::BeatTrack& track,
                     const DanceOptions& opt) {
  if (track.beats.size() < 2)
    throw std::runtime_error("the song has " + std::to_string(track.beats.size()) + " beat(s): a dance needs at least 2");
  const int S = ckpt.stage(2).config().interval_subwindows;
  Dance d = generate_dance(ckpt, audio::beat_features(song.frames, track.beats),
                           audio::interval_features(song.frames, track.beats, S), track.beats, song.duration(), opt);
  d.tempo_bpm = track.tempo_bpm;
  const audio::BarTrack bars = audio::track_bars(song, track.beats, {opt.bar_model});
  d.bars = {bars.downbeats, bars.phrase_starts};
  return d;
}

}  // namespace dancenet::generate
