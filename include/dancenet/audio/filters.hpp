// The fixed linear maps of the analysis: the Hann window, the Slaney mel filterbank and
// the chroma filterbank, built once for a (sample rate, n_fft) pair.
//
// Both filterbanks follow librosa's definitions (librosa.filters.mel with htk=False,
// norm="slaney"; librosa.filters.chroma with tuning 0, ctroct 5, octwidth 2, norm 2,
// base_c), so features agree with the Python world's conventions.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace dancenet::audio {

using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Periodic Hann window of length n (scipy.signal.get_window("hann", n)), as librosa's STFT.
std::vector<float> hann_window(int n);

// Slaney's mel scale: linear below 1 kHz (200/3 Hz per mel), logarithmic above.
double hz_to_mel(double hz);
double mel_to_hz(double mel);

// Mel filterbank, n_mels × (n_fft/2+1): triangles between n_mels+2 points equally spaced
// on the mel scale from 0 Hz to Nyquist, each scaled by 2/(f_right − f_left) (area norm).
Matrix mel_filterbank(int n_mels, int sample_rate, int n_fft);

// Chroma filterbank, 12 × (n_fft/2+1), rows C, C#, ..., B: for each FFT bin a Gaussian
// bump (in semitones) around its pitch class, each column scaled to unit L2 norm, then
// weighted by a Gaussian over octaves centred on octave 5 (C5 ≈ 523 Hz), 2 octaves wide.
// Reference tuning A4 = 440 Hz (no tuning estimation).
Matrix chroma_filterbank(int sample_rate, int n_fft);

}  // namespace dancenet::audio
