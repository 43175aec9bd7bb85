// What every animation writer (glTF, FBX) refuses before it writes anything: a bad motion,
// and Hermite tracks that are missing for `curves`, of the wrong size, or describe another
// dance than the motion's frames. `format` ("glTF export", "FBX export") opens each message.
#pragma once

#include "dancenet/export/gltf.hpp"
#include "dancenet/motion/motion.hpp"

namespace dancenet::exporter {

// Rotations are normalised on the way out, so they need only be within 1e-2 of unit length.
void check_animation_input(const motion::Motion& motion, const GltfOptions& options, const char* format);

// The tracks must describe the same motion: checked at every frame (1e-3: metres and
// quaternion components), so a caller cannot ship curves that disagree with its frames.
void check_tracks_match(const motion::Motion& motion, const MotionTracks& tracks, const char* format);

}  // namespace dancenet::exporter
