// DanceNet3D's distribution metrics on joint positions: PFD, VFD and PVar.
//
// PFD (position Fréchet distance): every frame of every dance is one sample, the 3J-vector of
//   its joint positions (world, metres). A Gaussian is fitted to the generated samples and one
//   to the ground-truth samples (mean, unbiased covariance) and PFD is their Fréchet distance
//   (frechet.hpp). Units: m².
// VFD (velocity Fréchet distance): the same on joint velocities, the 3J-vector
//   (x[t+1] − x[t])·fps for t = 0 … T−2 of each dance. Units: (m/s)².
// PVar (position variance, DanceNet3D's PhantomDance variant): dances made for different songs
//   but of identical length T are compared frame by frame; for each frame t and joint j the
//   variance across the K dances of the joint's 3D position,
//     v(t,j) = (1/K) Σ_k |x_k(t,j) − x̄(t,j)|²    (x̄ the mean over the K dances),
//   and PVar = mean over t and j of v(t,j). Units: m². Higher means more diverse dances.
//   Dances of different lengths are compared over their common first T = min T_k frames.
#pragma once

#include "dancenet/eval/sequence.hpp"

#include <vector>

namespace dancenet::eval {

// Frames (PFD) or velocities (VFD) of all dances stacked as rows (Σ T_k × 3J resp. Σ (T_k−1) × 3J).
Eigen::MatrixXd position_samples(const std::vector<Sequence>& dances);
Eigen::MatrixXd velocity_samples(const std::vector<Sequence>& dances);

// PFD and VFD of generated against ground truth. The joint counts must agree.
double position_frechet_distance(const std::vector<Sequence>& generated, const std::vector<Sequence>& ground_truth);
double velocity_frechet_distance(const std::vector<Sequence>& generated, const std::vector<Sequence>& ground_truth);

// PVar of K ≥ 2 dances with the same joint count.
double position_variance(const std::vector<Sequence>& dances);

}  // namespace dancenet::eval
