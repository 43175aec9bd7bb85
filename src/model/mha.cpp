// The encoder's multi-head attention core: softmax(q·kᵀ/√dh)·v per head, over the valid
// keys of each sequence. Music is known in advance, so attention is bidirectional; the
// encoder's sequences are a few hundred beats, so the [L, L] probabilities are kept.
#include "dancenet/model/kernels.hpp"

#include "eigen_maps.hpp"

#include <algorithm>
#include <cmath>

namespace dancenet::model::kernels {

void mha_forward(const MhaShape& s, const float* q, const float* k, const float* v, float* out,
                 float* probs) {
  const int L = s.len, d = s.dim, dh = d / s.heads;
  const float scale = 1.0f / std::sqrt(float(dh));
  RowMat P(L, L);
  for (int b = 0; b < s.batch; ++b) {
    const int nk = s.key_lengths ? std::clamp(s.key_lengths[b], 1, L) : L;
    const long off = long(b) * L * d;
    for (int hd = 0; hd < s.heads; ++hd) {
      CStridedMap Q(q + off + hd * dh, L, dh, Eigen::OuterStride<>(d));
      CStridedMap K(k + off + hd * dh, nk, dh, Eigen::OuterStride<>(d));
      CStridedMap V(v + off + hd * dh, nk, dh, Eigen::OuterStride<>(d));
      StridedMap O(out + off + hd * dh, L, dh, Eigen::OuterStride<>(d));
      P.setZero();
      auto S = P.leftCols(nk);
      S.noalias() = (Q * K.transpose()) * scale;
      for (int i = 0; i < L; ++i) {
        auto r = S.row(i);
        r = (r.array() - r.maxCoeff()).exp();
        r /= r.sum();
      }
      O.noalias() = S * V;
      if (probs) MatMap(probs + (long(b) * s.heads + hd) * L * L, L, L) = P;
    }
  }
}

void mha_backward(const MhaShape& s, const float* q, const float* k, const float* v,
                  const float* probs, const float* gout, float* gq, float* gk, float* gv) {
  const int L = s.len, d = s.dim, dh = d / s.heads;
  const float scale = 1.0f / std::sqrt(float(dh));
  RowMat dP(L, L);
  for (int b = 0; b < s.batch; ++b) {
    const int nk = s.key_lengths ? std::clamp(s.key_lengths[b], 1, L) : L;
    const long off = long(b) * L * d;
    for (int hd = 0; hd < s.heads; ++hd) {
      const Eigen::OuterStride<> st(d);
      CStridedMap Q(q + off + hd * dh, L, dh, st), K(k + off + hd * dh, nk, dh, st),
          V(v + off + hd * dh, nk, dh, st), GO(gout + off + hd * dh, L, dh, st);
      CMatMap Pfull(probs + (long(b) * s.heads + hd) * L * L, L, L);
      auto P = Pfull.leftCols(nk);
      if (gv) StridedMap(gv + off + hd * dh, nk, dh, st).noalias() += P.transpose() * GO;
      auto dS = dP.leftCols(nk);
      dS.noalias() = GO * V.transpose();
      // softmax backward: dS = P ⊙ (dP − rowsum(P ⊙ dP))
      Eigen::VectorXf rs = (P.array() * dS.array()).rowwise().sum();
      dS = (P.array() * (dS.array().colwise() - rs.array())) * scale;
      if (gq) StridedMap(gq + off + hd * dh, L, dh, st).noalias() += dS * K;
      if (gk) StridedMap(gk + off + hd * dh, nk, dh, st).noalias() += dS.transpose() * Q;
    }
  }
}

}  // namespace dancenet::model::kernels
