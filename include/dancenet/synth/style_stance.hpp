// How each style carries the upper body, whatever move is danced: house's forearms up in
// front, hip-hop's forward lean and low arms, pop/rock's loose tall frame, the waltz's
// partner hold, latin's salsa arms, the ballad's soft hanging arms. Real capture is shared
// between styles (a salsa step suits house too), so the carriage is much of what tells the
// styles apart, as it does for human dancers.
//
// The layer of a style is, per joint, the rotation from a neutral stance (standing, arms
// hanging) to the style's stance, taken at `kStanceWeight` of its angle; perform applies it
// on top of every move's local rotations (right-multiplied) for the spine, neck, head,
// collars, arms and wrists. Legs are left alone: the moves' legs carry the weight.
#pragma once

#include "dancenet/synth/move.hpp"
#include "dancenet/synth/style.hpp"

namespace dancenet::synth {

inline constexpr float kStanceWeight = 1.0f;

// The style's carriage layer (identity for the pelvis and the legs).
const JointRotations& style_layer(Style style);

// `rotations` with the style's layer applied.
JointRotations with_style(const JointRotations& rotations, Style style);

}  // namespace dancenet::synth
