// Cutting real dance capture into beat-sized moves (see real_moves.hpp).
#include "dancenet/synth/real_moves.hpp"

#include "dancenet/data/mocap_clips.hpp"
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/pose.hpp"
#include "dancenet/motion/skeleton.hpp"
#include "dancenet/motion/quaternion.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace dancenet::synth {
namespace {

constexpr float kRate = 60;              // clips are cut at this frame rate
constexpr double kMinBeatS = 0.28, kMaxBeatS = 1.0;
constexpr float kDefectStepRad = 25.0f * 3.14159265f / 180.0f;

// Mean speed of the main joints per frame (m/s), Gaussian-smoothed with σ = 2 frames.
std::vector<double> smoothed_speed(const motion::WorldPose& w, int frames) {
  std::vector<double> v(frames, 0.0);
  for (int t = 1; t < frames; ++t) {
    double s = 0;
    for (int j : motion::kSmplMainJoints) s += (w.positions[size_t(t) * kMoveJoints + j] - w.positions[size_t(t - 1) * kMoveJoints + j]).norm();
    v[t] = s * kRate / motion::kSmplMainJoints.size();
  }
  if (frames > 1) v[0] = v[1];
  std::vector<double> out(frames, 0.0);
  for (int t = 0; t < frames; ++t) {
    double sum = 0, wsum = 0;
    for (int d = -6; d <= 6; ++d) {
      const int k = std::clamp(t + d, 0, frames - 1);
      const double g = std::exp(-0.5 * d * d / 4.0);
      sum += g * v[k], wsum += g;
    }
    out[t] = sum / wsum;
  }
  return out;
}

// Frames where some joint turns by more than kDefectStepRad since the previous frame.
std::vector<bool> defect_frames(const motion::Motion& m) {
  std::vector<bool> bad(m.frames(), false);
  for (int t = 1; t < m.frames(); ++t)
    for (int j = 0; j < kMoveJoints; ++j)
      if (m.rotation(t, j).angularDistance(m.rotation(t - 1, j)) > kDefectStepRad) bad[t] = bad[t - 1] = true;
  return bad;
}

// Kinematic beats: local minima (order 4 at 60 fps) of the smoothed speed, thinned so that
// neighbours are at least kMinBeatS apart (the lower of two close minima is kept).
std::vector<int> kinematic_beats(const std::vector<double>& speed) {
  std::vector<int> minima;
  const int n = int(speed.size()), order = 4;
  for (int t = order; t + order < n; ++t) {
    bool low = true;
    for (int d = 1; d <= order && low; ++d) low = speed[t] < speed[t - d] && speed[t] <= speed[t + d];
    if (!low) continue;
    if (!minima.empty() && (t - minima.back()) / kRate < kMinBeatS) {
      if (speed[t] < speed[minima.back()]) minima.back() = t;
      continue;
    }
    minima.push_back(t);
  }
  return minima;
}

// The unit spanning kinematic beats beats[first..first+count] as a Move.
Move make_unit(const motion::Motion& m, const std::vector<int>& beats, int first, int count, float floor_offset,
               const std::string& name, const std::array<float, kStyleCount>& styles) {
  Move mv;
  mv.name = name;
  mv.family = MoveFamily::Real;
  mv.beats = count;
  mv.style_weight = styles;
  const double seconds = (beats[first + count] - beats[first]) / kRate;
  mv.natural_bpm = float(60.0 * count / seconds);
  mv.min_bpm = 0.75f * mv.natural_bpm, mv.max_bpm = 1.33f * mv.natural_bpm;
  const Eigen::Quaternionf unturn(Eigen::AngleAxisf(-heading_of(m.rotation(beats[first], 0)), Eigen::Vector3f::UnitY()));
  const Eigen::Vector3f start = m.root_positions[beats[first]];
  for (int s = 0; s < mv.samples(); ++s) {
    // Phase s/kSamplesPerBeat → clip time, linear within each kinematic beat.
    const int b = std::min(s / kSamplesPerBeat, count - 1);
    const double u = (s - b * kSamplesPerBeat) / double(kSamplesPerBeat);
    const double f = beats[first + b] + u * (beats[first + b + 1] - beats[first + b]);
    const int f0 = std::min(int(f), m.frames() - 2);
    const float w = float(f - f0);
    JointRotations r;
    for (int j = 0; j < kMoveJoints; ++j) r[j] = m.rotation(f0, j).slerp(w, m.rotation(f0 + 1, j)).normalized();
    r[0] = (unturn * r[0]).normalized();
    const Eigen::Vector3f p = (1 - w) * m.root_positions[f0] + w * m.root_positions[f0 + 1];
    const Eigen::Vector3f rel = unturn * Eigen::Vector3f(p.x() - start.x(), 0, p.z() - start.z());
    // Lift: above the clip's usual standing height, less 3 cm of the estimate's noise.
    const float lift = std::max(0.0f, p.y() - floor_height(r) - floor_offset - 0.03f);
    mv.rotations.push_back(r);
    mv.root.emplace_back(s == 0 ? 0.0f : rel.x(), lift, s == 0 ? 0.0f : rel.z());
  }
  finish_move(mv);
  return mv;
}

}  // namespace

std::vector<Move> real_moves(const std::string& dir) {
  const std::vector<data::ClipInfo> clips = data::read_clip_catalogue(dir);
  if (clips.empty()) throw std::runtime_error(dir + ": no clips.json catalogue of dance clips");
  std::vector<Move> out;
  for (const data::ClipInfo& clip : clips) {
    if (!clip.free_use()) continue;
    const motion::Motion m = motion::resample(data::load_clip(dir, clip), kRate);
    const int T = m.frames();
    if (T < 4 * kRate) continue;  // too short to hold a phrase
    const motion::WorldPose w = motion::forward_kinematics(m);
    const std::vector<double> speed = smoothed_speed(w, T);
    const std::vector<bool> bad = defect_frames(m);
    const std::vector<int> beats = kinematic_beats(speed);
    std::array<float, kStyleCount> styles;
    for (Style st : kAllStyles) {
      const auto it = clip.styles.find(style_name(st));
      styles[int(st)] = it == clip.styles.end() ? 0.5f : it->second;
    }
    // The clip's standing height over its feet: the median of pelvis height − floor height.
    std::vector<float> stand;
    for (int t = 0; t < T; ++t) {
      JointRotations r;
      for (int j = 0; j < kMoveJoints; ++j) r[j] = m.rotation(t, j);
      stand.push_back(m.root_positions[t].y() - floor_height(r));
    }
    std::nth_element(stand.begin(), stand.begin() + T / 2, stand.end());
    const float floor_offset = stand[T / 2];

    const std::string stem = std::filesystem::path(clip.file).stem().string();
    auto usable = [&](int i) {  // kinematic beat i → i+1 is a clean beat-sized unit
      const double d = (beats[i + 1] - beats[i]) / kRate;
      if (d < kMinBeatS || d > kMaxBeatS) return false;
      for (int t = beats[i]; t <= beats[i + 1]; ++t)
        if (bad[t]) return false;
      return true;
    };
    for (int i = 0; i + 1 < int(beats.size()); ++i) {
      if (!usable(i)) continue;
      char id[16];
      std::snprintf(id, sizeof id, "%03d", i);
      out.push_back(make_unit(m, beats, i, 1, floor_offset, "real/" + stem + "/" + id, styles));
      if (i + 2 < int(beats.size()) && usable(i + 1)) {
        const double a = beats[i + 1] - beats[i], b = beats[i + 2] - beats[i + 1];
        if (std::max(a, b) <= 1.5 * std::min(a, b))
          out.push_back(make_unit(m, beats, i, 2, floor_offset, "real/" + stem + "/" + id + "x2", styles));
      }
    }
  }
  if (out.empty()) throw std::runtime_error(dir + ": no free dance clip yielded a move");
  return out;
}

const std::vector<Move>& shipped_real_moves() {
  static const std::vector<Move> moves = real_moves(data::shipped_clip_dir());
  return moves;
}

}  // namespace dancenet::synth
