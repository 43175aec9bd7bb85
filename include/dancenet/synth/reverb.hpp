// A room's reverberation for synthetic music: what a song recorded in a hall sounds like, so
// that the beat tracker can be measured there (tests/audio/beats_test.cpp, docs/audio.md).
#pragma once

#include <cstdint>
#include <vector>

namespace dancenet::synth {

// Adds to `samples` (mono, at `rate` Hz) their reverberation: the sound convolved with velvet
// noise (one ±1 impulse at a random place in every millisecond, the sparse noise artificial
// reverberators use because it sounds smooth from about 1000 impulses a second) under an
// exponential decay of 60 dB over `rt60` seconds, the tail scaled to the dry sound's energy
// (0 dB direct-to-reverberant, a seat well inside a hall). The tail is cut at the end of the
// buffer. Deterministic for a seed on every standard library (the draws are mt19937_64's
// words, not a distribution). Costs rt60 × 1000 multiply-adds per sample. Throws
// std::invalid_argument unless 0 < rt60 ≤ 10 and rate > 0.
void add_reverberation(std::vector<float>& samples, int rate, double rt60, uint64_t seed);

}  // namespace dancenet::synth
