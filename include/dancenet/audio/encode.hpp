// Encoding a mono signal into bytes in memory (libsndfile's virtual I/O), for files that carry
// the song inside them: the web player embeds it as Ogg Vorbis (export/player.hpp).
#pragma once

#include <string>
#include <vector>

namespace dancenet::audio {

// `mono` (samples in [-1, 1]; beyond is clipped) at `sample_rate` Hz (8000..192000) as an
// Ogg Vorbis stream. `quality` is libsndfile's VBR quality in [0, 1] (0: smallest; mono
// 22.05 kHz at 0.1 is about 30 kbit/s). The stream's serial number is fixed, so the same
// samples give the same bytes (and a web player page the same page). `what` names the signal
// in errors. Throws
// std::runtime_error on empty or non-finite samples, a bad rate or quality, or an encoder failure.
std::string encode_ogg_vorbis(const std::string& what, const std::vector<float>& mono, int sample_rate, double quality);

}  // namespace dancenet::audio
