// Raw-buffer kernels of the model: forward against naive formulas, backward against
// central finite differences of a random linear functional of the output.
#include "dancenet/model/kernels.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace dancenet::model::kernels {
namespace {

using Vec = std::vector<float>;

Vec randn(size_t n, std::mt19937& rng, float scale = 1.0f) {
  std::normal_distribution<float> d(0.0f, scale);
  Vec v(n);
  for (auto& x : v) x = d(rng);
  return v;
}

// Checks analytic gradients of loss = Σ r ⊙ forward(inputs) against central differences.
// `forward` maps the inputs to the output; `backward` gets r as the output gradient and
// must ACCUMULATE into grads (pre-filled with 0).
void check_grads(std::vector<Vec*> inputs, size_t out_size,
                 const std::function<void(Vec&)>& forward,
                 const std::function<void(const Vec&, std::vector<Vec>&)>& backward,
                 std::mt19937& rng, double tol = 2e-3) {
  Vec r = randn(out_size, rng), out(out_size);
  auto loss = [&] {
    forward(out);
    double s = 0;
    for (size_t i = 0; i < out_size; ++i) s += double(r[i]) * out[i];
    return s;
  };
  std::vector<Vec> grads;
  for (Vec* in : inputs) grads.emplace_back(in->size(), 0.0f);
  forward(out);
  backward(r, grads);
  double worst = 0;
  for (size_t a = 0; a < inputs.size(); ++a) {
    Vec& x = *inputs[a];
    // every element of small inputs, a sample of large ones
    const size_t step = std::max<size_t>(1, x.size() / 60);
    for (size_t i = 0; i < x.size(); i += step) {
      const float keep = x[i], eps = 1e-2f * std::max(1.0f, std::abs(keep));
      x[i] = keep + eps;
      const double lp = loss();
      x[i] = keep - eps;
      const double lm = loss();
      x[i] = keep;
      const double fd = (lp - lm) / (2.0 * eps);
      const double err = std::abs(fd - grads[a][i]) / std::max(1.0, std::abs(fd));
      worst = std::max(worst, err);
      EXPECT_LT(err, tol) << "input " << a << " element " << i << ": fd " << fd << " analytic "
                          << grads[a][i];
    }
  }
  EXPECT_LT(worst, tol);
}

TEST(JointLinear, ForwardMatchesLoopsAndBackwardMatchesFiniteDifferences) {
  std::mt19937 rng(1);
  // 5 rows run Eigen (few rows); 21 rows of 32/64 and 64/32 the register kernel of
  // small_gemm, with remainder row blocks.
  for (auto [R, I, O] : {std::array{5, 4, 6}, std::array{21, 32, 64}, std::array{21, 64, 32}})
  for (bool shared : {false, true}) {
    JointLinearShape s{3, R, I, O, shared};
    Vec x = randn((shared ? 1 : 3) * R * I, rng), w = randn(3 * O * I, rng), b = randn(3 * O, rng);
    Vec y(3 * R * O);
    joint_linear_forward(s, x.data(), w.data(), b.data(), y.data());
    for (int j = 0; j < 3; ++j)
      for (int n = 0; n < R; ++n)
        for (int o = 0; o < O; ++o) {
          double acc = b[j * O + o];
          for (int i = 0; i < I; ++i) acc += double(x[(shared ? 0 : j * R * I) + n * I + i]) * w[(j * O + o) * I + i];
          EXPECT_NEAR(y[(j * R + n) * O + o], acc, 1e-4);
        }
    check_grads({&x, &w, &b}, y.size(),
                [&](Vec& out) { joint_linear_forward(s, x.data(), w.data(), b.data(), out.data()); },
                [&](const Vec& g, std::vector<Vec>& gr) {
                  joint_linear_backward(s, x.data(), w.data(), g.data(), gr[0].data(), gr[1].data(),
                                        gr[2].data());
                },
                rng);
  }
}

TEST(LayerNorm, PerJointGammaAndBackward) {
  std::mt19937 rng(2);
  // D = 32 and 64 run the kernels compiled for the configs' sizes, D = 7 the general one.
  for (int D : {7, 32, 64}) {
    NormShape s{3, 4, D, 1e-5f};
    Vec x = randn(3 * 4 * D, rng, 2.0f), g = randn(3 * D, rng), b = randn(3 * D, rng);
    Vec y(x.size()), mean(12), rstd(12);
    layer_norm_forward(s, x.data(), g.data(), b.data(), y.data(), mean.data(), rstd.data());
    for (int j = 0; j < 3; ++j)
      for (int n = 0; n < 4; ++n) {
        const float* r = &x[(j * 4 + n) * D];
        double m = 0, v = 0;
        for (int i = 0; i < D; ++i) m += r[i];
        m /= D;
        for (int i = 0; i < D; ++i) v += (r[i] - m) * (r[i] - m);
        v /= D;
        for (int i = 0; i < D; ++i)
          EXPECT_NEAR(y[(j * 4 + n) * D + i], (r[i] - m) / std::sqrt(v + 1e-5) * g[j * D + i] + b[j * D + i], 1e-5);
      }
    check_grads({&x, &g, &b}, y.size(),
                [&](Vec& out) { layer_norm_forward(s, x.data(), g.data(), b.data(), out.data(), mean.data(), rstd.data()); },
                [&](const Vec& gy, std::vector<Vec>& gr) {
                  layer_norm_backward(s, x.data(), g.data(), mean.data(), rstd.data(), gy.data(),
                                      gr[0].data(), gr[1].data(), gr[2].data());
                },
                rng);
  }
}

// The window formula written out per query, as in the reference's selftest.
Vec naive_lla(const LlaShape& s, const Vec& q, const Vec& k, const Vec& v, const Vec& w) {
  const int D = s.dim, R = s.half_window;
  Vec out(size_t(s.joints) * s.batch * s.q_len * D, 0.0f);
  for (int j = 0; j < s.joints; ++j)
    for (int b = 0; b < s.batch; ++b) {
      const int len = s.key_lengths ? s.key_lengths[b] : s.k_len;
      for (int i = 0; i < s.q_len; ++i) {
        const int p = i + s.q_offset;
        std::vector<int> ts;
        for (int t = 0; t < len; ++t)
          if (std::abs(t - p) <= R && (!s.causal || t <= p)) ts.push_back(t);
        if (ts.empty()) continue;
        std::vector<double> sc;
        double mx = -1e300, sum = 0;
        for (int t : ts) {
          double d = 0;
          for (int c = 0; c < D; ++c)
            d += double(q[((j * s.batch + b) * s.q_len + i) * D + c]) * k[((j * s.batch + b) * s.k_len + t) * D + c];
          sc.push_back(d / std::sqrt(double(D)));
          mx = std::max(mx, sc.back());
        }
        for (double& x : sc) sum += (x = std::exp(x - mx));
        for (size_t n = 0; n < ts.size(); ++n)
          for (int c = 0; c < D; ++c)
            out[((j * s.batch + b) * s.q_len + i) * D + c] +=
                float(sc[n] / sum * w[j * (2 * R + 1) + ts[n] - p + R] * v[((j * s.batch + b) * s.k_len + ts[n]) * D + c]);
      }
    }
  return out;
}

TEST(Lla, WindowFormulaCausalAndNotWithLengths) {
  std::mt19937 rng(3);
  const int lengths[2] = {21, 13};
  // D = 32 and 64 run the kernels compiled for the configs' sizes, D = 5 the general one.
  for (int D : {5, 32, 64})
  for (bool causal : {false, true})
    for (const int* lens : {static_cast<const int*>(nullptr), lengths}) {
      LlaShape s{2, 2, 21, 21, D, 8, causal, lens, 0};
      const size_t n = 2 * 2 * 21 * D;
      Vec q = randn(n, rng), k = randn(n, rng), v = randn(n, rng), w = randn(2 * 17, rng);
      Vec out(n), probs(2 * 2 * 21 * 17);
      lla_forward(s, q.data(), k.data(), v.data(), w.data(), out.data(), probs.data());
      Vec ref = naive_lla(s, q, k, v, w);
      for (size_t i = 0; i < n; ++i) ASSERT_NEAR(out[i], ref[i], 1e-5) << i;
      if (causal) {  // future taps never get probability
        for (int r = 0; r < 2 * 2 * 21; ++r)
          for (int o = 9; o < 17; ++o) EXPECT_EQ(probs[r * 17 + o], 0.0f);
      }
      check_grads({&q, &k, &v, &w}, n,
                  [&](Vec& o) { lla_forward(s, q.data(), k.data(), v.data(), w.data(), o.data(), probs.data()); },
                  [&](const Vec& g, std::vector<Vec>& gr) {
                    lla_backward(s, q.data(), k.data(), v.data(), w.data(), probs.data(), g.data(),
                                 gr[0].data(), gr[1].data(), gr[2].data(), gr[3].data());
                  },
                  rng);
    }
}

TEST(Lla, IncrementalQueryMatchesFullPass) {
  // One query at position t against a cache of keys equals row t of the full causal pass.
  std::mt19937 rng(4);
  const int L = 20, D = 4;
  LlaShape full{1, 1, L, L, D, 8, true, nullptr, 0};
  Vec q = randn(L * D, rng), k = randn(L * D, rng), v = randn(L * D, rng), w = randn(17, rng);
  Vec out(L * D);
  lla_forward(full, q.data(), k.data(), v.data(), w.data(), out.data(), nullptr);
  for (int t = 0; t < L; ++t) {
    LlaShape one{1, 1, 1, L, D, 8, true, nullptr, t};
    Vec o(D);
    lla_forward(one, q.data() + t * D, k.data(), v.data(), w.data(), o.data(), nullptr);
    for (int c = 0; c < D; ++c) EXPECT_EQ(o[c], out[t * D + c]);
  }
}

TEST(FkIk, MatchesPerJointRecursionAndGradients) {
  std::mt19937 rng(5);
  const std::vector<int> parents = {-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19, 20, 21};
  const KinematicTree tree = KinematicTree::from_parents(parents);
  EXPECT_EQ(tree.levels.size(), 9u);
  // D = 4 runs Eigen, D = 16 the register kernel of small_gemm. At D = 16 the many
  // LeakyReLU kinks that a finite-difference step crosses spoil the numerical gradient, so
  // that size runs with slope 1 (a linear network: the check is exact up to rounding).
  for (auto [D, slope] : {std::pair{4, 0.2f}, std::pair{16, 1.0f}}) {
  SCOPED_TRACE("D = " + std::to_string(D));
  const int J = 24, N = D == 4 ? 3 : 17;  // 17 rows: enough for the kernel's forward path
  FkIkShape s{&tree, N, D, slope};
  const float ws = 1.0f / std::sqrt(float(D));  // keeps activations O(1) over the 9 levels
  Vec x = randn(J * N * D, rng), w = randn(J * D * D, rng, ws), b = randn(J * D, rng),
      v = randn(J * D * D, rng, ws), c = randn(J * D, rng);
  Vec g(J * N * D), z(g.size()), h(g.size()), u(g.size());
  fkik_forward(s, x.data(), w.data(), b.data(), v.data(), c.data(), g.data(), z.data(), h.data(), u.data());
  auto act = [&](double a) { return a > 0 ? a : slope * a; };
  std::vector<std::vector<double>> H(J, std::vector<double>(N * D)), G(J, std::vector<double>(N * D));
  for (int j = 0; j < J; ++j)
    for (int n = 0; n < N; ++n)
      for (int o = 0; o < D; ++o) {
        double a = b[j * D + o];
        for (int i = 0; i < D; ++i)
          a += w[(j * D + o) * D + i] * (x[(j * N + n) * D + i] + (parents[j] >= 0 ? H[parents[j]][n * D + i] : 0.0));
        H[j][n * D + o] = act(a);
      }
  for (int j = J - 1; j >= 0; --j)
    for (int n = 0; n < N; ++n)
      for (int o = 0; o < D; ++o) {
        double a = c[j * D + o];
        for (int i = 0; i < D; ++i) {
          double in = H[j][n * D + i];
          for (int ch = 0; ch < J; ++ch)
            if (parents[ch] == j) in += G[ch][n * D + i];
          a += v[(j * D + o) * D + i] * in;
        }
        G[j][n * D + o] = act(a);
      }
  for (int j = 0; j < J; ++j)
    for (int i = 0; i < N * D; ++i) EXPECT_NEAR(g[j * N * D + i], G[j][i], 1e-4 * std::max(1.0, std::abs(G[j][i])));
  check_grads({&x, &w, &b, &v, &c}, g.size(),
              [&](Vec& o) { fkik_forward(s, x.data(), w.data(), b.data(), v.data(), c.data(), o.data(), z.data(), h.data(), u.data()); },
              [&](const Vec& gg, std::vector<Vec>& gr) {
                fkik_forward(s, x.data(), w.data(), b.data(), v.data(), c.data(), g.data(), z.data(), h.data(), u.data());
                fkik_backward(s, w.data(), v.data(), z.data(), h.data(), u.data(), g.data(), gg.data(),
                              gr[0].data(), gr[1].data(), gr[2].data(), gr[3].data(), gr[4].data());
              },
              rng, 1e-2);
  }
}

TEST(FkIk, RejectsTreesThatAreNotLevelOrdered) {
  EXPECT_THROW(KinematicTree::from_parents({-1, 0, 1, 0}), std::runtime_error);
  EXPECT_THROW(KinematicTree::from_parents({-1, 2, 0}), std::runtime_error);
  EXPECT_THROW(KinematicTree::from_parents({}), std::runtime_error);
}

TEST(Mha, SoftmaxAttentionWithKeyLengthsAndGradients) {
  std::mt19937 rng(6);
  const int lens[2] = {6, 4};
  MhaShape s{2, 6, 8, 2, lens};
  const size_t n = 2 * 6 * 8;
  Vec q = randn(n, rng), k = randn(n, rng), v = randn(n, rng), out(n), probs(2 * 2 * 36);
  mha_forward(s, q.data(), k.data(), v.data(), out.data(), probs.data());
  for (int b = 0; b < 2; ++b)
    for (int hd = 0; hd < 2; ++hd)
      for (int i = 0; i < 6; ++i) {
        std::vector<double> sc;
        double mx = -1e300, sum = 0;
        for (int t = 0; t < lens[b]; ++t) {
          double d = 0;
          for (int c = 0; c < 4; ++c) d += double(q[(b * 6 + i) * 8 + hd * 4 + c]) * k[(b * 6 + t) * 8 + hd * 4 + c];
          sc.push_back(d / 2.0);
          mx = std::max(mx, sc.back());
        }
        for (double& x : sc) sum += (x = std::exp(x - mx));
        for (int c = 0; c < 4; ++c) {
          double o = 0;
          for (int t = 0; t < lens[b]; ++t) o += sc[t] / sum * v[(b * 6 + t) * 8 + hd * 4 + c];
          EXPECT_NEAR(out[(b * 6 + i) * 8 + hd * 4 + c], o, 1e-5);
        }
      }
  check_grads({&q, &k, &v}, n,
              [&](Vec& o) { mha_forward(s, q.data(), k.data(), v.data(), o.data(), probs.data()); },
              [&](const Vec& g, std::vector<Vec>& gr) {
                mha_backward(s, q.data(), k.data(), v.data(), probs.data(), g.data(), gr[0].data(),
                             gr[1].data(), gr[2].data());
              },
              rng);
}

}  // namespace
}  // namespace dancenet::model::kernels
