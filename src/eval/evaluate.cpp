// The Table-1-style evaluation of a set of dances (see evaluate.hpp).
#include "dancenet/eval/evaluate.hpp"

#include "dancenet/core/threads.hpp"
#include "dancenet/eval/baselines.hpp"
#include "dancenet/eval/distribution.hpp"
#include "dancenet/eval/fid.hpp"
#include "dancenet/eval/pfc.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>

namespace dancenet::eval {
namespace {

double mean_over(const std::vector<Sequence>& dances, const std::function<double(const Sequence&)>& f) {
  double sum = 0;
  for (const auto& d : dances) sum += f(d);
  return sum / double(dances.size());
}

Eigen::MatrixXd stack_features(const std::vector<Sequence>& dances, const FeatureOptions& o, bool kinetic) {
  Eigen::MatrixXd out(dances.size(), kinetic ? 72 : 32);
  core::parallel_for_each(int(dances.size()), [&](int i) {  // one dance per thread, each its own row
    const Sequence p = prepare_for_features(dances[i], o);
    out.row(i) = kinetic ? kinetic_features(p, o.kinetic).transpose() : geometric_features(p).transpose();
  });
  return out;
}

void check_set(const std::vector<Sequence>& dances, const char* which) {
  for (const auto& d : dances) {
    check_positions(d, 3, which);
    check_smpl(d, which);
    if (d.parameters.rows() == 0)
      throw std::runtime_error(std::string(which) + ": " + describe(d) + ": no joint parameters (needed by NPSS)");
    if (d.parameters.rows() != d.frames())
      throw std::runtime_error(std::string(which) + ": " + describe(d) + ": " + std::to_string(d.parameters.rows()) +
                               " parameter frames but " + std::to_string(d.frames()) + " position frames");
  }
}

// Scores `a` as if generated, against `b` as ground truth (pairs index by index).
EvalRow score(const std::vector<Sequence>& a, const std::vector<Sequence>& b, const EvalOptions& o) {
  std::vector<Eigen::MatrixXd> pa, pb;
  for (size_t i = 0; i < a.size(); ++i) {
    const int t = std::min(a[i].frames(), b[i].frames());
    pa.push_back(a[i].parameters.topRows(t));
    pb.push_back(b[i].parameters.topRows(t));
  }
  const FeatureScores k = feature_scores(stack_features(a, o.features, true), stack_features(b, o.features, true), "FID_k");
  const FeatureScores g = feature_scores(stack_features(a, o.features, false), stack_features(b, o.features, false), "FID_g");
  EvalRow row;
  row.values = {
      {"NPSS", npss(pa, pb, o.npss_spectrum)},
      {"PFD", position_frechet_distance(a, b)},
      {"VFD", velocity_frechet_distance(a, b)},
      {"PVar", position_variance(a)},
      {"BC", mean_over(a, [&](const Sequence& s) { return beat_consistency(s, o.beat_sigma_frames); })},
      {"BA", mean_over(a, [&](const Sequence& s) { return beat_align(s, o.beat_align, o.beat_sigma_frames); })},
      {"FID_k", k.fid},
      {"FID_g", g.fid},
      {"Div_k", k.diversity},
      {"Div_g", g.diversity},
      {"PFC", physical_foot_contact(a)},
  };
  return row;
}

}  // namespace

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> names = {"NPSS",  "PFD",   "VFD",   "PVar",  "BC", "BA",
                                                 "FID_k", "FID_g", "Div_k", "Div_g", "PFC"};
  return names;
}

double EvalRow::at(const std::string& metric) const {
  for (const auto& [k, v] : values)
    if (k == metric) return v;
  throw std::runtime_error("unknown metric '" + metric + "'");
}

EvalTable evaluate(const std::vector<Sequence>& generated, const std::vector<Sequence>& ground_truth,
                   const EvalOptions& options) {
  if (generated.size() != ground_truth.size())
    throw std::runtime_error("eval: " + std::to_string(generated.size()) + " generated dances for " +
                             std::to_string(ground_truth.size()) + " ground-truth dances");
  if (generated.size() < 2)
    throw std::runtime_error("eval: needs at least 2 songs (FID, diversity and PVar compare dances), got " +
                             std::to_string(generated.size()));
  check_set(generated, "eval (generated)");
  check_set(ground_truth, "eval (ground truth)");
  EvalTable table;
  table.songs = static_cast<int>(generated.size());
  table.options = options;
  table.generated = score(generated, ground_truth, options);
  table.ground_truth = score(ground_truth, ground_truth, options);
  return table;
}

void add_baselines(EvalTable& table, const std::vector<Sequence>& ground_truth, unsigned seed) {
  check_set(ground_truth, "eval (ground truth)");
  table.baselines.emplace_back("mean pose", score(mean_pose_baseline(ground_truth), ground_truth, table.options));
  table.baselines.emplace_back("random key poses",
                               score(random_key_pose_baseline(ground_truth, seed), ground_truth, table.options));
}

nlohmann::json to_json(const EvalTable& table) {
  auto row = [](const EvalRow& r) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [k, v] : r.values) j[k] = v;
    return j;
  };
  const auto& o = table.options;
  nlohmann::json out = {{"metrics", row(table.generated)},
          {"ground_truth", row(table.ground_truth)},
          {"songs", table.songs},
          {"options",
           {{"npss_spectrum", o.npss_spectrum == NpssSpectrum::kPower ? "power" : "reference-real-part"},
            {"beat_align", to_string(o.beat_align)},
            {"beat_sigma_frames", o.beat_sigma_frames},
            {"kinetic_frame_time", o.features.kinetic.frame_time},
            {"acceleration_slip", o.features.kinetic.acceleration_slip},
            {"feature_max_frames", o.features.max_frames}}}};
  for (const auto& [name, r] : table.baselines) out["baselines"][name] = row(r);
  return out;
}

std::string format_table(const EvalTable& table) {
  std::string out;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%-18s", "");
  out += buf;
  for (const auto& name : metric_names()) {
    std::snprintf(buf, sizeof buf, "%10s", name.c_str());
    out += buf;
  }
  out += "\n";
  std::vector<std::pair<std::string, const EvalRow*>> rows = {{"generated", &table.generated},
                                                               {"ground truth", &table.ground_truth}};
  for (const auto& [name, r] : table.baselines) rows.emplace_back(name, &r);
  for (const auto& [name, r] : rows) {
    std::snprintf(buf, sizeof buf, "%-18s", name.c_str());
    out += buf;
    for (const auto& [k, v] : r->values) {
      std::snprintf(buf, sizeof buf, std::abs(v) < 1e6 ? " %9.4f" : " %9.3g", v);
      out += buf;
    }
    out += "\n";
  }
  return out;
}

}  // namespace dancenet::eval
