// Root travel that the legs carry: a generated dance's pelvis may drift across the floor
// while its feet slide (its root positions are predicted beat by beat, independently of what
// the legs do). This moves the root horizontally so that the supporting foot — the lower
// ankle — stays where it is while it bears weight, as a dancer's body travels over the foot
// it stands on. Heights are kept. A change of support (the other ankle becomes the lower one
// by more than 1 cm) plants the new foot where it is. The correction leaks back towards the
// given root with time constant `leak_s` (0: never), so the dancer keeps the given root's
// place on the floor over seconds while the feet hold over a step.
// For motions on the SMPL skeleton (ankles 7 and 8).
#pragma once

#include "dancenet/motion/motion.hpp"

namespace dancenet::motion {

// In place. No-op for fewer than 2 frames; throws std::runtime_error for another skeleton.
void root_from_support_foot(Motion& motion, double leak_s = 1.0);

}  // namespace dancenet::motion
