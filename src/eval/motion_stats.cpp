// Motion statistics of dances and of sets of dances (definitions in motion_stats.hpp).
#include "dancenet/eval/motion_stats.hpp"

#include "dancenet/data/retarget.hpp"
#include "dancenet/eval/beats.hpp"
#include "dancenet/eval/from_motion.hpp"
#include "dancenet/motion/formats.hpp"
#include "dancenet/motion/kinematics.hpp"
#include "dancenet/motion/pose.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace dancenet::eval {
namespace {

constexpr int kLeftAnkle = 5, kRightAnkle = 6, kHead = 8;  // positions in kStatsJointIndex
constexpr double kKeyPoseRadiusM = 0.08;                   // distinct_key_poses' cluster radius
constexpr double kPlantedHeightM = 0.03;                   // planted: within this of the ankle's lowest

using Pose = std::array<Eigen::Vector3d, kStatsJoints>;

bool on_smpl_skeleton(const motion::Motion& m) { return m.skeleton.names == motion::smpl_skeleton().names; }

// The 15 joints' world positions of every frame.
std::vector<Pose> stats_positions(const motion::Motion& m) {
  const motion::WorldPose w = motion::forward_kinematics(m);
  std::vector<Pose> out(m.frames());
  for (int t = 0; t < m.frames(); ++t)
    for (int k = 0; k < kStatsJoints; ++k)
      out[t][k] = w.positions[size_t(t) * m.skeleton.joints() + kStatsJointIndex[k]].cast<double>();
  return out;
}

Pose root_relative(const Pose& p) {
  Pose r;
  for (int k = 0; k < kStatsJoints; ++k) r[k] = p[k] - p[0];
  return r;
}

// Mean over the 15 joints of the Euclidean distance between two poses.
double mean_joint_distance(const Pose& a, const Pose& b) {
  double sum = 0;
  for (int k = 0; k < kStatsJoints; ++k) sum += (a[k] - b[k]).norm();
  return sum / kStatsJoints;
}

Pose as_pose(const std::array<double, 3 * kStatsJoints>& flat) {
  Pose p;
  for (int k = 0; k < kStatsJoints; ++k) p[k] = Eigen::Vector3d(flat[3 * k], flat[3 * k + 1], flat[3 * k + 2]);
  return p;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Clusters / beats of the greedy key-pose clustering; none when no beat is inside the motion.
std::optional<double> distinct_key_poses(const std::vector<Pose>& relative, const std::vector<double>& beats) {
  std::vector<const Pose*> representatives;
  int inside = 0;
  for (double b : beats) {
    const double f = std::round(b * kStatsFps);
    if (!(f >= 0 && f <= double(relative.size() - 1))) continue;
    ++inside;
    const Pose& pose = relative[size_t(f)];
    const bool joins = std::any_of(representatives.begin(), representatives.end(),
                                   [&](const Pose* r) { return mean_joint_distance(pose, *r) <= kKeyPoseRadiusM; });
    if (!joins) representatives.push_back(&pose);
  }
  if (inside == 0) return std::nullopt;
  return double(representatives.size()) / inside;
}

// Mean horizontal speed of the lower ankle over the frame pairs that start planted.
std::optional<double> planted_ankle_speed(const std::vector<Pose>& p) {
  double lowest[2] = {INFINITY, INFINITY};
  for (const Pose& f : p) {
    lowest[0] = std::min(lowest[0], f[kLeftAnkle].y());
    lowest[1] = std::min(lowest[1], f[kRightAnkle].y());
  }
  double sum = 0;
  int planted = 0;
  for (size_t t = 0; t + 1 < p.size(); ++t) {
    const int side = p[t][kLeftAnkle].y() <= p[t][kRightAnkle].y() ? 0 : 1;
    const int k = side == 0 ? kLeftAnkle : kRightAnkle;
    if (p[t][k].y() > lowest[side] + kPlantedHeightM) continue;
    const Eigen::Vector3d d = p[t + 1][k] - p[t][k];
    sum += std::hypot(d.x(), d.z()) * kStatsFps;
    ++planted;
  }
  if (planted == 0) return std::nullopt;
  return sum / planted;
}

nlohmann::json optional_json(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); }

}  // namespace

const std::vector<std::string>& motion_stat_names() {
  static const std::vector<std::string> names = {"speed_mps", "stops_per_s", "pose_var_m2", "distinct_key_poses",
                                                 "planted_ankle_speed_mps", "beat_align"};
  return names;
}

std::optional<double> MotionStats::at(const std::string& name) const {
  if (name == "speed_mps") return speed_mps;
  if (name == "stops_per_s") return stops_per_s;
  if (name == "pose_var_m2") return pose_var_m2;
  if (name == "distinct_key_poses") return distinct_key_poses;
  if (name == "planted_ankle_speed_mps") return planted_ankle_speed_mps;
  if (name == "beat_align") return beat_align;
  throw std::runtime_error("motion statistics: no figure '" + name + "'");
}

MotionStats motion_stats(const motion::Motion& m, const std::string& what) {
  if (!on_smpl_skeleton(m)) throw std::runtime_error(what + ": motion statistics need the SMPL skeleton");
  if (!(m.fps > 0)) throw std::runtime_error(what + ": frame rate " + std::to_string(m.fps) + " is not positive");
  const motion::Motion r = m.fps == float(kStatsFps) ? m : motion::resample(m, float(kStatsFps));
  if (r.frames() < 2)
    throw std::runtime_error(what + ": " + std::to_string(r.frames()) + " frame(s) at 30 fps; motion statistics need 2");
  const std::vector<Pose> p = stats_positions(r);
  const int T = r.frames();

  MotionStats s;
  std::vector<double> pair_speed(T - 1, 0.0);
  for (int t = 0; t + 1 < T; ++t) {
    for (int k = 0; k < kStatsJoints; ++k) pair_speed[t] += (p[t + 1][k] - p[t][k]).norm() * kStatsFps;
    pair_speed[t] /= kStatsJoints;
    s.speed_mps += pair_speed[t];
  }
  s.speed_mps /= T - 1;
  s.stops_per_s = local_minima(gaussian_smooth(pair_speed, 1.0), 2).size() / r.duration();

  std::vector<Pose> relative(T);
  std::transform(p.begin(), p.end(), relative.begin(), root_relative);
  double squares = 0;
  for (int k = 0; k < kStatsJoints; ++k) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Pose& f : relative) mean += f[k];
    mean /= T;
    for (const Pose& f : relative) squares += (f[k] - mean).squaredNorm();
    for (int a = 0; a < 3; ++a) s.mean_pose[3 * k + a] = mean[a];
  }
  s.pose_var_m2 = squares / (double(T) * kStatsJoints * 3);
  s.distinct_key_poses = distinct_key_poses(relative, r.beats);
  s.planted_ankle_speed_mps = planted_ankle_speed(p);
  // Bailando's BA against the motion's own music beats, when it has some inside it.
  const bool beats_inside = std::any_of(r.beats.begin(), r.beats.end(), [&](double b) { return b >= 0 && b <= r.duration(); });
  if (beats_inside && T >= 3) s.beat_align = eval::beat_align(sequence_from_motion(r, what), BeatAlignVariant::kBailando);
  return s;
}

SetStats set_stats(std::vector<std::pair<std::string, MotionStats>> dances) {
  SetStats out;
  out.dances = std::move(dances);
  for (const std::string& name : motion_stat_names()) {
    std::vector<double> values;
    for (const auto& [dance, s] : out.dances)
      if (const auto v = s.at(name)) values.push_back(*v);
    std::optional<FigureSummary> summary;
    if (!values.empty()) {
      const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
      summary = FigureSummary{median(values), *lo, *hi, int(values.size())};
    }
    out.summary.emplace_back(name, summary);
  }
  const size_t n = out.dances.size();
  if (n >= 2) {
    double sum = 0;
    for (size_t a = 0; a < n; ++a)
      for (size_t b = a + 1; b < n; ++b)
        sum += mean_joint_distance(as_pose(out.dances[a].second.mean_pose), as_pose(out.dances[b].second.mean_pose));
    out.between_dance_distance_m = sum / (n * (n - 1) / 2);
  }
  return out;
}

nlohmann::json to_json(const SetStats& s) {
  nlohmann::json j = {{"count", s.dances.size()}, {"between_dance_distance_m", optional_json(s.between_dance_distance_m)}};
  for (const auto& [name, summary] : s.summary) {
    j["median"][name] = summary ? nlohmann::json(summary->median) : nlohmann::json();
    j["min"][name] = summary ? nlohmann::json(summary->min) : nlohmann::json();
    j["max"][name] = summary ? nlohmann::json(summary->max) : nlohmann::json();
  }
  j["dances"] = nlohmann::json::object();
  for (const auto& [dance, stats] : s.dances)
    for (const std::string& name : motion_stat_names()) j["dances"][dance][name] = optional_json(stats.at(name));
  return j;
}

std::string format_motion_stats(const SetStats& s, const std::string& title) {
  int width = 12;  // the label column fits the longest dance name
  for (const auto& [dance, stats] : s.dances) width = std::max(width, int(dance.size()) + 1);
  std::string out = title + "\n";
  char buf[128];
  std::snprintf(buf, sizeof buf, "%-*s %10s %10s %10s %10s %10s %10s\n", width, "", "speed m/s", "stops/s", "var m2",
                "key poses", "ankle m/s", "BA");
  out += buf;
  const auto row = [&](const std::string& label, const std::vector<std::optional<double>>& values) {
    out += label + std::string(width - label.size(), ' ');
    for (const auto& v : values) {
      if (v) std::snprintf(buf, sizeof buf, " %10.4f", *v);
      else std::snprintf(buf, sizeof buf, " %10s", "-");
      out += buf;
    }
    out += "\n";
  };
  for (const auto& [dance, stats] : s.dances) {
    std::vector<std::optional<double>> values;
    for (const std::string& name : motion_stat_names()) values.push_back(stats.at(name));
    row(dance, values);
  }
  const std::pair<const char*, double FigureSummary::*> summary_rows[] = {
      {"median", &FigureSummary::median}, {"min", &FigureSummary::min}, {"max", &FigureSummary::max}};
  for (const auto& [label, field] : summary_rows) {
    std::vector<std::optional<double>> values;
    for (const auto& [name, summary] : s.summary)
      values.push_back(summary ? std::optional<double>((*summary).*field) : std::nullopt);
    row(label, values);
  }
  if (s.between_dance_distance_m)
    std::snprintf(buf, sizeof buf, "between-dance distance of mean poses: %.4f m (%zu dances)\n",
                  *s.between_dance_distance_m, s.dances.size());
  else
    std::snprintf(buf, sizeof buf, "between-dance distance of mean poses: - (needs 2 dances, %zu given)\n",
                  s.dances.size());
  out += buf;
  return out;
}

motion::Motion scale_to_head_height(const motion::Motion& m, const std::string& what, double head_height_m) {
  if (!on_smpl_skeleton(m)) throw std::runtime_error(what + ": head-height scaling needs the SMPL skeleton");
  if (m.frames() == 0) throw std::runtime_error(what + ": no frames");
  std::vector<double> heights;
  for (const Pose& f : stats_positions(m))
    heights.push_back(f[kHead].y() - std::min(f[kLeftAnkle].y(), f[kRightAnkle].y()));
  const double h = median(heights);
  if (!(h > 0)) throw std::runtime_error(what + ": median head height above the ankles " + std::to_string(h) + " m is not positive");
  const float scale = float(head_height_m / h);
  motion::Motion out = m;
  for (auto& o : out.skeleton.offsets) o *= scale;
  for (auto& r : out.root_positions) r *= scale;
  return out;
}

motion::Motion stats_motion(const motion::Motion& m, const std::string& what) {
  if (on_smpl_skeleton(m)) return m;
  return scale_to_head_height(data::retarget_to_smpl(m, what), what);
}

motion::Motion load_stats_motion(const std::string& path, const std::vector<data::ClipInfo>& catalogue) {
  const std::string file = std::filesystem::path(path).filename().string();
  for (const data::ClipInfo& clip : catalogue)
    if (clip.file == file)
      return scale_to_head_height(data::load_clip(std::filesystem::path(path).parent_path().string(), clip), path);
  return stats_motion(motion::read_motion(path), path);
}

}  // namespace dancenet::eval
