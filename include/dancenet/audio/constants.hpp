// The analysis constants of the audio module, in one place (librosa's defaults).
//
// Every feature, onset envelope and beat time in the project is computed at these
// settings, so models trained on one machine's features apply to another's.
#pragma once

namespace dancenet::audio {

inline constexpr int kSampleRate = 22050;  // Hz, every decoded signal is resampled to this
inline constexpr int kNfft = 2048;         // STFT frame length (samples), Hann window
inline constexpr int kHop = 512;           // STFT hop (samples): frame t is centred at t*kHop
inline constexpr int kBins = kNfft / 2 + 1;
inline constexpr double kFrameRate = double(kSampleRate) / kHop;  // ≈ 43.07 frames per second

inline constexpr int kMelBands = 40;   // Slaney mel bands, 0 Hz .. Nyquist
inline constexpr int kMfcc = 13;       // DCT-II (orthonormal) coefficients kept
inline constexpr int kDeltaWidth = 9;  // Savitzky–Golay window of the Δ and ΔΔ features
inline constexpr int kChroma = 12;     // pitch classes C, C#, ..., B

// Layout of one 52-number frame feature vector.
inline constexpr int kMfccOffset = 0;     // 13 MFCC
inline constexpr int kDeltaOffset = 13;   // 13 ΔMFCC
inline constexpr int kDelta2Offset = 26;  // 13 ΔΔMFCC
inline constexpr int kEnergyOffset = 39;  // 1 log energy
inline constexpr int kChromaOffset = 40;  // 12 chroma
inline constexpr int kFeatureDim = 52;

// Longest input accepted (a decoded hour costs ~320 MB as float samples, the streaming
// analysis ~70 MB; past this an input is more likely a mistake than a song).
inline constexpr double kMaxDurationSeconds = 3 * 3600.0;

}  // namespace dancenet::audio
