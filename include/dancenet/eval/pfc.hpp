// PFC, the physical foot contact score of EDGE (Tseng et al. 2023, eval/eval_pfc.py): foot
// skating weighted by root acceleration. Lower is better. Reads the 24 SMPL joints, +Y up.
//
// For one dance with frame time Δ = 1/fps:
//   a(t) = (r(t+2) − 2 r(t+1) + r(t)) / Δ²   the root (joint 0) acceleration, t = 0 … T−3,
//   its vertical (Y) component clamped to ≥ 0 (pushing off the ground is allowed),
//   â(t) = |a(t)| / max_t |a(t)|   (â ≡ 0 when the root never accelerates);
//   u_f(t) = |p_f(t+2) − p_f(t+1)| on the horizontal X,Z plane, per frame, for the feet
//   f ∈ {L_Ankle 7, L_Foot 10, R_Ankle 8, R_Foot 11};
//   left(t) = min(u_7, u_10), right(t) = min(u_8, u_11);
//   score = mean_t left(t)·right(t)·â(t).
// PFC of a set of dances = 10000 × the mean of their scores (EDGE's scale).
#pragma once

#include "dancenet/eval/sequence.hpp"

#include <vector>

namespace dancenet::eval {

// The per-dance score above (without the ×10000). At least 3 frames.
double foot_contact_score(const Sequence& s);

// 10000 × mean score over the dances.
double physical_foot_contact(const std::vector<Sequence>& dances);

}  // namespace dancenet::eval
