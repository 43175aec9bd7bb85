// Trivial baseline dances that give the metrics context (issue 8: the table shows the ground
// truth, the model, and these): for every ground-truth song, a dance of the same length, fps
// and beats made without looking at the music beyond its beat times.
#pragma once

#include "dancenet/eval/sequence.hpp"

#include <vector>

namespace dancenet::eval {

// Every frame is the mean pose of all ground-truth frames (positions and parameters averaged;
// each joint's quaternion renormalised, identity where the mean vanishes). A static dance:
// no kinematic beats (BC = BA = 0) and PVar = 0.
std::vector<Sequence> mean_pose_baseline(const std::vector<Sequence>& ground_truth);

// At every music beat (rounded to a frame) a key pose copied from a random frame of a random
// ground-truth dance; frames in between interpolate linearly between the neighbouring key
// poses (quaternions sign-aligned, lerped and renormalised), frames before the first and
// after the last key hold it. Deterministic for a seed (std::mt19937). Songs without a beat
// inside the dance hold one random pose.
std::vector<Sequence> random_key_pose_baseline(const std::vector<Sequence>& ground_truth, unsigned seed = 0);

}  // namespace dancenet::eval
