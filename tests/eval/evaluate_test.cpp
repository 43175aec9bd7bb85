// The whole evaluation: table layout, the ground-truth row, JSON, and input checks.
#include "dancenet/eval/evaluate.hpp"

#include "eval/test_motions.hpp"

#include <gtest/gtest.h>

#include <random>

namespace dancenet::eval {
namespace {

// Three songs' dances: speed dips with different periods, a little noise, beats on the dips.
std::vector<Sequence> songs(unsigned seed, int shift) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 0.003);
  std::vector<Sequence> out;
  for (int i = 0; i < 3; ++i) {
    Sequence s = testing::speed_dips(90, 8 + i, 15 + i);
    s.name = "song" + std::to_string(i);
    for (int k = 0; k < s.positions.size(); ++k) s.positions.data()[k] += n(rng);
    for (int k = 0; k < s.parameters.size(); ++k) s.parameters.data()[k] = std::sin(0.1 * k * (i + 1)) + n(rng);
    for (int b = 8 + i + shift; b < 90; b += 15 + i) s.beats.push_back(b / 30.0);
    out.push_back(std::move(s));
  }
  return out;
}

TEST(Evaluate, TableHasTheMetricsInOrder) {
  const EvalTable t = evaluate(songs(1, 0), songs(2, 0));
  ASSERT_EQ(t.generated.values.size(), metric_names().size());
  for (size_t i = 0; i < metric_names().size(); ++i) EXPECT_EQ(t.generated.values[i].first, metric_names()[i]);
  EXPECT_EQ(metric_names()[0], "NPSS");
  EXPECT_EQ(metric_names()[4], "BC");
  EXPECT_EQ(t.songs, 3);
  EXPECT_THROW(t.generated.at("nope"), std::runtime_error);
}

TEST(Evaluate, GroundTruthRowHasZeroDistances) {
  const EvalTable t = evaluate(songs(1, 5), songs(2, 0));
  for (const char* m : {"NPSS", "PFD", "VFD", "FID_k", "FID_g"}) EXPECT_NEAR(t.ground_truth.at(m), 0, 1e-6) << m;
  EXPECT_GT(t.ground_truth.at("PVar"), 0);
  // The ground truth's dips sit on its beats; the generated dances' beats are 5 frames late.
  EXPECT_GT(t.ground_truth.at("BC"), 0.9);
  EXPECT_LT(t.generated.at("BC"), t.ground_truth.at("BC"));
  EXPECT_GT(t.generated.at("PFD"), 0);
}

TEST(Evaluate, JsonAndText) {
  const EvalTable t = evaluate(songs(1, 0), songs(2, 0));
  const nlohmann::json j = to_json(t);
  EXPECT_EQ(j["songs"], 3);
  for (const auto& m : metric_names()) {
    EXPECT_TRUE(j["metrics"].contains(m)) << m;
    EXPECT_TRUE(j["ground_truth"].contains(m)) << m;
  }
  EXPECT_EQ(j["options"]["beat_align"], "fact");
  const std::string text = format_table(t);
  EXPECT_NE(text.find("generated"), std::string::npos);
  EXPECT_NE(text.find("ground truth"), std::string::npos);
  EXPECT_NE(text.find("FID_k"), std::string::npos);
}

TEST(Evaluate, RealPartNpssOptionIsUsed) {
  EvalOptions o;
  o.npss_spectrum = NpssSpectrum::kReferenceRealPart;
  const double real = evaluate(songs(1, 0), songs(2, 0), o).generated.at("NPSS");
  const double power = evaluate(songs(1, 0), songs(2, 0)).generated.at("NPSS");
  EXPECT_NE(real, power);
}

TEST(Evaluate, BadInputThrowsNamingTheDance) {
  EXPECT_THROW(evaluate(songs(1, 0), {}), std::runtime_error);
  auto one = songs(1, 0);
  one.resize(1);
  EXPECT_THROW(evaluate(one, one), std::runtime_error);
  auto gen = songs(1, 0);
  gen[1].parameters.resize(0, 0);
  try {
    evaluate(gen, songs(2, 0));
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("song1"), std::string::npos) << e.what();
  }
  gen = songs(1, 0);
  gen[2].positions(4, 7) = std::nan("");
  EXPECT_THROW(evaluate(gen, songs(2, 0)), std::runtime_error);
}

}  // namespace
}  // namespace dancenet::eval
