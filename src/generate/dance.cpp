// Song → dance: stage 1 key poses on the beats, stage 2 curves between them, evaluated.
#include "dancenet/generate/dance.hpp"

#include "dancenet/audio/segments.hpp"
#include "dancenet/core/autograd.hpp"
#include "dancenet/core/rng.hpp"
#include "dancenet/data/cache.hpp"
#include "dancenet/model/generate.hpp"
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

namespace {

// Root travel from the supporting foot (motion::root_from_support_foot), written into the
// curves' root knots (their slopes through the knots again) and the motion re-evaluated from
// them, so the exported curves and frames stay one dance.
void carry_root_with_feet(Dance& d, float fps) {
  motion::Motion carried = d.motion;
  motion::root_from_support_foot(carried);
  const double begin = d.curves.intervals.front().begin_s;
  const int last = d.motion.frames() - 1;
  auto correction = [&](double t) {  // interpolated between frames
    const double f = std::clamp((t - begin) * fps, 0.0, double(last));
    const int f0 = std::min(int(f), std::max(0, last - 1)), f1 = std::min(f0 + 1, last);
    const float w = float(f - f0);
    const Eigen::Vector3f c0 = carried.root_positions[f0] - d.motion.root_positions[f0];
    const Eigen::Vector3f c1 = carried.root_positions[f1] - d.motion.root_positions[f1];
    return Eigen::Vector3f((1 - w) * c0 + w * c1);
  };
  for (motion::CurveInterval& in : d.curves.intervals) {
    const double span = in.end_s - in.begin_s;
    for (int a = 0; a < 3; a += 2) {  // x and z of joint 0's position (pose-vector columns 0 and 2)
      motion::HermiteCurve& c = in.curves[a];
      c.p1 += correction(in.begin_s)[a];
      c.p2 += correction(in.begin_s + c.u2 * span)[a];
      c.p3 += correction(in.begin_s + c.u3 * span)[a];
      c.p4 += correction(in.end_s)[a];
    }
  }
  motion::knot_slopes(d.curves, 0, 3);
  const std::vector<double> beats = d.motion.beats;
  d.motion = motion::curves_to_motion(d.curves, motion::smpl_skeleton(), fps);
  d.motion.beats = beats;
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
  return d;
}

}  // namespace dancenet::generate
