// The frame analysis: streamed STFT (KissFFT), mel/chroma projections, and the per-signal
// steps that need every frame (dB floor, MFCC, deltas, onset envelope).
#include "dancenet/audio/features.hpp"

#include <kissfft/kiss_fftr.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

#include "dancenet/audio/io.hpp"

namespace dancenet::audio {
namespace {

constexpr float kAmin = 1e-10f;
constexpr int kHalf = kNfft / 2;

// The analysis filterbanks with the mel bank stored as row ranges (it is sparse).
struct Banks {
  Matrix mel = mel_filterbank(kMelBands, kSampleRate, kNfft);
  Matrix chroma = chroma_filterbank(kSampleRate, kNfft);
  std::vector<float> window = hann_window(kNfft);
  std::vector<int> mel_lo, mel_hi;
  Banks() {
    for (int m = 0; m < kMelBands; ++m) {
      int lo = 0, hi = kBins;
      while (lo < kBins && mel(m, lo) == 0.0f) ++lo;
      while (hi > lo && mel(m, hi - 1) == 0.0f) --hi;
      mel_lo.push_back(lo);
      mel_hi.push_back(hi);
    }
  }
};

const Banks& banks() {
  static const Banks b;
  return b;
}

}  // namespace

struct FrameAnalyzer::Impl {
  const Banks& b = banks();
  kiss_fftr_cfg fft = kiss_fftr_alloc(kNfft, 0, nullptr, nullptr);
  // The padded signal's not yet consumed tail; frame t starts at padded index t·hop.
  std::vector<float> pending = std::vector<float>(kHalf, 0.0f);  // the centring pad
  size_t total = 0;     // signal samples pushed
  std::vector<float> frame = std::vector<float>(kNfft);
  std::vector<kiss_fft_cpx> spectrum = std::vector<kiss_fft_cpx>(kBins);
  Eigen::VectorXf power = Eigen::VectorXf(kBins);
  // Per frame: 40 mel powers, 12 chroma, 1 log energy. A deque grows in small blocks, so
  // an hour never pays for a doubling vector's spare half and its copy.
  static constexpr int kRow = kMelBands + kChroma + 1;
  std::deque<float> rows;
  std::vector<float> block_energy;
  double block_sum = 0;  // Σ x² of the block being filled (total % kEnergyBlock samples so far)
  size_t frames_done = 0;
  bool finished = false;

  ~Impl() { kiss_fftr_free(fft); }

  void analyse_frame(const float* x) {
    double e = 0;
    for (int i = 0; i < kNfft; ++i) {
      frame[i] = x[i] * b.window[i];
      e += double(frame[i]) * frame[i];
    }
    kiss_fftr(fft, frame.data(), spectrum.data());
    for (int k = 0; k < kBins; ++k) power[k] = spectrum[k].r * spectrum[k].r + spectrum[k].i * spectrum[k].i;
    for (int m = 0; m < kMelBands; ++m) {
      int lo = b.mel_lo[m], hi = b.mel_hi[m];
      rows.push_back(lo < hi ? b.mel.row(m).segment(lo, hi - lo).dot(power.segment(lo, hi - lo)) : 0.0f);
    }
    Eigen::Matrix<float, kChroma, 1> c = b.chroma * power;
    float peak = c.cwiseAbs().maxCoeff();
    if (peak > 0) c /= peak;
    rows.insert(rows.end(), c.data(), c.data() + kChroma);
    rows.push_back(float(std::log(1e-10 + e)));
    ++frames_done;
  }

  // Analyses every complete frame in `pending`, then drops the samples no later frame needs.
  void drain() {
    size_t start = 0;
    while (start + kNfft <= pending.size()) {
      analyse_frame(pending.data() + start);
      start += kHop;
    }
    pending.erase(pending.begin(), pending.begin() + start);
  }
};

FrameAnalyzer::FrameAnalyzer() : impl_(new Impl) {}
FrameAnalyzer::~FrameAnalyzer() { delete impl_; }

void FrameAnalyzer::push(const float* samples, size_t count) {
  if (impl_->finished) throw std::logic_error("FrameAnalyzer::push after finish");
  for (size_t i = 0; i < count; ++i)
    if (!std::isfinite(samples[i]))
      throw std::runtime_error("audio analysis: sample " + std::to_string(impl_->total + i) +
                               " is not finite (NaN or infinite)");
  impl_->pending.insert(impl_->pending.end(), samples, samples + count);
  for (size_t i = 0; i < count; ++i) {
    impl_->block_sum += double(samples[i]) * samples[i];
    if ((impl_->total + i + 1) % kEnergyBlock == 0) impl_->block_energy.push_back(float(impl_->block_sum)), impl_->block_sum = 0;
  }
  impl_->total += count;
  if (impl_->pending.size() >= 64 * kNfft) impl_->drain();
}

Analysis FrameAnalyzer::finish() {
  Impl& s = *impl_;
  if (s.finished) throw std::logic_error("FrameAnalyzer::finish called twice");
  s.finished = true;
  // Zero pad the end so the last frame (t = N / hop) is complete.
  const size_t frames = 1 + s.total / kHop;
  s.drain();
  const size_t done = s.frames_done;
  s.pending.resize(s.pending.size() + kNfft, 0.0f);
  for (size_t t = done, start = 0; t < frames; ++t, start += kHop) s.analyse_frame(s.pending.data() + start);
  s.pending = {};

  Analysis a;
  a.samples = s.total;
  if (s.total % kEnergyBlock) s.block_energy.push_back(float(s.block_sum));
  a.block_energy = std::move(s.block_energy);
  const int T = int(frames);
  a.log_mel.resize(T, kMelBands);
  a.frames.resize(T, kFeatureDim);
  for (int t = 0; t < T; ++t) {  // unpack the rows, freeing the deque as it is read
    auto it = s.rows.begin();
    for (int m = 0; m < kMelBands; ++m) a.log_mel(t, m) = *it++;
    for (int k = 0; k < kChroma; ++k) a.frames(t, kChromaOffset + k) = *it++;
    a.frames(t, kEnergyOffset) = *it++;
    s.rows.erase(s.rows.begin(), it);
  }
  s.rows.shrink_to_fit();
  power_to_db(a.log_mel);
  Matrix mfcc = mfcc_from_log_mel(a.log_mel);
  a.frames.middleCols(kMfccOffset, kMfcc) = mfcc;
  a.frames.middleCols(kDeltaOffset, kMfcc) = delta(mfcc, 1);
  a.frames.middleCols(kDelta2Offset, kMfcc) = delta(mfcc, 2);
  std::vector<std::vector<float>> envelopes = onset_strengths(a.log_mel, {0, kAccentBands});
  a.onset = std::move(envelopes[0]);
  a.accent = std::move(envelopes[1]);
  return a;
}

Analysis analyze(const std::vector<float>& samples) {
  FrameAnalyzer fa;
  fa.push(samples.data(), samples.size());
  return fa.finish();
}

Analysis analyze_file(const std::string& path) {
  FrameAnalyzer fa;
  stream_audio(path, [&](const float* p, size_t n) { fa.push(p, n); });
  return fa.finish();
}

void power_to_db(Matrix& power, float top_db) {
  float peak = -INFINITY;
  for (Eigen::Index i = 0; i < power.size(); ++i) {
    float v = 10.0f * std::log10(std::max(kAmin, power.data()[i]));
    power.data()[i] = v;
    peak = std::max(peak, v);
  }
  const float floor = peak - top_db;
  for (Eigen::Index i = 0; i < power.size(); ++i) power.data()[i] = std::max(power.data()[i], floor);
}

Matrix mfcc_from_log_mel(const Matrix& log_mel, int n_coeffs) {
  const int n = int(log_mel.cols());
  Matrix basis(n, n_coeffs);  // column k: orthonormal DCT-II basis vector k
  for (int k = 0; k < n_coeffs; ++k) {
    const double scale = std::sqrt((k == 0 ? 1.0 : 2.0) / n);
    for (int i = 0; i < n; ++i) basis(i, k) = float(scale * std::cos(M_PI * k * (2 * i + 1) / (2.0 * n)));
  }
  return log_mel * basis;
}

Matrix delta(const Matrix& x, int order, int width) {
  if (order != 1 && order != 2) throw std::invalid_argument("delta: order must be 1 or 2");
  if (width < 3 || width % 2 == 0) throw std::invalid_argument("delta: width must be odd and >= 3");
  const int T = int(x.rows());
  Matrix out = Matrix::Zero(T, x.cols());
  // Least-squares polynomial of degree `order` through n points at offsets k - centre;
  // the derivative of order `order` is Σ c_k x_k with these weights (Savitzky–Golay).
  auto weights = [order](int n) {
    std::vector<double> c(n);
    const double centre = (n - 1) / 2.0;
    double s2 = 0, s4 = 0;
    for (int k = 0; k < n; ++k) s2 += (k - centre) * (k - centre);
    const double m2 = s2 / n;
    for (int k = 0; k < n; ++k) s4 += std::pow((k - centre) * (k - centre) - m2, 2);
    for (int k = 0; k < n; ++k) {
      double u = k - centre;
      c[k] = order == 1 ? u / s2 : 2.0 * (u * u - m2) / s4;
    }
    return c;
  };
  const int n = std::min(width, T);
  if (n <= order) return out;
  const std::vector<double> c = weights(n);
  const int half = n / 2;
  auto apply = [&](int first) {  // the derivative of the polynomial fitted to rows first..first+n-1
    Eigen::RowVectorXf d = Eigen::RowVectorXf::Zero(x.cols());
    for (int k = 0; k < n; ++k) d += float(c[k]) * x.row(first + k);
    return d;
  };
  // A fit's first derivative of order 1 or second derivative of order 2 is constant over its
  // window, so the edge frames take the value of the first/last full window.
  for (int t = 0; t < T; ++t) {
    int first = std::clamp(t - half, 0, T - n);
    out.row(t) = apply(first);
  }
  return out;
}

std::vector<std::vector<float>> onset_strengths(const Matrix& log_mel, const std::vector<int>& bands, OnsetScale scale) {
  const int T = int(log_mel.rows()), cols = int(log_mel.cols());
  std::vector<int> width(bands.size());
  for (size_t k = 0; k < bands.size(); ++k) width[k] = bands[k] > 0 ? std::min(bands[k], cols) : cols;
  const int B = width.empty() ? 0 : *std::max_element(width.begin(), width.end());
  // Lag 1 plus one frame of centring delay. librosa delays n_fft/(2·hop) = 2 frames; on
  // drum onsets that puts the envelope's peaks (and so the beats) 27 ms late, one frame
  // puts them within 5 ms (measured on synth::make_song drums, see docs/audio.md).
  constexpr int kDelay = 2;
  // A frame's levels, one row at a time (an hour needs no second matrix): dB, or the
  // magnitude 10^(dB/20).
  const float to_log_magnitude = float(std::log(10.0) / 20.0);
  const auto levels = [&](int t, std::vector<float>& row) {
    for (int m = 0; m < B; ++m)
      row[m] = scale == OnsetScale::kMagnitude ? std::exp(log_mel(t, m) * to_log_magnitude) : log_mel(t, m);
  };
  std::vector<std::vector<float>> o(bands.size(), std::vector<float>(T, 0.0f));
  std::vector<float> prev(B), cur(B);
  if (T > 0) levels(0, prev);
  for (int t = kDelay; t < T; ++t) {
    levels(t - kDelay + 1, cur);
    // One running sum over the bands: each envelope's mean is the sum so far at its width.
    float s = 0;
    for (int m = 0; m < B; ++m) {
      s += std::max(0.0f, cur[m] - prev[m]);
      for (size_t k = 0; k < width.size(); ++k)
        if (width[k] == m + 1) o[k][t] = s / float(width[k]);
    }
    std::swap(prev, cur);
  }
  return o;
}

std::vector<float> onset_strength(const Matrix& log_mel, int bands, OnsetScale scale) {
  return onset_strengths(log_mel, {bands}, scale)[0];
}

}  // namespace dancenet::audio
