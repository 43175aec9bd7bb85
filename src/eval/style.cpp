// The nearest-style check (see style.hpp).
#include "dancenet/eval/style.hpp"

#include "dancenet/core/json_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dancenet::eval {

StyleVocabulary read_style_vocabulary(const std::string& path) {
  const nlohmann::json j = core::read_json_file(path, "style vocabulary");
  if (!j.is_object() || !j.contains("styles") || !j["styles"].is_object() || j["styles"].empty())
    throw std::runtime_error(path + ": style vocabulary has no 'styles' object");
  StyleVocabulary v;
  for (const auto& [name, style] : j["styles"].items()) {
    const std::string where = path + ": style '" + name + "'";
    if (!style.is_object() || !style.contains("moves") || !style["moves"].is_array() || style["moves"].empty())
      throw std::runtime_error(where + " has no moves");
    for (const auto& move : style["moves"]) {
      const auto* rots = move.is_object() && move.contains("local_rotations") ? &move["local_rotations"] : nullptr;
      if (!rots || !rots->is_array() || rots->size() != 24)
        throw std::runtime_error(where + ": a move without 24 'local_rotations'");
      JointRotations pose;
      for (const auto& q : *rots) {
        if (!q.is_array() || q.size() != 4 || !std::all_of(q.begin(), q.end(), [](const auto& x) { return x.is_number(); }))
          throw std::runtime_error(where + ": a rotation is not 4 numbers [x, y, z, w]");
        const Eigen::Quaterniond r(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
        if (!std::isfinite(r.norm()) || std::abs(r.norm() - 1.0) > 1e-3)
          throw std::runtime_error(where + ": a rotation is not a unit quaternion");
        pose.push_back(r.normalized());
      }
      v.styles[name].push_back(std::move(pose));
    }
  }
  return v;
}

double pose_distance_deg(const JointRotations& a, const JointRotations& b) {
  if (a.size() != b.size() || a.empty()) throw std::runtime_error("pose_distance_deg: poses of different joint counts");
  double sum = 0;
  for (size_t j = 0; j < a.size(); ++j) sum += 2.0 * std::acos(std::min(1.0, std::abs(a[j].dot(b[j]))));
  return sum / double(a.size()) * 180.0 / 3.14159265358979323846;
}

std::vector<JointRotations> key_poses_at_beats(const Sequence& dance) {
  check_smpl(dance, "style check");
  if (dance.parameters.rows() != dance.frames() || dance.parameters.cols() != 7 * 24)
    throw std::runtime_error(describe(dance) + ": the style check needs its pose vectors (T × 168)");
  std::vector<JointRotations> out;
  for (double b : dance.beats) {
    const long f = std::lround(b * dance.fps);
    if (f < 0 || f >= dance.frames()) continue;
    JointRotations pose;
    for (int j = 0; j < 24; ++j) {
      const auto q = dance.parameters.block<1, 4>(f, 7 * j + 3);
      pose.push_back(Eigen::Quaterniond(q(3), q(0), q(1), q(2)).normalized());
    }
    out.push_back(std::move(pose));
  }
  return out;
}

std::string nearest_style(const std::vector<JointRotations>& key_poses, const StyleVocabulary& vocabulary,
                          std::map<std::string, double>* means) {
  if (key_poses.empty()) throw std::runtime_error("style check: the dance has no key poses (no beats inside it)");
  if (vocabulary.styles.empty()) throw std::runtime_error("style check: the vocabulary has no styles");
  std::string best;
  double best_mean = std::numeric_limits<double>::infinity();
  for (const auto& [name, poses] : vocabulary.styles) {
    double sum = 0;
    for (const JointRotations& k : key_poses) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const JointRotations& p : poses) nearest = std::min(nearest, pose_distance_deg(k, p));
      sum += nearest;
    }
    const double mean = sum / double(key_poses.size());
    if (means) (*means)[name] = mean;
    if (mean < best_mean) best_mean = mean, best = name;
  }
  return best;
}

double style_accuracy(const std::vector<Sequence>& dances, const std::vector<std::string>& styles,
                      const StyleVocabulary& vocabulary) {
  if (dances.empty()) throw std::runtime_error("style check: no dances to score");
  if (dances.size() != styles.size())
    throw std::runtime_error("style check: " + std::to_string(dances.size()) + " dances but " +
                             std::to_string(styles.size()) + " style labels");
  int nearest = 0;
  for (size_t i = 0; i < dances.size(); ++i) {
    if (!vocabulary.styles.count(styles[i]))
      throw std::runtime_error("style check: " + describe(dances[i]) + " is labelled '" + styles[i] +
                               "', a style the vocabulary does not list");
    nearest += nearest_style(key_poses_at_beats(dances[i]), vocabulary) == styles[i];
  }
  return double(nearest) / double(dances.size());
}

}  // namespace dancenet::eval
