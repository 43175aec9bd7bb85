// The bar model's fit (bar_fit.hpp): its gradient against finite differences, that it finds a
// template planted in generated cues and tells their bars on songs it did not see, and the
// true grid read off a song's downbeats.
#include "dancenet/audio/bar_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <stdexcept>

namespace dancenet::audio {
namespace {

// Cues of `n` beats in bars of m with the downbeat at `phase`: noise, plus a harmony change and
// a bass note on each downbeat, and (in 4/4) a snare's high onset on beats 2 and 4.
BarCues planted(int n, int m, int phase, std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  BarCues c(n, kNumBarCues);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < kNumBarCues; ++k) c(i, k) = g(rng);
    const int pos = ((i - phase) % m + m) % m;
    if (pos == 0) c(i, kHarmonyChange) += 1.0, c(i, kBassOnset) += 1.0;
    if (m == 4 && pos % 2 == 1) c(i, kHighOnset) += 1.0;
  }
  return c;
}

// Songs of both meters (one in three in 3/4) and every phase; `meters` limits them to one.
std::vector<BarExample> songs(int count, std::mt19937& rng, int only_meter = 0) {
  std::vector<BarExample> out;
  for (int s = 0; s < count; ++s) {
    const int m = only_meter ? only_meter : s % 3 == 0 ? 3 : 4, phase = (s / 3) % m;
    out.push_back({planted(48, m, phase, rng), {m, phase}});
  }
  return out;
}

TEST(BarFit, GradientMatchesFiniteDifferences) {
  std::mt19937 rng(3);
  const std::vector<BarExample> data = songs(6, rng);
  // A model away from the optimum, every parameter nonzero.
  BarModel model;
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int m : {3, 4}) {
    MeterTemplate t;
    t.beats_per_bar = m;
    t.position_weights.resize(m, kNumBarCues);
    for (int k = 0; k < m; ++k)
      for (int c = 0; c < kNumBarCues; ++c) t.position_weights(k, c) = u(rng);
    for (int c = 0; c < kNumBarCues; ++c) t.repeat_weights(c) = u(rng);
    t.bias = u(rng);  // the first meter's too: the fit packs the others' relative to it
    model.meters.push_back(t);
  }
  std::vector<double> grad;
  bar_fit_loss(model, data, 0.7, &grad);
  ASSERT_EQ(grad.size(), size_t((3 + 1 + 4 + 1) * kNumBarCues + 1));
  // Perturb each parameter in the documented packing order.
  auto param = [&](BarModel& x, size_t i) -> double& {
    size_t at = 0;
    for (MeterTemplate& t : x.meters) {
      const size_t block = size_t((t.beats_per_bar + 1) * kNumBarCues);
      if (i < at + block) {
        const size_t r = i - at;
        return r < size_t(t.beats_per_bar * kNumBarCues)
                   ? t.position_weights(int(r / kNumBarCues), int(r % kNumBarCues))
                   : t.repeat_weights(int(r - size_t(t.beats_per_bar * kNumBarCues)));
      }
      at += block;
    }
    return x.meters[1].bias;
  };
  const double h = 1e-5;
  for (size_t i = 0; i < grad.size(); ++i) {
    BarModel plus = model, minus = model;
    param(plus, i) += h;
    param(minus, i) -= h;
    const double numeric = (bar_fit_loss(plus, data, 0.7) - bar_fit_loss(minus, data, 0.7)) / (2 * h);
    EXPECT_NEAR(grad[i], numeric, 1e-6 * std::max(1.0, std::fabs(numeric))) << "parameter " << i;
  }
}

TEST(BarFit, FindsAPlantedTemplateAndTellsTheBarsOfNewSongs) {
  std::mt19937 rng(11);
  const BarFit fit = fit_bar_model(songs(60, rng));
  // At the minimum: the gradient vanishes.
  std::mt19937 same(11);
  const std::vector<BarExample> train = songs(60, same);
  std::vector<double> grad;
  const double loss = bar_fit_loss(fit.model, train, BarFitOptions{}.l2, &grad);
  EXPECT_NEAR(loss, fit.loss, 1e-9 * loss);
  for (double g : grad) EXPECT_LT(std::fabs(g), 1e-5);
  EXPECT_LT(fit.steps, BarFitOptions{}.max_steps);
  // The template learned: the downbeat's harmony and bass, the backbeat's high onset.
  const MeterTemplate& four = fit.model.meters[1];
  ASSERT_EQ(four.beats_per_bar, 4);
  EXPECT_GT(four.position_weights(0, kHarmonyChange), four.position_weights(2, kHarmonyChange));
  EXPECT_GT(four.position_weights(0, kBassOnset), four.position_weights(1, kBassOnset));
  EXPECT_GT(four.position_weights(1, kHighOnset), four.position_weights(0, kHighOnset));
  EXPECT_GT(four.position_weights(3, kHighOnset), four.position_weights(2, kHighOnset));
  // Songs it has not seen, of both meters and every phase.
  int right = 0, threes = 0;
  std::set<std::pair<int, int>> grids;
  const std::vector<BarExample> unseen = songs(60, rng);
  for (const BarExample& e : unseen) {
    const BarGrid g = best_bar_grid(fit.model, e.cues).grid;
    right += g.beats_per_bar == e.truth.beats_per_bar && g.phase == e.truth.phase;
    threes += g.beats_per_bar == 3;
    grids.insert({e.truth.beats_per_bar, e.truth.phase});
  }
  EXPECT_EQ(grids.size(), 7u);  // every phase of both meters was asked
  EXPECT_GE(right, 57) << "of 60";
  EXPECT_GE(threes, 18);
}

TEST(BarFit, SongsOfOneMeterGiveAFiniteModelThatKeepsToIt) {
  std::mt19937 rng(7);
  const BarFit fit = fit_bar_model(songs(40, rng, 4));
  EXPECT_LT(fit.steps, BarFitOptions{}.max_steps);
  ASSERT_EQ(fit.model.meters.size(), 2u);
  const double bias = fit.model.meters[1].bias;
  EXPECT_TRUE(std::isfinite(bias));
  EXPECT_GT(bias, 0);    // the data's only meter is preferred
  EXPECT_LT(bias, 15);   // by a finite prior: unpenalised, it ran to 22.7, stopped by the tolerance
  int fours = 0;
  for (const BarExample& e : songs(20, rng, 4)) fours += best_bar_grid(fit.model, e.cues).grid.beats_per_bar == 4;
  EXPECT_EQ(fours, 20);
}

TEST(BarFit, TheTrueGridIsTheOneTheDownbeatsLieOn) {
  std::vector<double> beats;
  for (int i = 0; i < 40; ++i) beats.push_back(0.5 * i);
  std::vector<double> downbeats;
  for (int i = 1; i < 40; i += 4) downbeats.push_back(beats[i]);  // a one-beat pickup
  const BarGrid g = true_bar_grid(beats, downbeats, {3, 4});
  EXPECT_EQ(g.beats_per_bar, 4);
  EXPECT_EQ(g.phase, 1);
  downbeats.clear();
  for (int i = 2; i < 40; i += 3) downbeats.push_back(beats[i]);
  EXPECT_EQ(true_bar_grid(beats, downbeats, {3, 4}).beats_per_bar, 3);
  EXPECT_EQ(true_bar_grid(beats, downbeats, {3, 4}).phase, 2);
  // Bars of 5: on no grid of 3 or 4.
  downbeats.clear();
  for (int i = 0; i < 40; i += 5) downbeats.push_back(beats[i]);
  EXPECT_EQ(true_bar_grid(beats, downbeats, {3, 4}).beats_per_bar, 0);
}

TEST(BarFit, NoUsableSongIsAnError) {
  std::mt19937 rng(5);
  std::vector<BarExample> fives = {{planted(40, 4, 0, rng), {5, 0}}, {planted(3, 4, 0, rng), {4, 0}}};
  EXPECT_THROW(fit_bar_model(fives), std::invalid_argument);
  EXPECT_THROW(fit_bar_model({}), std::invalid_argument);
}

}  // namespace
}  // namespace dancenet::audio
