// Hann window, Slaney mel and chroma filterbanks (librosa's definitions, see filters.hpp).
#include "dancenet/audio/filters.hpp"

#include <cmath>

namespace dancenet::audio {
namespace {
constexpr double kMelLinearStep = 200.0 / 3.0;  // Hz per mel below 1 kHz
constexpr double kMelBreakHz = 1000.0;
constexpr double kMelBreak = kMelBreakHz / kMelLinearStep;  // = 15 mels
const double kMelLogStep = std::log(6.4) / 27.0;            // mels per log-Hz above 1 kHz
}  // namespace

std::vector<float> hann_window(int n) {
  std::vector<float> w(n);
  for (int i = 0; i < n; ++i) w[i] = float(0.5 - 0.5 * std::cos(2.0 * M_PI * i / n));
  return w;
}

double hz_to_mel(double hz) {
  return hz < kMelBreakHz ? hz / kMelLinearStep : kMelBreak + std::log(hz / kMelBreakHz) / kMelLogStep;
}

double mel_to_hz(double mel) {
  return mel < kMelBreak ? mel * kMelLinearStep : kMelBreakHz * std::exp(kMelLogStep * (mel - kMelBreak));
}

Matrix mel_filterbank(int n_mels, int sample_rate, int n_fft) {
  const int bins = n_fft / 2 + 1;
  std::vector<double> edges(n_mels + 2);
  const double top = hz_to_mel(sample_rate / 2.0);
  for (int i = 0; i < n_mels + 2; ++i) edges[i] = mel_to_hz(top * i / (n_mels + 1));
  Matrix fb = Matrix::Zero(n_mels, bins);
  for (int m = 0; m < n_mels; ++m) {
    const double lo = edges[m], mid = edges[m + 1], hi = edges[m + 2];
    const double area_norm = 2.0 / (hi - lo);
    for (int k = 0; k < bins; ++k) {
      const double f = double(k) * sample_rate / n_fft;
      const double rise = (f - lo) / (mid - lo), fall = (hi - f) / (hi - mid);
      const double w = std::max(0.0, std::min(rise, fall));
      fb(m, k) = float(w * area_norm);
    }
  }
  return fb;
}

Matrix chroma_filterbank(int sample_rate, int n_fft) {
  constexpr int kN = 12;
  constexpr double kCentreOctave = 5.0, kOctaveWidth = 2.0;
  // Pitch of every FFT bin in semitones above C0-ish (A440/16 is octave 0 of "octs");
  // bin 0 (0 Hz) is given a pitch 1.5 octaves below bin 1, as librosa does.
  std::vector<double> pitch(n_fft), width(n_fft);
  for (int k = 1; k < n_fft; ++k) pitch[k] = kN * std::log2(double(k) * sample_rate / n_fft / (440.0 / 16.0));
  pitch[0] = pitch[1] - 1.5 * kN;
  for (int k = 0; k + 1 < n_fft; ++k) width[k] = std::max(pitch[k + 1] - pitch[k], 1.0);
  width[n_fft - 1] = 1.0;

  const int bins = n_fft / 2 + 1;
  Matrix fb(kN, bins);
  for (int k = 0; k < bins; ++k) {
    double col[kN], norm = 0;
    for (int c = 0; c < kN; ++c) {
      // Distance from the bin's pitch to pitch class c, wrapped into [-6, 6).
      double d = std::fmod(pitch[k] - c + 6.0 + 10.0 * kN, double(kN)) - 6.0;
      col[c] = std::exp(-0.5 * std::pow(2.0 * d / width[k], 2));
      norm += col[c] * col[c];
    }
    norm = std::sqrt(norm);
    const double octave_weight = std::exp(-0.5 * std::pow((pitch[k] / kN - kCentreOctave) / kOctaveWidth, 2));
    // Rows were built from A (pitch class 0 = A); rotate so row 0 is C (3 semitones up).
    for (int c = 0; c < kN; ++c) fb((c - 3 + kN) % kN, k) = float(col[c] / norm * octave_weight);
  }
  return fb;
}

}  // namespace dancenet::audio
