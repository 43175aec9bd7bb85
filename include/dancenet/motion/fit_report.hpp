// `dancenet fit`'s report as data: the Hermite curves of every fit method fitted at the key
// times of a motion, and each one's reconstruction error. The command line prints it; the
// Python module's dancenet.fit returns it.
#pragma once

#include "dancenet/motion/motion.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace dancenet::motion {

// Where the keys are.
struct FitKeys {
  std::vector<double> times;  // seconds from the first kept frame: a music's beats, a beats file's times
  std::string music;          // not empty: `times` are this music file's tracked beats (fewer than 2 is its fault)
  double interval = 0;        // > 0 with no times: a key every `interval` seconds
};

// Fits every method of hermite.hpp's kAllFitMethods to `motion` from frame `start_frame` on
// (earlier frames dropped, e.g. a T-pose) with keys at `keys`, and measures each fit on the
// moving joints (fit_error.hpp). Returns DESIGN.md's object {"frames", "fps", "intervals",
// "joints", "moving_joints", "methods": {name: {"rot_rms_deg", "rot_max_deg", "pos_rms_cm",
// "pos_max_cm", "seconds"}}} ("seconds": that method's fitting time). Throws
// std::runtime_error naming `name` (the motion) or keys.music: a start frame past the end,
// fewer than 2 beats in the music, fewer than 2 key times inside the motion.
nlohmann::json fit_report(const Motion& motion, const std::string& name, int start_frame, const FitKeys& keys);

}  // namespace dancenet::motion
