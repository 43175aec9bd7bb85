// The register-blocked kernel of small_gemm.hpp, on Eigen's SIMD packets (AVX-512, AVX2 or
// SSE, whichever the build targets), and its Eigen fallback.
#include "small_gemm.hpp"

#include "eigen_maps.hpp"
#include "leaky_relu.hpp"

#include <algorithm>
#include <stdexcept>

namespace dancenet::model::kernels {
namespace {

namespace ei = Eigen::internal;
using Packet = ei::packet_traits<float>::type;
constexpr int kPacket = ei::packet_traits<float>::size;
// Vector registers of the target (AVX-512 has 32, AVX2 and SSE 16); the row block keeps
// Rows × NP accumulators plus NP packets of B and one broadcast in registers.
constexpr int kRegisters = kPacket >= 16 ? 32 : 16;
template <int NP>
constexpr int kRows = std::min(8, (kRegisters - NP - 1) / NP);

// Rows rows of C, NP packets wide: accumulators in registers over the whole k loop.
template <int NP, int Rows>
inline void block(const SmallGemm& g, int i0) {
  Packet acc[Rows][NP];
  float* c = g.c + long(i0) * g.ldc;
  for (int r = 0; r < Rows; ++r)
    for (int p = 0; p < NP; ++p)
      acc[r][p] = g.accumulate ? ei::ploadu<Packet>(c + r * g.ldc + p * kPacket)
                  : g.bias     ? ei::ploadu<Packet>(g.bias + p * kPacket)
                               : ei::pset1<Packet>(0.0f);
  const float* a = g.a + long(i0) * g.a_row;
  const float* b = g.b;
  for (int p = 0; p < g.k; ++p) {
    Packet bp[NP];
    for (int q = 0; q < NP; ++q) bp[q] = ei::ploadu<Packet>(b + p * g.ldb + q * kPacket);
    for (int r = 0; r < Rows; ++r) {
      const Packet ar = ei::pset1<Packet>(a[r * g.a_row + p * g.a_col]);
      for (int q = 0; q < NP; ++q) acc[r][q] = ei::pmadd(ar, bp[q], acc[r][q]);
    }
  }
  if (g.slope) {
    const Packet s = ei::pset1<Packet>(*g.slope), zero = ei::pset1<Packet>(0.0f);
    for (int r = 0; r < Rows; ++r)
      for (int q = 0; q < NP; ++q)
        acc[r][q] = ei::pselect(ei::pcmp_lt(zero, acc[r][q]), acc[r][q], ei::pmul(s, acc[r][q]));
  }
  for (int r = 0; r < Rows; ++r)
    for (int q = 0; q < NP; ++q) ei::pstoreu(c + r * g.ldc + q * kPacket, acc[r][q]);
}

// All of C (NP packets wide): full row blocks, then the remainder in halving blocks.
template <int NP>
void columns(const SmallGemm& g) {
  constexpr int R = kRows<NP>;
  int i = 0;
  for (; i + R <= g.m; i += R) block<NP, R>(g, i);
  if constexpr (R > 4)
    if (i + 4 <= g.m) block<NP, 4>(g, i), i += 4;
  if constexpr (R > 2)
    if (i + 2 <= g.m) block<NP, 2>(g, i), i += 2;
  for (; i < g.m; ++i) block<NP, 1>(g, i);
}

void eigen_gemm(const SmallGemm& g) {
  using ColMat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor>;
  Eigen::Map<RowMat, 0, Eigen::OuterStride<>> C(g.c, g.m, g.n, Eigen::OuterStride<>(g.ldc));
  Eigen::Map<const RowMat, 0, Eigen::OuterStride<>> B(g.b, g.k, g.n, Eigen::OuterStride<>(g.ldb));
  if (!g.accumulate) {
    if (g.bias)
      C.rowwise() = CVecMap(g.bias, g.n);
    else
      C.setZero();
  }
  if (g.a_col == 1)
    C.noalias() += Eigen::Map<const RowMat, 0, Eigen::OuterStride<>>(g.a, g.m, g.k, Eigen::OuterStride<>(g.a_row)) * B;
  else if (g.a_row == 1)
    C.noalias() += Eigen::Map<const ColMat, 0, Eigen::OuterStride<>>(g.a, g.m, g.k, Eigen::OuterStride<>(g.a_col)) * B;
  else
    throw std::logic_error("small_gemm: A has neither unit row nor unit column stride");
  if (g.slope)  // row by row: C's rows are ldc apart
    for (int i = 0; i < g.m; ++i) leaky_relu_inplace(g.c + long(i) * g.ldc, g.n, *g.slope);
}

}  // namespace

void small_gemm(const SmallGemm& g) {
  if (g.m == 0 || g.n == 0) return;
  // Column chunks of up to four packets (B's chunk stays in L1/L2 while the row blocks
  // stream past it), then the columns short of a packet through Eigen.
  SmallGemm part = g;
  int c0 = 0;
  auto shift_to = [&](int c) {
    part.b = g.b + c;
    part.c = g.c + c;
    part.bias = g.bias ? g.bias + c : nullptr;
  };
  for (int packets; (packets = std::min(4, (g.n - c0) / kPacket)) > 0; c0 += packets * kPacket) {
    shift_to(c0);
    part.n = packets * kPacket;
    switch (packets) {
      case 4: columns<4>(part); break;
      case 3: columns<3>(part); break;
      case 2: columns<2>(part); break;
      default: columns<1>(part); break;
    }
  }
  if (c0 < g.n) {
    shift_to(c0);
    part.n = g.n - c0;
    eigen_gemm(part);
  }
}

}  // namespace dancenet::model::kernels
