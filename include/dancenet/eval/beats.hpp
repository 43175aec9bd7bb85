// Music-motion beat metrics: DanceNet3D's beat consistency (BC) and the beat alignment score
// (BA) of AIST++/FACT and of Bailando.
//
// Kinematic beats are the frames where the motion pauses: strict local minima of a speed
// envelope of the joints. Music beats come in seconds (Sequence::beats); beats outside the
// motion (before frame 0 or after its last frame) are ignored.
//
// BC (DanceNet3D, eq. 9), σ = 3 frames:
//   envelope e(t) = Σ_j |x(t,j) − x(t−1,j)| for t ≥ 1, e(0) = 0 (joint speed, per frame);
//   kinematic beats K = { t : 1 ≤ t ≤ T−2, e(t) < e(t−1), e(t) < e(t+1) };
//   BC = (1/|B|) Σ_{b∈B} exp(−min_{k∈K} (b·fps − k)² / 2σ²)  over the music beats B (seconds,
//   so b·fps is a fractional frame). No kinematic beats (a static pose) gives 0.
//
// BA, variant "fact" (AIST++ API / FACT, Li et al. 2021, calculate_beat_scores):
//   the same envelope e(t); kinematic beats are scipy.signal.argrelextrema(e, np.less,
//   order=W) with W = 10 frames at 60 fps (W = max(1, round(10·fps/60)), 5 at 30 fps): t is a
//   beat when e(t) < e(u) for every u ≠ t within t±W (indices clipped to the motion, so the
//   first and last frames never are); music beats are rounded to frames;
//   BA = (1/|K|) Σ_{k∈K} exp(−min_{b∈B} (k − b)² / 2σ²), σ = 3 frames — for each KINEMATIC beat
//   its nearest music beat. No kinematic beats gives 0.
//
// BA, variant "bailando" (Bailando, Li et al. 2022, utils/beat_align_score.py):
//   v(t) = (1/J) Σ_j |x(t+1,j) − x(t,j)| for t = 0 … T−2 (speed averaged over joints),
//   smoothed with scipy.ndimage.gaussian_filter(v, 5) (σ = 5 frames, radius 20, 'reflect'
//   borders); kinematic beats are its strict local minima (argrelextrema order 1); music beats
//   rounded to frames and kept below T−1;
//   BA = (1/|B|) Σ_{b∈B} exp(−min_{k∈K} (b − k)² / 2σ²), σ = 3 frames — for each MUSIC beat its
//   nearest kinematic beat, like BC. No kinematic beats gives 0 (Bailando's code would raise).
#pragma once

#include "dancenet/eval/sequence.hpp"

#include <string>
#include <vector>

namespace dancenet::eval {

// e(t) above: per-frame joint speed summed over joints, e(0) = 0. Length T.
std::vector<double> speed_envelope(const Sequence& s);

// Indices t with e(t) < e(u) for all u ≠ t, |u − t| ≤ order, u clipped to [0, n−1]
// (scipy.signal.argrelextrema(e, np.less, order=order), mode 'clip').
std::vector<int> local_minima(const std::vector<double>& e, int order);

// scipy.ndimage.gaussian_filter1d(v, sigma) with truncate 4 and mode 'reflect'.
std::vector<double> gaussian_smooth(const std::vector<double>& v, double sigma);

// DanceNet3D's BC of one dance. Throws when the dance has fewer than 3 frames or no music
// beat falls inside it.
double beat_consistency(const Sequence& s, double sigma_frames = 3.0);

enum class BeatAlignVariant { kFact, kBailando };

// "fact" or "bailando"; throws std::runtime_error naming the accepted names otherwise.
BeatAlignVariant beat_align_variant(const std::string& name);
const char* to_string(BeatAlignVariant v);

// BA of one dance in the chosen variant. Throws like beat_consistency.
double beat_align(const Sequence& s, BeatAlignVariant variant, double sigma_frames = 3.0);

}  // namespace dancenet::eval
