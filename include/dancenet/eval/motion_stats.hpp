// Motion statistics: a few plain numbers that tell whether a dance moves like people (how
// fast the body moves, how often it pauses, how far it strays from its average pose, how many
// different poses it strikes on the beats, whether planted feet stay put, how different the
// dances of a set are). Unlike the metrics of evaluate.hpp they need no ground truth, so the
// same figures describe generated dances, training data and real motion capture alike; the
// real clips' values (docs/eval.md, "Motion statistics") are the yardstick.
//
// Definitions (fixed by the issue that asked for them). Every figure uses the 15 main SMPL
// joints (pelvis 0, hips 1 2, knees 4 5, ankles 7 8, Spine3 9, head 15, shoulders 16 17,
// elbows 18 19, wrists 20 21), world positions in metres from forward kinematics, at 30 fps
// (a motion at another rate is resampled first, motion::resample). "Root-relative" means
// joint − pelvis. A frame pair is frames (t, t+1), t = 0 … T−2.
//   speed_mps        mean over the 15 joints and all frame pairs of |p(t+1) − p(t)|·fps.
//   stops_per_s      v(t) = mean joint speed of frame pair t, smoothed with a Gaussian of σ = 1
//                    frame (gaussian_smooth, scipy's reflect borders); its local minima of
//                    order 2 (local_minima: lower than the 2 values on each side, indices
//                    clipped at the ends as scipy's argrelextrema does), counted, divided by
//                    the duration (T−1)/fps in seconds.
//   pose_var_m2      the population variance over frames of each root-relative joint
//                    coordinate, averaged over the 15 joints and 3 axes (m²).
//   distinct_key_poses  the root-relative 15-joint pose at each music beat (the nearest frame;
//                    beats outside the motion are skipped), clustered greedily in beat order: a
//                    pose joins the first cluster whose representative (its first member) lies
//                    within 8 cm mean joint distance (mean over joints of the Euclidean
//                    distance), else it founds a cluster; the figure is clusters / beats.
//                    Absent when no beat falls inside the motion.
//   planted_ankle_speed_mps  per frame the lower ankle (smaller y); it is planted when its
//                    height is within 3 cm of that ankle's lowest height over the clip; the
//                    figure is the mean horizontal (x, z) speed of that ankle over the frame
//                    pairs (t, t+1) whose first frame t is planted. Absent when none is.
//   beat_align       Bailando's beat-align score (eval/beats.hpp, variant "bailando") of the
//                    motion against its own music beats (Motion::beats); absent without beats.
//   between_dance_distance_m  (a set figure) each dance's mean root-relative pose (over
//                    frames, 15 × 3); the mean over all pairs of dances of the mean joint
//                    distance between their mean poses. Absent with fewer than 2 dances.
//
// Input. The figures are defined on the SMPL skeleton at human size. A motion read from a
// file on another skeleton (BVH mocap of any rig) is first retargeted (data::retarget_to_smpl)
// and then scaled so that its median head height above the lower ankle is 1.45 m
// (stats_motion, load_stats_motion); motions already on the SMPL skeleton (our JSON,
// PhantomDance JSON, AIST++ pkl, generated dances) are taken as they are.
#pragma once

#include "dancenet/data/mocap_clips.hpp"
#include "dancenet/motion/motion.hpp"
#include "dancenet/motion/skeleton.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dancenet::eval {

inline constexpr int kStatsJoints = 15;
// The SMPL indices of the 15 joints, pelvis first.
inline constexpr std::array<int, kStatsJoints> kStatsJointIndex = motion::kSmplMainJoints;
inline constexpr double kStatsFps = 30.0;
inline constexpr double kHeadHeightM = 1.45;  // stats_motion's target height, head above the lower ankle

struct MotionStats {
  double speed_mps = 0;
  double stops_per_s = 0;
  double pose_var_m2 = 0;
  std::optional<double> distinct_key_poses;       // none without beats inside the motion
  std::optional<double> planted_ankle_speed_mps;  // none without a planted frame pair
  std::optional<double> beat_align;               // Bailando's BA (eval/beats.hpp); none without beats
  std::array<double, 3 * kStatsJoints> mean_pose{};  // mean root-relative pose (set_stats' distance), metres

  // The figure called `name` (motion_stat_names()); throws std::runtime_error for another name.
  std::optional<double> at(const std::string& name) const;
};

// The per-dance figures' names in report order: speed_mps, stops_per_s, pose_var_m2,
// distinct_key_poses, planted_ankle_speed_mps, beat_align.
const std::vector<std::string>& motion_stat_names();

// The figures of one dance. `m` must be on the SMPL skeleton (motion::smpl_skeleton()'s joint
// names, in order) with at least 2 frames; any fps. Throws std::runtime_error naming `what`
// otherwise.
MotionStats motion_stats(const motion::Motion& m, const std::string& what = "motion");

// Median, smallest and largest value of one figure over the dances that have it.
struct FigureSummary {
  double median = 0, min = 0, max = 0;
  int dances = 0;  // how many dances have the figure (distinct_key_poses needs beats)
};

struct SetStats {
  std::vector<std::pair<std::string, MotionStats>> dances;                   // as given
  std::vector<std::pair<std::string, std::optional<FigureSummary>>> summary;  // per figure, none when no dance has it
  std::optional<double> between_dance_distance_m;                             // none with < 2 dances
};

// The summaries and the between-dance distance of named dances (the median of an even count
// is the mean of the middle two).
SetStats set_stats(std::vector<std::pair<std::string, MotionStats>> dances);

// {"median": {figure: x|null}, "min": {…}, "max": {…}, "between_dance_distance_m": x|null,
//  "dances": {name: {figure: x|null}}, "count": N}; an absent figure is null.
nlohmann::json to_json(const SetStats& s);

// A fixed-width table titled `title`: one row per dance, then median, min and max rows, then
// the between-dance distance line. An absent figure prints as "-".
std::string format_motion_stats(const SetStats& s, const std::string& title);

// `m` on the SMPL skeleton, ready for motion_stats: returned as it is when already on it, else
// retargeted (data::retarget_to_smpl) and scaled (scale_to_head_height). Throws
// std::runtime_error naming `what` when it cannot be retargeted.
motion::Motion stats_motion(const motion::Motion& m, const std::string& what);

// The SMPL motion `m` scaled uniformly (skeleton offsets and root positions, about the origin)
// so that the median over frames of (head y − the lower ankle's y) is `head_height_m`. Throws
// std::runtime_error naming `what` when that median is not positive.
motion::Motion scale_to_head_height(const motion::Motion& m, const std::string& what,
                                    double head_height_m = kHeadHeightM);

// The motion file `path` as motion_stats takes it: when `catalogue` (data::read_clip_catalogue
// of the file's folder) lists the file by name, data::load_clip (true rate, bad frames dropped,
// retargeted) then scale_to_head_height; otherwise motion::read_motion then stats_motion.
// Throws std::runtime_error naming the file.
motion::Motion load_stats_motion(const std::string& path, const std::vector<data::ClipInfo>& catalogue);

}  // namespace dancenet::eval
