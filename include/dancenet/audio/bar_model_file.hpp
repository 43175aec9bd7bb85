// Bar models as files: what `dancenet fit-bars --model` writes and `--bar-model` (beats,
// features), the C API (dancenet_rhythm_options) and the Python module (rhythm) read, so a
// model fitted on a user's own songs is used without rebuilding the library.
//
// The file is a JSON object:
//   {"format": "dancenet-bar-model", "version": 1,
//    "cues": ["harmony_change", "half_bar_change", "bass_onset", "bass_loudness_rise",
//             "onset", "high_onset", "level"],
//    "meters": [{"beats_per_bar": 3, "bias": 0,
//                "position_weights": [[7 numbers], [7 numbers], [7 numbers]],
//                "repeat_weights": [7 numbers]},
//               {"beats_per_bar": 4, ...}]}
// "cues" names the weights' columns (kBarCueNames). A file whose cues are not this build's,
// in this order, is refused: its weights were learned on other measurements. Each meter has
// a row of position weights per beat of its bar (MeterTemplate).
#pragma once

#include <string>

#include "dancenet/audio/bars.hpp"

namespace dancenet::audio {

// Limits a model is checked against when it is read or written.
inline constexpr int kMaxBeatsPerBar = 16;    // a meter's beats per bar (at least 2; each meter once)
inline constexpr double kMaxBarWeight = 1e6;  // |weight| and |bias|: larger is a broken fit

// Throws std::runtime_error "WHERE: problem" unless the model is one the reader accepts: at
// least one meter, each of 2..kMaxBeatsPerBar beats and given once, a row of position weights
// per beat, every weight and bias finite and within ±kMaxBarWeight.
void check_bar_model(const BarModel& model, const std::string& where);

// The model as the file's text; every number reads back to the same double.
std::string bar_model_text(const BarModel& model);

// Writes bar_model_text(model) to `path` atomically (write_text_file). A model the reader
// would refuse (below) throws "PATH: not written: problem" and writes nothing.
void write_bar_model(const std::string& path, const BarModel& model);

// Reads and checks a bar model file. Throws std::runtime_error "PATH: problem": core's JSON
// errors, then not a bar model, another version, other cues, no meters, a meter out of
// 2..kMaxBeatsPerBar or given twice, weights of the wrong shape, not numbers, not finite or
// past kMaxBarWeight.
BarModel read_bar_model(const std::string& path);

}  // namespace dancenet::audio
