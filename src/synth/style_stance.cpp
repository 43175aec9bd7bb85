// The styles' stances and the carriage layers made from them (see style_stance.hpp).
#include "dancenet/synth/style_stance.hpp"

#include "authored_phrase.hpp"

namespace dancenet::synth {
namespace {

using authored::B;
using authored::L;
using authored::Pose;
using authored::R;

// Each style's stance, posed with the authoring builder (anatomical degrees, pose.hpp).
PoseChannels stance(Style style) {
  Pose p;
  switch (style) {
    case Style::House: p.leg(B, 10, 6, 6, 22).arm(B, -45, 35, 0, 80); break;  // forearms up in front
    case Style::HipHop: p.torso(15, 0, 0).head(8, 0, 0).arm(B, -72, 10, 0, 40).collar(B, 8, 10); break;  // leaning in
    case Style::PopRock: p.torso(-3, 0, 0).arm(B, -75, 5, 0, 20).head(-5, 0, 0); break;  // tall, arms loose
    case Style::Waltz: p.arm(L, 20, 45, 30, 70).arm(R, 0, 40, 0, 60).torso(-4, 0, 0).head(-5, 15, 0); break;  // partner hold
    case Style::Latin: p.arm(B, -30, 30, 0, 95).torso(0, 0, 0); break;  // salsa arms
    case Style::Ballad: p.arm(B, -65, 10, 0, 15).head(5, 0, 0); break;  // soft hanging arms
  }
  return p.channels();
}

bool carried(int joint) {  // the joints the layer turns: spine, neck, head, collars, arms, wrists
  return joint == kSpine1 || joint == kSpine2 || joint == kSpine3 || (joint >= kNeck && joint <= kRWrist);
}

JointRotations layer(Style style) {
  Pose neutral;
  neutral.arm(B, -75, 5, 0, 10);  // standing, arms hanging
  const PoseChannels from = neutral.channels(), to = stance(style);
  JointRotations out;
  for (int j = 0; j < kMoveJoints; ++j) {
    out[j] = Eigen::Quaternionf::Identity();
    if (!carried(j)) continue;
    const Eigen::Quaternionf d = joint_rotation(from, j).conjugate() * joint_rotation(to, j);
    out[j] = Eigen::Quaternionf::Identity().slerp(kStanceWeight, d).normalized();
  }
  return out;
}

}  // namespace

const JointRotations& style_layer(Style style) {
  static const JointRotations layers[kStyleCount] = {layer(Style::House), layer(Style::HipHop), layer(Style::PopRock),
                                                     layer(Style::Waltz), layer(Style::Latin), layer(Style::Ballad)};
  return layers[static_cast<int>(style)];
}

JointRotations with_style(const JointRotations& r, Style style) {
  const JointRotations& l = style_layer(style);
  JointRotations out;
  for (int j = 0; j < kMoveJoints; ++j) out[j] = (r[j] * l[j]).normalized();
  return out;
}

}  // namespace dancenet::synth
