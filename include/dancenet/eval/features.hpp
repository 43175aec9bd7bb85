// The AIST++ motion features behind FID_k/Div_k (kinetic) and FID_g/Div_g (geometric, also
// called "manual"), as the AIST++ API, FACT and Bailando compute them (features/kinetic.py,
// features/manual.py, features/utils.py). Both read the 24 SMPL joints in SMPL order, +Y up.
//
// Kinetic features (72 = 3 per joint j, in joint order, per joint [horizontal, vertical, energy]),
// with frame time h (options.frame_time) and window w (options.window = 2):
//   for i = 1 … T−1 the windowed velocity
//     v̄(i) = Σ_{o∈[−w,w], i+o−1 ≥ 0, i+o < T} (x(i+o) − x(i+o−1)) / (n_i·h)   (n_i terms),
//   horizontal = Σ_i |v̄(i)_{x,z}|² / (T−1),  vertical = Σ_i v̄(i)_y² / (T−1),
//   and the windowed acceleration
//     ā(i) = Σ_{o∈[−w,w], i+o−1 ≥ 0, i+o+1 < T} (v2 − v1)/h / m_i,
//       v2 = (x(i+o+1) − x(i+o))/h,  v1 = (x(i+o) − x(i+o−1))/h,
//   energy = Σ_i |ā(i)| / (T−1).
//   options.acceleration_slip reproduces the operator-precedence slip of the released code,
//   v1 = x(i+o) − x(i+o−1)/h, so that numbers compare with papers that used it.
//   Bailando's frame time is 1/30 s whatever the data's rate (the default here).
//
// Geometric features (32 booleans, averaged over frames t = 1 … T−1): Müller-style relational
// features of joint pairs/planes with thresholds in multiples of the SMPL rest humerus length,
// shoulder width and hip width (AIST++'s constants), velocities measured with a fixed 1/120 s
// frame time, in manual.py's order. See features.cpp for the list.
//
// Bailando's preprocessing before both (on by default in FeatureOptions): keep the first 1200
// frames and subtract the first frame's root position from every joint of every frame.
#pragma once

#include "dancenet/eval/sequence.hpp"

namespace dancenet::eval {

struct KineticOptions {
  double frame_time = 1.0 / 30.0;  // h, seconds
  int window = 2;                  // w, frames on each side
  bool acceleration_slip = false;  // reproduce the released code's v1 precedence slip
};

struct FeatureOptions {
  KineticOptions kinetic;
  int max_frames = 1200;           // crop before extracting (0: no crop), as Bailando
  bool zero_start_root = true;     // subtract frame 0's root position, as Bailando
};

// Bailando's preprocessing (crop, root at the origin in frame 0).
Sequence prepare_for_features(const Sequence& s, const FeatureOptions& options);

// 72 kinetic features of an SMPL dance of at least 3 frames (no preprocessing applied here).
Eigen::VectorXd kinetic_features(const Sequence& s, const KineticOptions& options = {});

// 32 geometric features of an SMPL dance of at least 2 frames (no preprocessing applied here).
Eigen::VectorXd geometric_features(const Sequence& s);

}  // namespace dancenet::eval
