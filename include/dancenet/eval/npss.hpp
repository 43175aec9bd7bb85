// NPSS, the normalised power spectrum similarity of Gopalakrishnan et al. 2019 ("A Neural
// Temporal Model for Human Motion Prediction"), as DanceNet3D uses it over the T×N×7
// joint-parameter space (each of the 7N pose-vector columns is one feature dimension).
//
// Definition. For every pair s (generated dance s against ground-truth dance s, equal
// length T_s) and every feature dimension d:
//   F_g = DFT over time (all T_s frequencies) of the ground-truth column, F_p likewise,
//   P_g(k) = |F_g(k)|², P_p(k) = |F_p(k)|²,
//   c_g = cumulative sum over k of P_g / Σ_k P_g (all zero when Σ P_g = 0), c_p likewise,
//   emd(s,d) = Σ_k |c_p(k) − c_g(k)|   (the earth mover's distance of the two spectra),
//   w(s,d)   = Σ_k P_g(k)              (the ground-truth power).
// NPSS = Σ_{s,d} w(s,d)·emd(s,d) / Σ_{s,d} w(s,d). Lower is better; NPSS(x, x) = 0.
//
// The published reference code (Gopalakrishnan's metrics.py, copied by the works that report
// NPSS) stores np.fft.fft's output in a float array, so numpy silently keeps only the real
// part: its "power" is Re(F)². NpssSpectrum::kReferenceRealPart reproduces that and is what
// gives the published NPSS numbers computed with that code (DanceNet3D's own evaluation code
// is not public, so which variant its Table 1 used cannot be checked; its NPSS is stated to
// follow that reference). kPower (the default) is the correct |F|².
#pragma once

#include <Eigen/Core>

#include <vector>

namespace dancenet::eval {

enum class NpssSpectrum {
  kPower,              // |F|², the definition in the paper (default)
  kReferenceRealPart,  // Re(F)², the reference code's behaviour
};

// NPSS over pairs generated[s] / ground_truth[s] (each T_s × D, the same shape per pair;
// D the same for all pairs). Throws std::runtime_error on mismatched shapes, empty input,
// non-finite values, or when all ground-truth power is zero (the weights would be undefined).
double npss(const std::vector<Eigen::MatrixXd>& generated, const std::vector<Eigen::MatrixXd>& ground_truth,
            NpssSpectrum spectrum = NpssSpectrum::kPower);

}  // namespace dancenet::eval
