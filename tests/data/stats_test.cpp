// Statistics match a direct two-pass computation; constant dimensions get std 1.
#include "dancenet/data/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dancenet::data {
namespace {

TEST(Stats, MatchesTwoPassAndStandardizes) {
  const int dim = 3, n = 101;
  std::vector<float> rows;
  for (int r = 0; r < n; ++r) rows.insert(rows.end(), {float(r), float(std::sin(r)) * 5 + 2, 7.0f});
  StatsAccumulator acc(dim);
  acc.add(rows.data(), 40);
  acc.add(rows.data() + 40 * dim, n - 40);  // grouping must not matter
  const Stats s = acc.finish();
  for (int i = 0; i < 2; ++i) {
    double mean = 0, var = 0;
    for (int r = 0; r < n; ++r) mean += rows[r * dim + i];
    mean /= n;
    for (int r = 0; r < n; ++r) var += std::pow(rows[r * dim + i] - mean, 2);
    EXPECT_NEAR(s.mean[i], mean, 1e-5);
    EXPECT_NEAR(s.std[i], std::sqrt(var / n), 1e-5);
  }
  EXPECT_FLOAT_EQ(s.mean[2], 7.0f);
  EXPECT_FLOAT_EQ(s.std[2], 1.0f);  // constant column
  standardize(rows.data(), n, s);
  StatsAccumulator after(dim);
  after.add(rows.data(), n);
  const Stats t = after.finish();
  EXPECT_NEAR(t.mean[0], 0, 1e-5);
  EXPECT_NEAR(t.std[0], 1, 1e-5);
  EXPECT_NEAR(t.mean[2], 0, 1e-6);
}

TEST(Stats, EmptyGivesIdentity) {
  const Stats s = StatsAccumulator(2).finish();
  EXPECT_EQ(s.mean, (std::vector<float>{0, 0}));
  EXPECT_EQ(s.std, (std::vector<float>{1, 1}));
}

}  // namespace
}  // namespace dancenet::data
