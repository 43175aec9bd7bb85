// Planting the feet of a dance: a foot that bears weight stays where it was put.
//
// A foot is in contact in the frames where its lowest sole point (heel or toe, as
// floor_height measures) is within 2.5 cm of the floor and its ankle moves slower than
// 0.9 m/s horizontally; runs shorter than 3 frames are ignored. Over each contact the
// ankle is held where it landed (its own height kept) until the motion would pull it more
// than 5 cm away, then dragged along at that distance (a pivot or a slide), with a 4-frame
// ramp in and out; the leg (hip and knee) is solved by two-bone IK to reach it, the foot
// keeping its world orientation. A target out of the leg's reach is met as far as the
// straight leg allows.
#pragma once

#include "dancenet/motion/motion.hpp"

namespace dancenet::synth {

// Plants both feet of a motion on the SMPL skeleton, in place.
void plant_feet(motion::Motion& motion);

}  // namespace dancenet::synth
