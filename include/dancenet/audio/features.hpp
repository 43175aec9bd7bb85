// Frame features of a signal: STFT power → log-mel, MFCC, Δ, ΔΔ, log energy, chroma, and
// the onset-strength envelope the beat tracker reads.
//
// Conventions (constants.hpp): 22050 Hz, periodic Hann window, n_fft 2048, hop 512,
// centred frames with zero padding of n_fft/2 on both sides (librosa ≥ 0.10's stft
// default), so a signal of N samples has T = 1 + N/512 frames and frame t is centred at
// t·512 samples (t·512/22050 s).
//
//   power      |X_t(k)|², k = 0..1024, from KissFFT's real FFT
//   log-mel    power_to_db of the 40-band Slaney mel spectrogram as librosa: 10·log10(max(1e-10, S)),
//              ref 1.0, then floored at (max over the whole signal − 80 dB)
//   MFCC       DCT-II, orthonormal, of the log-mel over bands; coefficients 0..12
//   Δ, ΔΔ      Savitzky–Golay derivatives (width 9, polynomial order 1 resp. 2, edges fitted
//              with the polynomial of the first/last 9 frames) = librosa.feature.delta
//   log energy ln(1e-10 + Σ_n (w[n]·x_t[n])²), the windowed frame's energy
//   chroma     12-bin chroma filterbank (filters.hpp) · power, each frame divided by its
//              maximum (librosa chroma_stft, norm=inf, tuning 0); an all-zero frame stays 0
//   onset      o[t] = mean over bands of max(0, L[t−1] − L[t−2]) of the log-mel L, zero for
//              t < 2: the first difference delayed by one frame, so a peak sits at the
//              onset's time (librosa's onset_strength delays by n_fft/(2·hop) = 2 frames,
//              which measured 27 ms late on drum hits; one frame measured within 5 ms).
//              OnsetScale::kMagnitude takes the same difference of the magnitudes
//              10^(L/20): the flux the beat tracker adds (beats.hpp, loudness_weight)
#pragma once

#include <string>
#include <vector>

#include "dancenet/audio/constants.hpp"
#include "dancenet/audio/filters.hpp"

namespace dancenet::audio {

inline constexpr int kEnergyBlock = 64;  // samples per Analysis::block_energy entry

// Everything the analysis of one signal yields. T = number of frames.
struct Analysis {
  Matrix log_mel;            // T × 40, dB
  Matrix frames;             // T × 52: [MFCC 13 | Δ 13 | ΔΔ 13 | log energy 1 | chroma 12]
  std::vector<float> onset;  // T, onset strength (dB per band, ≥ 0)
  std::vector<float> accent; // T, the same over the bands below ≈ 2.9 kHz (kAccentBands)
  // Σ x² over consecutive blocks of kEnergyBlock samples (≈ 2.9 ms): the time resolution at
  // which beats are moved onto the notes' attacks (beats.hpp, BeatOptions::align_attacks).
  std::vector<float> block_energy;
  size_t samples = 0;        // length of the analysed 22050 Hz signal
  double duration() const { return double(samples) / kSampleRate; }
  int num_frames() const { return int(frames.rows()); }
};

// Time (s) of the centre of frame t.
inline double frame_time(int t) { return double(t) * kHop / kSampleRate; }

// Streaming analysis: push the 22050 Hz signal in pieces of any size, then finish().
// Memory: 53 floats per frame plus fixed buffers while streaming (an hour: ≈ 33 MB), then
// the Analysis itself (92 floats per frame: ≈ 57 MB for an hour).
class FrameAnalyzer {
 public:
  FrameAnalyzer();
  ~FrameAnalyzer();
  FrameAnalyzer(const FrameAnalyzer&) = delete;
  FrameAnalyzer& operator=(const FrameAnalyzer&) = delete;

  void push(const float* samples, size_t count);
  // Analyses the frames left (the end is zero padded) and computes the features. A signal
  // shorter than one hop still yields one frame. Call once.
  Analysis finish();

 private:
  struct Impl;
  Impl* impl_;
};

// Analyses a whole 22050 Hz signal (same results as streaming it).
Analysis analyze(const std::vector<float>& samples);

// Decodes `path` (any format, rate, channel count; see io.hpp) and analyses it as it is
// decoded: the decoded signal is never held whole, so an hour stays well under 100 MB.
Analysis analyze_file(const std::string& path);

// The pieces finish() is built from, public for tests and for other callers:
// librosa.power_to_db (ref 1, amin 1e-10, top_db 80) of a power matrix, in place.
void power_to_db(Matrix& power, float top_db = 80.0f);
// DCT-II (orthonormal) of each row of `log_mel`, first n_coeffs coefficients: T × n_coeffs.
Matrix mfcc_from_log_mel(const Matrix& log_mel, int n_coeffs = kMfcc);
// Savitzky–Golay derivative of `order` (1 or 2) along rows (time), width 9 (odd, ≥ 3).
// Fewer than `width` frames: the polynomial is fitted to all frames (0 if too few).
Matrix delta(const Matrix& x, int order, int width = kDeltaWidth);
// What the onset envelope takes the rise of: each band's level in dB (librosa's,
// Analysis::onset), where every band's rise counts alike however quiet the band (a hi-hat out
// of silence rises by tens of dB in each top band), or its magnitude 10^(dB/20), where loud
// events count in proportion to their size, so the kick, the bass and a full chord outweigh
// the hi-hats and the snare's noise (beats.hpp, BeatOptions::loudness_weight).
enum class OnsetScale { kDecibel, kMagnitude };
// The onset envelope of a log-mel matrix (see the header comment), over bands
// [0, bands) (all when bands ≤ 0).
std::vector<float> onset_strength(const Matrix& log_mel, int bands = 0, OnsetScale scale = OnsetScale::kDecibel);
// The onset envelopes over bands [0, bands[k]) for each k, in one pass over the log-mel (each
// frame's levels taken once): equal, bit for bit, to onset_strength for each band count.
std::vector<std::vector<float>> onset_strengths(const Matrix& log_mel, const std::vector<int>& bands,
                                                OnsetScale scale = OnsetScale::kDecibel);
inline constexpr int kAccentBands = 25;  // mel bands 0..24: up to ≈ 2.9 kHz

}  // namespace dancenet::audio
