// The C++ metrics against the independent numpy/scipy reference (tools/eval_reference.py) on
// the committed fixture dances: every value agrees to 1e-4 relative.
#include "dancenet/eval/beats.hpp"
#include "dancenet/eval/evaluate.hpp"
#include "dancenet/eval/features.hpp"
#include "dancenet/eval/npss.hpp"
#include "dancenet/eval/pfc.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

namespace dancenet::eval {
namespace {

nlohmann::json read_json(const std::string& name) {
  std::ifstream in(std::string(DANCENET_TEST_DATA) + "/eval/" + name);
  if (!in) throw std::runtime_error("cannot open fixture " + name);
  return nlohmann::json::parse(in);
}

std::vector<Sequence> dances(const nlohmann::json& list) {
  std::vector<Sequence> out;
  for (const auto& d : list) {
    Sequence s;
    s.name = d["name"];
    s.fps = d["fps"];
    s.joints = 24;
    const auto& pos = d["positions"];
    const auto& par = d["parameters"];
    s.positions.resize(pos.size(), 72);
    s.parameters.resize(par.size(), par[0].size());
    for (size_t t = 0; t < pos.size(); ++t)
      for (int c = 0; c < 72; ++c) s.positions(t, c) = pos[t][c];
    for (size_t t = 0; t < par.size(); ++t)
      for (size_t c = 0; c < par[t].size(); ++c) s.parameters(t, c) = par[t][c];
    s.beats = d["beats"].get<std::vector<double>>();
    out.push_back(std::move(s));
  }
  return out;
}

// 1e-4 relative; values that are zero by definition (GT against itself) within `floor`.
void expect_close(double actual, double expected, const std::string& what, double floor = 1e-9) {
  EXPECT_LE(std::abs(actual - expected), 1e-4 * std::abs(expected) + floor)
      << what << ": C++ " << actual << ", reference " << expected;
}

class Reference : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const nlohmann::json motions = read_json("motions.json");
    generated_ = new std::vector<Sequence>(dances(motions["generated"]));
    ground_truth_ = new std::vector<Sequence>(dances(motions["ground_truth"]));
    expected_ = new nlohmann::json(read_json("expected.json"));
  }
  static void TearDownTestSuite() {
    delete generated_;
    delete ground_truth_;
    delete expected_;
  }
  static inline std::vector<Sequence>* generated_ = nullptr;
  static inline std::vector<Sequence>* ground_truth_ = nullptr;
  static inline nlohmann::json* expected_ = nullptr;
};

TEST_F(Reference, FixturesLoaded) {
  ASSERT_EQ(generated_->size(), 5u);
  ASSERT_EQ(ground_truth_->size(), 5u);
  EXPECT_EQ((*generated_)[0].name, (*ground_truth_)[0].name);  // pairs are the same song
}

// Runs `check(dance, expected entry, label)` over both sets; the reference keys dances "set/name".
template <class F>
void for_each_dance(const std::vector<Sequence>& gen, const std::vector<Sequence>& gt, const nlohmann::json& e, F check) {
  for (const auto& [set, list] : {std::pair{"generated", &gen}, std::pair{"ground_truth", &gt}})
    for (const Sequence& s : *list) {
      const std::string key = std::string(set) + "/" + s.name;
      ASSERT_TRUE(e["per_dance"].contains(key)) << key;
      check(s, e["per_dance"][key], key);
    }
}

TEST_F(Reference, PerDanceBeatScoresAndPfc) {
  for_each_dance(*generated_, *ground_truth_, *expected_, [](const Sequence& s, const nlohmann::json& e, const std::string& k) {
    expect_close(beat_consistency(s), e["BC"], k + " BC");
    expect_close(beat_align(s, BeatAlignVariant::kFact), e["BA_fact"], k + " BA fact");
    expect_close(beat_align(s, BeatAlignVariant::kBailando), e["BA_bailando"], k + " BA bailando");
    expect_close(foot_contact_score(s), e["PFC_score"], k + " PFC");
  });
}

TEST_F(Reference, PerDanceFeatures) {
  for_each_dance(*generated_, *ground_truth_, *expected_, [](const Sequence& s, const nlohmann::json& e, const std::string& k) {
    const Sequence p = prepare_for_features(s, FeatureOptions{});
    KineticOptions slip;
    slip.acceleration_slip = true;
    const Eigen::VectorXd kin = kinetic_features(p), kin_slip = kinetic_features(p, slip), geo = geometric_features(p);
    for (int i = 0; i < 72; ++i) {
      expect_close(kin[i], e["kinetic"][i], k + " kinetic " + std::to_string(i));
      expect_close(kin_slip[i], e["kinetic_slip"][i], k + " kinetic (slip) " + std::to_string(i));
    }
    for (int i = 0; i < 32; ++i) expect_close(geo[i], e["geometric"][i], k + " geometric " + std::to_string(i));
  });
}

TEST_F(Reference, Npss) {
  std::vector<Eigen::MatrixXd> gen, gt;
  for (size_t i = 0; i < generated_->size(); ++i) {
    const int t = std::min((*generated_)[i].frames(), (*ground_truth_)[i].frames());
    gen.push_back((*generated_)[i].parameters.topRows(t));
    gt.push_back((*ground_truth_)[i].parameters.topRows(t));
  }
  expect_close(npss(gen, gt), (*expected_)["npss_power"], "NPSS |F|^2");
  expect_close(npss(gen, gt, NpssSpectrum::kReferenceRealPart), (*expected_)["npss_real_part"], "NPSS Re(F)^2");
}

TEST_F(Reference, EvaluateTable) {
  const EvalTable table = evaluate(*generated_, *ground_truth_);
  for (const auto& [row, name] : {std::pair{&table.generated, "generated"}, std::pair{&table.ground_truth, "ground_truth"}}) {
    const auto& e = (*expected_)["table"][name];
    for (const auto& metric : metric_names()) {
      // GT-against-itself distances are 0 up to each side's round-off (scipy's sqrtm leaves ~1e-5).
      const double floor = std::string(name) == "ground_truth" ? 1e-4 : 1e-9;
      expect_close(row->at(metric), e[metric], std::string(name) + " " + metric, floor);
    }
  }
  EvalOptions o;
  o.beat_align = BeatAlignVariant::kBailando;
  expect_close(evaluate(*generated_, *ground_truth_, o).generated.at("BA"), (*expected_)["table_bailando_ba"],
               "BA (bailando) in the table");
}

}  // namespace
}  // namespace dancenet::eval
