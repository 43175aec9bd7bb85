// small_gemm (src/model/small_gemm.hpp) against a double-precision loop, over widths that
// run the register kernel (one to four packets, several chunks) and those with an Eigen tail,
// row counts with and without a remainder block, Aᵀ views, accumulation, bias and LeakyReLU.
#include "model/small_gemm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace dancenet::model::kernels {
namespace {

TEST(SmallGemm, MatchesLoopsForEveryWidthAndMode) {
  std::mt19937 rng(7);
  std::normal_distribution<float> nd;
  auto randn = [&](size_t n) {
    std::vector<float> v(n);
    for (float& x : v) x = nd(rng);
    return v;
  };
  int cases = 0;
  for (int n : {7, 16, 32, 48, 64, 80, 136, 168})
    for (int m : {1, 5, 13, 32})
      for (int k : {3, 32})
        for (int mode = 0; mode < 4; ++mode)  // 0 plain, 1 bias, 2 bias + LeakyReLU, 3 accumulate
          for (bool transposed : {false, true}) {
            const std::vector<float> a = randn(size_t(m) * k), b = randn(size_t(k) * n), bias = randn(n);
            const long ldc = n + 3;  // C rows wider than n: only the first n columns are written
            std::vector<float> c = randn(size_t(m) * ldc);
            const std::vector<float> c0 = c;
            const float slope = 0.2f;
            SmallGemm g{m, k, n, a.data(), transposed ? 1 : k, transposed ? m : 1, b.data(), n, c.data(), ldc,
                        mode == 3, mode == 1 || mode == 2 ? bias.data() : nullptr, mode == 2 ? &slope : nullptr};
            small_gemm(g);
            for (int i = 0; i < m; ++i)
              for (int j = 0; j < ldc; ++j) {
                const float got = c[i * ldc + j];
                if (j >= n) {
                  ASSERT_EQ(got, c0[i * ldc + j]) << "column " << j << " past n = " << n << " was written";
                  continue;
                }
                double want = mode == 3 ? c0[i * ldc + j] : (mode ? bias[j] : 0.0);
                for (int p = 0; p < k; ++p)
                  want += double(transposed ? a[p * m + i] : a[i * k + p]) * b[p * n + j];
                if (mode == 2 && want < 0) want *= slope;
                ASSERT_NEAR(got, want, 1e-4 * std::max(1.0, std::abs(want)))
                    << "m " << m << " k " << k << " n " << n << " mode " << mode << " transposed " << transposed
                    << " at (" << i << ", " << j << ")";
              }
            ++cases;
          }
  EXPECT_EQ(cases, 8 * 4 * 2 * 4 * 2);
}

}  // namespace
}  // namespace dancenet::model::kernels
