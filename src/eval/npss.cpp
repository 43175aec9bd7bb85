// NPSS (see npss.hpp). The DFT is Eigen's FFT module (header-only, double precision, any length).
#include "dancenet/eval/npss.hpp"

#include "dancenet/core/threads.hpp"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

namespace dancenet::eval {
namespace {

// Normalised cumulative power of one column; returns the total power.
double cumulative_power(Eigen::FFT<double>& fft, const Eigen::VectorXd& column, NpssSpectrum spectrum,
                        std::vector<std::complex<double>>& freq, std::vector<double>& cdf) {
  const std::vector<double> time(column.data(), column.data() + column.size());
  fft.fwd(freq, time);  // no HalfSpectrum flag: all T frequencies, as np.fft.fft
  const size_t n = time.size();
  cdf.assign(n, 0.0);
  double total = 0;
  for (size_t k = 0; k < n; ++k) {
    const double p = spectrum == NpssSpectrum::kPower ? std::norm(freq[k]) : freq[k].real() * freq[k].real();
    total += p;
    cdf[k] = total;
  }
  if (total != 0)
    for (double& c : cdf) c /= total;
  else
    cdf.assign(n, 0.0);
  return total;
}

}  // namespace

double npss(const std::vector<Eigen::MatrixXd>& generated, const std::vector<Eigen::MatrixXd>& ground_truth,
            NpssSpectrum spectrum) {
  if (generated.empty()) throw std::runtime_error("NPSS: no dances");
  if (generated.size() != ground_truth.size())
    throw std::runtime_error("NPSS: " + std::to_string(generated.size()) + " generated dances but " +
                             std::to_string(ground_truth.size()) + " ground-truth dances");
  const Eigen::Index dims = ground_truth[0].cols();
  // Pairs on every core, each into its own slot, summed in order after: the same figure at
  // any thread count.
  std::vector<double> weighted_of(generated.size(), 0.0), weights_of(generated.size(), 0.0);
  core::parallel_for_each(int(generated.size()), [&](int s) {
    const auto& p = generated[s];
    const auto& g = ground_truth[s];
    const std::string pair = "NPSS: pair " + std::to_string(s);
    if (p.rows() != g.rows() || p.cols() != g.cols())
      throw std::runtime_error(pair + ": generated is " + std::to_string(p.rows()) + "x" + std::to_string(p.cols()) +
                               ", ground truth " + std::to_string(g.rows()) + "x" + std::to_string(g.cols()));
    if (g.cols() != dims || dims == 0) throw std::runtime_error(pair + ": parameter dimension differs or is zero");
    if (g.rows() < 2) throw std::runtime_error(pair + ": fewer than 2 frames");
    if (!p.allFinite() || !g.allFinite()) throw std::runtime_error(pair + ": parameters contain NaN or infinity");
    Eigen::FFT<double> fft;
    std::vector<std::complex<double>> freq;
    std::vector<double> cdf_p, cdf_g;
    for (Eigen::Index d = 0; d < dims; ++d) {
      const double w = cumulative_power(fft, g.col(d), spectrum, freq, cdf_g);
      cumulative_power(fft, p.col(d), spectrum, freq, cdf_p);
      double emd = 0;
      for (size_t k = 0; k < cdf_p.size(); ++k) emd += std::abs(cdf_p[k] - cdf_g[k]);
      weighted_of[s] += w * emd;
      weights_of[s] += w;
    }
  });
  double weighted = 0, weights = 0;
  for (size_t s = 0; s < generated.size(); ++s) weighted += weighted_of[s], weights += weights_of[s];
  if (!(weights > 0)) throw std::runtime_error("NPSS: the ground truth has zero power in every dimension");
  return weighted / weights;
}

}  // namespace dancenet::eval
