// Where the notes start relative to the tracked beats. The onset envelope peaks where the
// spectrum changes most between two 93 ms frames, which for soft attacks (piano, strings,
// a soundfont's instruments) is 10–30 ms after the note starts; the steepest rise of the
// signal's energy at 2.9 ms resolution is the attack itself.
#pragma once

#include <vector>

namespace dancenet::audio {

// The median over beats of (steepest rise of the log energy within −80 ms .. +30 ms of the
// beat) − (the beat), in seconds; log energy over 256-sample windows sliding by one 64-sample
// block (Analysis::block_energy). 0 when fewer than 8 beats have a rise to measure.
double attack_latency(const std::vector<float>& block_energy, const std::vector<double>& beats);

}  // namespace dancenet::audio
