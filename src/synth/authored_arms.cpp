// Authored arm phrases: the arms travel through several poses (waves, punches, reaches,
// circles, port de bras, claps, points, vogue frames, salsa styling), with both arms or one,
// over a groove of the legs (bounce, sway or taps) so the whole body dances.
#include "authored_phrase.hpp"

namespace dancenet::synth::authored {
namespace {

using Edit = std::function<void(Pose&)>;

// A layer of arm keys at evenly spaced phases (0, T/n, ..., T), the arms trailing by `lag`.
Layer& arm_keys(Phrase& p, const std::vector<Edit>& poses, float lag = 0.08f) {
  Layer& l = p.layer(lag);
  const float dt = float(p.beats()) / (poses.size() - 1);
  for (size_t k = 0; k < poses.size(); ++k) l.key(k * dt, poses[k]);
  return l;
}

void chamber(Pose& q, Side s) { q.arm(s, -65, -25, 0, 110).wrist(s, 0, 0, 0); }

}  // namespace

std::vector<BaseMove> arm_moves() {
  return {
      {"wave", 2, {0.7f, 1, 0.5f, 0, 0.4f, 0.5f}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         // A wave from the left fingertips through the shoulders to the right fingertips.
         groove(p, Groove::Sway, 0.6f);
         arm_keys(p, {[](Pose& q) { q.arm(B, 0, 0, -10, 10).wrist(L, 0, 0, 0); },
                      [](Pose& q) { q.wrist(L, -40, 0, 0).arm(L, 5, 0, -40, 40); },
                      [](Pose& q) { q.wrist(L, 30, 0, 0).arm(L, 10, 0, -10, 10).collar(L, 18, 0).torso(0, 0, -8); },
                      [](Pose& q) { q.collar(L, 0, 0).collar(R, 18, 0).torso(0, 0, 8).arm(R, 5, 0, -40, 40).wrist(R, -40, 0, 0).wrist(L, 0, 0, 0); },
                      [](Pose& q) { q.collar(R, 0, 0).torso(0, 0, 0).arm(R, -5, 0, -10, 10).wrist(R, 30, 0, 0); },
                      [](Pose& q) { q.arm(B, 0, 0, -10, 10).wrist(R, 0, 0, 0); }},
                  0);
       }},
      {"arm_wave_single", 2, {0.6f, 0.9f, 0.4f, 0, 0.3f, 0.6f}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Bounce, 0.5f);
         arm_keys(p, {[](Pose& q) { q.arm(L, 0, 20, -10, 10); },
                      [](Pose& q) { q.collar(L, 15, 0).arm(L, 10, 20, -40, 45).wrist(L, 30, 0, 0); },
                      [](Pose& q) { q.collar(L, 0, 0).arm(L, 0, 20, -60, 60).wrist(L, -35, 0, 0); },
                      [](Pose& q) { q.arm(L, -10, 20, -20, 20).wrist(L, 25, 0, 20); },
                      [](Pose& q) { q.arm(L, 0, 20, -10, 10).wrist(L, 0, 0, 0); }},
                  0.12f);
       }},
      {"snake_arms", 2, {0.3f, 0.4f, 0.3f, 0, 0.6f, 0.8f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Sway, 0.5f);
         arm_keys(p, {[](Pose& q) { q.arm(L, 10, 60, -20, 20).arm(R, -10, 60, -20, 40).wrist(L, 30, 0, 0).wrist(R, -30, 0, 0); },
                      [](Pose& q) { q.arm(L, -10, 60, -20, 40).arm(R, 10, 60, -20, 20).wrist(L, -30, 0, 30).wrist(R, 30, 0, -20); },
                      [](Pose& q) { q.arm(L, 10, 60, -20, 20).arm(R, -10, 60, -20, 40).wrist(L, 30, 0, 0).wrist(R, -30, 0, 0); }},
                  0.15f);
         p.layer(0.3f).key(0).key(1, [](Pose& q) { q.torso(0, 10, 6).head(0, -10, 0); }).close();
       }},
      {"punch_forward", 2, {0.9f, 0.8f, 0.9f, 0, 0.2f, 0}, kBig | kLow | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Bounce);
         arm_keys(p, {[](Pose& q) { chamber(q, L); chamber(q, R); },
                      [](Pose& q) { q.arm(L, -5, 85, -90, 5).torso(0, -15, 0); },
                      [](Pose& q) { chamber(q, L); q.torso(0, 0, 0); },
                      [](Pose& q) { q.arm(R, -5, 85, -90, 5).torso(0, 15, 0); },
                      [](Pose& q) { chamber(q, R); q.torso(0, 0, 0); }},
                  0.12f);
       }},
      {"punch_up", 2, {1, 0.8f, 0.9f, 0, 0.2f, 0}, kBig | kLow | kDouble,
       [](Phrase& p, const Params&) {
         p.accent();
         groove(p, Groove::Bounce);
         arm_keys(p, {[](Pose& q) { q.arm(B, -40, 20, 0, 120); },
                      [](Pose& q) { q.arm(L, 85, 15, 0, 5).head(-12, 10, 0).torso(-4, 0, -4); },
                      [](Pose& q) { q.arm(L, -40, 20, 0, 120).head(0, 0, 0).torso(0, 0, 0); },
                      [](Pose& q) { q.arm(R, 85, 15, 0, 5).head(-12, -10, 0).torso(-4, 0, 4); },
                      [](Pose& q) { q.arm(R, -40, 20, 0, 120).head(0, 0, 0).torso(0, 0, 0); }},
                  0.12f);
       }},
      {"punch_side", 2, {0.8f, 0.8f, 0.7f, 0, 0.3f, 0}, kBig | kLow | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Bounce);
         arm_keys(p, {[](Pose& q) { q.arm(B, -30, 40, 0, 120); },
                      [](Pose& q) { q.arm(L, 5, 0, -90, 5).head(0, 30, 0).torso(0, 0, -6); },
                      [](Pose& q) { q.arm(L, -30, 40, 0, 120).head(0, 0, 0).torso(0, 0, 0); },
                      [](Pose& q) { q.arm(R, 5, 0, -90, 5).head(0, -30, 0).torso(0, 0, 6); },
                      [](Pose& q) { q.arm(R, -30, 40, 0, 120).head(0, 0, 0).torso(0, 0, 0); }},
                  0.12f);
       }},
      {"double_punch", 2, {0.8f, 0.9f, 0.8f, 0, 0.2f, 0}, kBig | kLow | kDouble,
       [](Phrase& p, const Params&) {
         p.accent();
         groove(p, Groove::Bounce, 1.2f);
         arm_keys(p, {[](Pose& q) { chamber(q, B); },
                      [](Pose& q) { q.arm(B, 0, 80, -90, 5).torso(8, 0, 0).head(5, 0, 0); },
                      [](Pose& q) { chamber(q, B); q.torso(0, 0, 0).head(0, 0, 0); },
                      [](Pose& q) { q.arm(B, 30, 70, -90, 5).torso(-4, 0, 0).head(-10, 0, 0); },
                      [](Pose& q) { chamber(q, B); q.torso(0, 0, 0).head(0, 0, 0); }},
                  0.12f);
       }},
      {"uppercut", 2, {0.6f, 0.9f, 0.6f, 0, 0.2f, 0}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Bounce, 1.2f);
         arm_keys(p, {[](Pose& q) { q.arm(B, -50, 40, 0, 100); },
                      [](Pose& q) { q.arm(L, -70, 10, 0, 90).torso(15, -15, 0); },
                      [](Pose& q) { q.arm(L, 20, 70, -90, 110).torso(-5, 15, 0).head(-5, 10, 0); },
                      [](Pose& q) { q.arm(L, -50, 40, 0, 100).arm(R, -70, 10, 0, 90).torso(15, 15, 0).head(0, 0, 0); },
                      [](Pose& q) { q.arm(R, 20, 70, -90, 110).torso(-5, -15, 0).head(-5, -10, 0); },
                      [](Pose& q) { q.arm(B, -50, 40, 0, 100).torso(0, 0, 0).head(0, 0, 0); }},
                  0.12f);
       }},
      {"reach_up", 2, {0.5f, 0.4f, 0.6f, 0.3f, 0.4f, 1}, kBig | kHalf | kLow,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Sway, 0.5f);
         arm_keys(p, {[](Pose& q) { q.arm(B, -65, 15, 0, 25); },
                      [](Pose& q) { q.arm(L, 20, 40, -20, 40).wrist(L, 20, 0, 40).torso(-3, 0, 0); },
                      [](Pose& q) { q.arm(L, 88, 20, -20, 5).wrist(L, -20, 0, 60).torso(-10, 0, -8).head(-20, 10, 0).collar(L, 15, 0); },
                      [](Pose& q) { q.arm(L, 30, 0, -20, 20).wrist(L, 20, 0, 20).torso(-3, 0, -3).head(-5, 15, 0).collar(L, 0, 0); },
                      [](Pose& q) { q.arm(L, -65, 15, 0, 25).wrist(L, 0, 0, 0).torso(0, 0, 0).head(0, 0, 0); }},
                  0.2f);
       }},
      {"reach_side", 2, {0.5f, 0.5f, 0.6f, 0.3f, 0.4f, 0.9f}, kBig | kHalf | kLow,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Sway, 0.7f);
         arm_keys(p, {[](Pose& q) { q.arm(B, -65, 15, 0, 25); },
                      [](Pose& q) { q.arm(L, 0, 10, -20, 5).wrist(L, -30, 0, 0).arm(R, -20, 40, -20, 70).torso(0, 10, -10).head(0, 35, 0); },
                      [](Pose& q) { q.arm(B, -65, 15, 0, 25).wrist(L, 0, 0, 0).torso(0, 0, 0).head(0, 0, 0); },
                      [](Pose& q) { q.arm(R, 0, 10, -20, 5).wrist(R, -30, 0, 0).arm(L, -20, 40, -20, 70).torso(0, -10, 10).head(0, -35, 0); },
                      [](Pose& q) { q.arm(B, -65, 15, 0, 25).wrist(R, 0, 0, 0).torso(0, 0, 0).head(0, 0, 0); }},
                  0.15f);
       }},
      {"reach_forward", 2, {0.5f, 0.5f, 0.7f, 0.2f, 0.3f, 0.9f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Bounce, 0.6f);
         arm_keys(p, {[](Pose& q) { q.arm(B, -60, 30, 0, 90); },
                      [](Pose& q) { q.arm(B, 5, 85, -10, 5).wrist(B, -30, 0, 20).torso(15, 0, 0).head(0, 0, 0); },
                      [](Pose& q) { q.arm(B, -60, 30, 0, 90).wrist(B, 0, 0, 0).torso(0, 0, 0); }},
                  0.15f);
       }},
      {"arm_circles", 2, {0.5f, 0.3f, 0.7f, 0.2f, 0.3f, 0.6f}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::UpBounce, 0.5f);
         arm_keys(p, {[](Pose& q) { q.arm(B, -60, 30, 0, 10); }, [](Pose& q) { q.arm(B, 10, 80, 0, 10); },
                      [](Pose& q) { q.arm(B, 85, 20, 0, 10); }, [](Pose& q) { q.arm(B, 20, -20, 0, 10); },
                      [](Pose& q) { q.arm(B, -60, 30, 0, 10); }},
                  0.1f);
       }},
      {"windmill", 2, {0.6f, 0.4f, 0.9f, 0, 0.2f, 0.2f}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Bounce, 0.6f);
         arm_keys(p, {[](Pose& q) { q.arm(L, 85, 10, 0, 5).arm(R, -70, 10, 0, 5); },
                      [](Pose& q) { q.arm(L, 10, 80, 0, 5).arm(R, 10, -30, 0, 5).torso(5, -15, 0); },
                      [](Pose& q) { q.arm(L, -70, 10, 0, 5).arm(R, 85, 10, 0, 5).torso(0, 0, 0); },
                      [](Pose& q) { q.arm(L, 10, -30, 0, 5).arm(R, 10, 80, 0, 5).torso(5, 15, 0); },
                      [](Pose& q) { q.arm(L, 85, 10, 0, 5).arm(R, -70, 10, 0, 5).torso(0, 0, 0); }},
                  0.12f);
       }},
      {"port_de_bras", 4, {0, 0, 0.1f, 0.6f, 0.2f, 1}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         // Bras bas, first (rounded in front), fifth (rounded above), second (open), bras bas.
         p.base().foot(L, 0.02f, 0, 0, 0, 35).foot(R, -0.02f, 0, 0, 0, 35);
         groove(p, Groove::Sway, 0.3f);
         arm_keys(p, {[](Pose& q) { q.arm(B, -65, 20, -20, 25).wrist(B, 10, 0, 0); },
                      [](Pose& q) { q.arm(B, -15, 65, -20, 55).wrist(B, 10, 0, 20).head(5, -15, 0); },
                      [](Pose& q) { q.arm(B, 80, 25, -20, 35).wrist(B, 0, 0, 30).head(-15, 15, 0).torso(-6, 0, 0); },
                      [](Pose& q) { q.arm(B, 5, 10, -20, 15).wrist(B, -15, 0, 50).head(0, 25, 0).torso(0, 0, 0); },
                      [](Pose& q) { q.arm(B, -65, 20, -20, 25).wrist(B, 10, 0, 0).head(0, 0, 0); }},
                  0.25f);
       }},
      {"port_de_bras_side", 4, {0, 0, 0.1f, 0.6f, 0.2f, 1}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Sway, 0.4f);
         arm_keys(p, {[](Pose& q) { q.arm(B, 5, 10, -20, 15); },
                      [](Pose& q) { q.arm(R, 80, 20, -20, 30).arm(L, -20, 30, -20, 50).torso(0, 0, 18).head(-10, 20, 10).wrist(R, -20, 0, 40); },
                      [](Pose& q) { q.arm(B, 5, 10, -20, 15).torso(0, 0, 0).head(0, 0, 0).wrist(R, 0, 0, 0); },
                      [](Pose& q) { q.arm(L, 80, 20, -20, 30).arm(R, -20, 30, -20, 50).torso(0, 0, -18).head(-10, -20, -10).wrist(L, -20, 0, 40); },
                      [](Pose& q) { q.arm(B, 5, 10, -20, 15).torso(0, 0, 0).head(0, 0, 0).wrist(L, 0, 0, 0); }},
                  0.2f);
       }},
      {"clap_front", 2, {0.8f, 0.7f, 1, 0.2f, 0.5f, 0.2f}, kBig | kLow | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Taps, 0.8f);
         arm_keys(p, {[](Pose& q) { q.arm(B, -30, 55, -20, 60).wrist(B, 20, 0, 20); },
                      [](Pose& q) { q.arm(B, -10, 75, -20, 55).wrist(B, 0, 0, 55).torso(8, 0, 0); },
                      [](Pose& q) { q.arm(B, -30, 55, -20, 60).wrist(B, 20, 0, 20).torso(0, 0, 0); },
                      [](Pose& q) { q.arm(B, -10, 75, -20, 55).wrist(B, 0, 0, 55).torso(8, 0, 0); },
                      [](Pose& q) { q.arm(B, -30, 55, -20, 60).wrist(B, 20, 0, 20).torso(0, 0, 0); }},
                  0.12f);
       }},
      {"clap_overhead", 2, {0.8f, 0.5f, 1, 0, 0.4f, 0.2f}, kBig | kLow,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Bounce, 0.7f);
         arm_keys(p, {[](Pose& q) { q.arm(B, 40, 40, -20, 30); }, [](Pose& q) { q.arm(B, 90, 30, -20, 15).wrist(B, 0, 0, 60).head(-15, 0, 0); },
                      [](Pose& q) { q.arm(B, 40, 40, -20, 30).wrist(B, 0, 0, 0).head(0, 0, 0); },
                      [](Pose& q) { q.arm(B, 90, 30, -20, 15).wrist(B, 0, 0, 60).head(-15, 0, 0); },
                      [](Pose& q) { q.arm(B, 40, 40, -20, 30).wrist(B, 0, 0, 0).head(0, 0, 0); }},
                  0.12f);
       }},
      {"clap_side_to_side", 2, {0.7f, 0.6f, 0.9f, 0.1f, 0.6f, 0.1f}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Sway, 0.8f);
         arm_keys(p, {[](Pose& q) { q.arm(B, -30, 50, -20, 60); },
                      [](Pose& q) { q.arm(L, -5, 40, -20, 50).arm(R, -10, 90, -20, 60).wrist(B, 0, 0, 60).torso(0, 20, 0).head(0, 30, 0); },
                      [](Pose& q) { q.arm(B, -30, 50, -20, 60).wrist(B, 0, 0, 0).torso(0, 0, 0).head(0, 0, 0); },
                      [](Pose& q) { q.arm(R, -5, 40, -20, 50).arm(L, -10, 90, -20, 60).wrist(B, 0, 0, 60).torso(0, -20, 0).head(0, -30, 0); },
                      [](Pose& q) { q.arm(B, -30, 50, -20, 60).wrist(B, 0, 0, 0).torso(0, 0, 0).head(0, 0, 0); }},
                  0.12f);
       }},
      {"disco_point", 2, {0.9f, 0.4f, 0.9f, 0, 0.4f, 0}, kBig | kLow | kDouble,
       [](Phrase& p, const Params&) {
         // Point up and out to the left, then down across the body to the right hip.
         groove(p, Groove::Taps);
         arm_keys(p, {[](Pose& q) { q.arm(L, -40, 30, 0, 80).arm(R, -50, -10, -30, 100); },
                      [](Pose& q) { q.arm(L, 60, 20, -30, 8).wrist(L, -20, 0, 0).head(-15, 25, 0).torso(-4, 10, -6); },
                      [](Pose& q) { q.arm(L, -50, 70, 0, 5).wrist(L, 0, 0, 0).head(10, -20, 0).torso(8, -10, 6); },
                      [](Pose& q) { q.arm(L, 60, 20, -30, 8).wrist(L, -20, 0, 0).head(-15, 25, 0).torso(-4, 10, -6); },
                      [](Pose& q) { q.arm(L, -40, 30, 0, 80).wrist(L, 0, 0, 0).head(0, 0, 0).torso(0, 0, 0); }},
                  0.12f);
       }},
      {"point_forward", 2, {0.6f, 0.9f, 0.7f, 0, 0.3f, 0}, kBig | kLow | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Bounce);
         arm_keys(p, {[](Pose& q) { q.arm(B, -60, 20, 0, 90); },
                      [](Pose& q) { q.arm(L, 5, 70, -40, 5).torso(10, 20, 0).head(0, 15, 0); },
                      [](Pose& q) { q.arm(L, -60, 20, 0, 90).torso(0, 0, 0).head(0, 0, 0); },
                      [](Pose& q) { q.arm(R, 5, 70, -40, 5).torso(10, -20, 0).head(0, -15, 0); },
                      [](Pose& q) { q.arm(R, -60, 20, 0, 90).torso(0, 0, 0).head(0, 0, 0); }},
                  0.12f);
       }},
      {"point_side", 2, {0.7f, 0.7f, 0.7f, 0, 0.4f, 0}, kBig | kLow,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Taps);
         arm_keys(p, {[](Pose& q) { q.arm(B, -55, 30, 0, 90); },
                      [](Pose& q) { q.arm(L, 10, 5, -40, 5).arm(R, -20, 60, -20, 110).head(0, 40, 0); },
                      [](Pose& q) { q.arm(B, -55, 30, 0, 90).head(0, 0, 0); },
                      [](Pose& q) { q.arm(R, 10, 5, -40, 5).arm(L, -20, 60, -20, 110).head(0, -40, 0); },
                      [](Pose& q) { q.arm(B, -55, 30, 0, 90).head(0, 0, 0); }},
                  0.12f);
       }},
      {"vogue_frame", 4, {0.8f, 0.6f, 0.5f, 0, 0.2f, 0}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         // Hands frame the face in sharp right angles, one frame per beat.
         groove(p, Groove::Sway, 0.7f);
         arm_keys(p, {[](Pose& q) { q.arm(B, -10, 20, -90, 90).wrist(B, 0, 0, 0); },
                      [](Pose& q) { q.arm(L, 20, 40, -90, 120).arm(R, -10, 40, -90, 90).wrist(L, 40, 0, 0).wrist(R, -40, 0, 0).head(-5, 15, 0); },
                      [](Pose& q) { q.arm(L, 0, 20, -90, 90).arm(R, 60, 20, -90, 80).wrist(L, -40, 0, 0).wrist(R, 40, 0, 0).head(0, -15, 0); },
                      [](Pose& q) { q.arm(B, 10, 50, -90, 120).wrist(B, 40, 0, 60).head(-10, 0, 0); },
                      [](Pose& q) { q.arm(B, -10, 20, -90, 90).wrist(B, 0, 0, 0).head(0, 0, 0); }},
                  0.12f)
             .tension(0.4f);
       }},
      {"vogue_hands", 2, {0.7f, 0.6f, 0.4f, 0, 0.3f, 0}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Sway, 0.5f);
         arm_keys(p, {[](Pose& q) { q.arm(B, 10, 40, -80, 120).wrist(B, 30, 20, 30); },
                      [](Pose& q) { q.wrist(L, -40, -20, -40).wrist(R, 30, 30, 60).arm(L, 20, 50, -80, 115); },
                      [](Pose& q) { q.wrist(L, 30, 20, 50).wrist(R, -40, -20, -40).arm(L, 10, 40, -80, 120).arm(R, 20, 50, -80, 115); },
                      [](Pose& q) { q.wrist(B, -30, 0, 0).arm(R, 10, 40, -80, 120).head(-8, 10, 0); },
                      [](Pose& q) { q.wrist(B, 30, 20, 30).head(0, 0, 0); }},
                  0.12f);
       }},
      {"salsa_styling", 4, {0.1f, 0.1f, 0.1f, 0, 1, 0.2f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Taps, 0.7f);
         arm_keys(p, {[](Pose& q) { q.arm(B, -35, 30, -10, 95).wrist(B, 10, 0, 30); },
                      [](Pose& q) { q.arm(L, 40, 50, -40, 80).wrist(L, -30, 0, 50).head(-5, 10, 0); },
                      [](Pose& q) { q.arm(L, 75, 10, -60, 80).wrist(L, 20, 0, -30).head(-10, 15, 0).torso(-3, 0, -5); },
                      [](Pose& q) { q.arm(L, 30, -10, -40, 60).wrist(L, -20, 0, 40).head(0, 20, 0).torso(0, 0, 0); },
                      [](Pose& q) { q.arm(B, -35, 30, -10, 95).wrist(B, 10, 0, 30).head(0, 0, 0); }},
                  0.15f);
       }},
      {"hair_brush", 2, {0.5f, 0.5f, 0.5f, 0, 0.9f, 0.3f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Sway, 0.8f);
         arm_keys(p, {[](Pose& q) { q.arm(B, -40, 30, -10, 90); },
                      [](Pose& q) { q.arm(L, 45, 50, -60, 110).wrist(L, 30, 0, 20).head(5, -10, 0); },
                      [](Pose& q) { q.arm(L, 70, -10, -60, 100).wrist(L, -20, 0, 40).head(-10, 15, 10).torso(-5, 0, -6); },
                      [](Pose& q) { q.arm(L, 10, -20, -30, 40).wrist(L, 0, 0, 0).head(0, 10, 0).torso(0, 0, 0); },
                      [](Pose& q) { q.arm(B, -40, 30, -10, 90).head(0, 0, 0); }},
                  0.15f);
       }},
      {"flamenco_arms", 4, {0, 0, 0.1f, 0.2f, 0.8f, 0.6f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         // Arms curved overhead and to the side, hands turning (floreo) at every key.
         p.base().level(20);
         groove(p, Groove::Taps, 0.6f);
         arm_keys(p, {[](Pose& q) { q.arm(L, 70, 20, -30, 50).arm(R, -20, -20, -20, 60).wrist(L, 30, 0, 48).torso(-8, 0, 0); },
                      [](Pose& q) { q.wrist(L, -30, 20, -40).wrist(R, 30, 0, 36).head(-10, 20, 0); },
                      [](Pose& q) { q.arm(R, 70, 20, -30, 50).arm(L, -20, -20, -20, 60).wrist(R, 30, 0, 48).wrist(L, -30, 0, 0).head(-10, -20, 0); },
                      [](Pose& q) { q.wrist(R, -30, 20, -40).wrist(L, 30, 0, 36).head(-5, 0, 0); },
                      [](Pose& q) { q.arm(L, 70, 20, -30, 50).arm(R, -20, -20, -20, 60).wrist(L, 30, 0, 48).wrist(R, 0, 0, 0).head(0, 0, 0); }},
                  0.2f);
       }},
      {"raise_the_roof", 2, {0.9f, 0.8f, 0.8f, 0, 0.3f, 0}, kBig | kLow | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Bounce, 1.2f);
         arm_keys(p, {[](Pose& q) { q.arm(B, 0, 10, -90, 110).wrist(B, -36, 0, 0); },
                      [](Pose& q) { q.arm(B, 40, 10, -90, 60).wrist(B, -38, 0, 0).head(-10, 0, 0); },
                      [](Pose& q) { q.arm(B, 0, 10, -90, 110).head(0, 0, 0); },
                      [](Pose& q) { q.arm(B, 40, 10, -90, 60).head(-10, 0, 0); },
                      [](Pose& q) { q.arm(B, 0, 10, -90, 110).head(0, 0, 0); }},
                  0.12f);
       }},
      {"fist_pump", 2, {0.9f, 0.6f, 1, 0, 0.2f, 0}, kBig | kLow | kDouble,
       [](Phrase& p, const Params&) {
         p.accent();
         groove(p, Groove::Bounce, 1.2f);
         arm_keys(p, {[](Pose& q) { q.arm(L, 40, 20, -60, 110).arm(R, -60, 15, 0, 60); },
                      [](Pose& q) { q.arm(L, 85, 15, 0, 30).head(-15, 0, 0).torso(-6, 0, -5); },
                      [](Pose& q) { q.arm(L, 40, 20, -60, 110).head(0, 0, 0).torso(0, 0, 0); },
                      [](Pose& q) { q.arm(L, 85, 15, 0, 30).head(-15, 0, 0).torso(-6, 0, -5); },
                      [](Pose& q) { q.arm(L, 40, 20, -60, 110).head(0, 0, 0).torso(0, 0, 0); }},
                  0.12f);
       }},
      {"swim", 2, {0.5f, 0.3f, 0.7f, 0, 0.4f, 0.3f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         groove(p, Groove::UpBounce, 0.6f);
         arm_keys(p, {[](Pose& q) { q.arm(B, -20, 60, -30, 110).wrist(B, 20, 0, -20); },
                      [](Pose& q) { q.arm(B, 10, 85, -30, 10).wrist(B, 0, 0, -40).torso(10, 0, 0).head(-10, 0, 0); },
                      [](Pose& q) { q.arm(B, 5, 20, -30, 15).wrist(B, -20, 0, 20).torso(0, 0, 0).head(0, 0, 0); },
                      [](Pose& q) { q.arm(B, -20, 60, -30, 110).wrist(B, 20, 0, -20); }},
                  0.1f);
       }},
      {"lasso", 2, {0.5f, 0.7f, 0.8f, 0, 0.3f, 0}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Bounce, 0.8f);
         arm_keys(p, {[](Pose& q) { q.arm(L, 80, 30, -40, 40).wrist(L, 20, 0, 0).arm(R, -40, 30, 0, 90); },
                      [](Pose& q) { q.arm(L, 85, -20, -40, 40).wrist(L, -20, 0, 35); },
                      [](Pose& q) { q.arm(L, 80, -45, -40, 50).wrist(L, 20, 0, 50).head(-5, 10, 0); },
                      [](Pose& q) { q.arm(L, 75, 60, -40, 50).wrist(L, -20, 0, -20).head(-5, 0, 0); },
                      [](Pose& q) { q.arm(L, 80, 30, -40, 40).wrist(L, 20, 0, 0).head(0, 0, 0); }},
                  0.12f);
       }},
      {"chicken_wing", 2, {0.7f, 0.7f, 0.8f, 0, 0.3f, 0}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Bounce);
         arm_keys(p, {[](Pose& q) { q.arm(B, -55, -25, -30, 130).wrist(B, 40, 0, 0); },
                      [](Pose& q) { q.arm(B, -20, -20, -30, 130).collar(B, 12, 0).head(10, 0, 0); },
                      [](Pose& q) { q.arm(B, -55, -25, -30, 130).collar(B, 0, 0).head(0, 0, 0); },
                      [](Pose& q) { q.arm(B, -20, -20, -30, 130).collar(B, 12, 0).head(10, 0, 0); },
                      [](Pose& q) { q.arm(B, -55, -25, -30, 130).collar(B, 0, 0).head(0, 0, 0); }},
                  0.12f);
       }},
      {"rolling_arms", 2, {0.8f, 0.7f, 0.6f, 0, 0.3f, 0}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         // Forearms rolling round each other in front of the chest.
         groove(p, Groove::Bounce, 0.7f);
         arm_keys(p, {[](Pose& q) { q.arm(L, -10, 75, -20, 100).arm(R, -25, 75, -20, 90); },
                      [](Pose& q) { q.arm(L, -25, 80, -20, 90).arm(R, -20, 70, -20, 110); },
                      [](Pose& q) { q.arm(L, -25, 75, -20, 90).arm(R, -10, 75, -20, 100); },
                      [](Pose& q) { q.arm(L, -20, 70, -20, 110).arm(R, -25, 80, -20, 90); },
                      [](Pose& q) { q.arm(L, -10, 75, -20, 100).arm(R, -25, 75, -20, 90); }},
                  0.12f);
       }},
      {"cross_and_open", 2, {0.7f, 0.7f, 0.7f, 0.2f, 0.4f, 0.6f}, kBig | kHalf | kLow,
       [](Phrase& p, const Params&) {
         p.accent();
         groove(p, Groove::Sway, 0.6f);
         arm_keys(p, {[](Pose& q) { q.arm(B, -20, 75, -20, 100).torso(8, 0, 0).head(10, 0, 0); },
                      [](Pose& q) { q.arm(B, 25, -5, -20, 10).wrist(B, -30, 0, 40).torso(-8, 0, 0).head(-15, 0, 0); },
                      [](Pose& q) { q.arm(B, -20, 75, -20, 100).wrist(B, 0, 0, 0).torso(8, 0, 0).head(10, 0, 0); }},
                  0.25f);
       }},
      {"hitchhike", 2, {0.6f, 0.5f, 0.8f, 0, 0.2f, 0}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Taps);
         arm_keys(p, {[](Pose& q) { q.arm(L, -20, 50, -30, 100).arm(R, -50, 20, 0, 60); },
                      [](Pose& q) { q.arm(L, -5, -20, -60, 120).wrist(L, -20, 0, 55).head(0, 25, 0); },
                      [](Pose& q) { q.arm(L, -20, 50, -30, 100).wrist(L, 0, 0, 0).head(0, 0, 0); },
                      [](Pose& q) { q.arm(L, -5, -20, -60, 120).wrist(L, -20, 0, 55).head(0, 25, 0); },
                      [](Pose& q) { q.arm(L, -20, 50, -30, 100).wrist(L, 0, 0, 0).head(0, 0, 0); }},
                  0.12f);
       }},
      {"semaphore", 4, {0.7f, 0.4f, 0.8f, 0, 0.2f, 0.2f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Bounce, 0.6f);
         arm_keys(p, {[](Pose& q) { q.arm(B, -70, 10, -20, 5); }, [](Pose& q) { q.arm(L, 45, 0, -20, 5).arm(R, -45, 0, -20, 5); },
                      [](Pose& q) { q.arm(L, 0, 0, -20, 5).arm(R, 85, 0, -20, 5); }, [](Pose& q) { q.arm(L, -45, 0, -20, 5).arm(R, 45, 0, -20, 5); },
                      [](Pose& q) { q.arm(B, -70, 10, -20, 5); }},
                  0.12f)
             .tension(0.4f);
       }},
      {"push_forward", 2, {0.7f, 0.8f, 0.6f, 0, 0.3f, 0.3f}, kBig | kLow | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Bounce, 0.9f);
         arm_keys(p, {[](Pose& q) { q.arm(B, -40, 10, -40, 130).wrist(B, -40, 0, 0); },
                      [](Pose& q) { q.arm(B, -5, 80, -40, 15).wrist(B, -45, 0, 0).torso(8, 0, 0); },
                      [](Pose& q) { q.arm(B, -40, 10, -40, 130).wrist(B, -40, 0, 0).torso(0, 0, 0); }},
                  0.12f);
       }},
      {"pull_down", 2, {0.7f, 0.9f, 0.8f, 0, 0.2f, 0}, kBig | kLow | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Bounce, 1.2f);
         arm_keys(p, {[](Pose& q) { q.arm(L, 85, 20, 0, 10).arm(R, 60, 20, 0, 20).wrist(B, 30, 0, 0).head(-15, 0, 0); },
                      [](Pose& q) { q.arm(L, -20, 30, -60, 130).arm(R, -40, 20, -60, 120).torso(15, 0, 0).head(10, 0, 0); },
                      [](Pose& q) { q.arm(R, 85, 20, 0, 10).arm(L, 60, 20, 0, 20).torso(0, 0, 0).head(-15, 0, 0); },
                      [](Pose& q) { q.arm(R, -20, 30, -60, 130).arm(L, -40, 20, -60, 120).torso(15, 0, 0).head(10, 0, 0); },
                      [](Pose& q) { q.arm(L, 85, 20, 0, 10).arm(R, 60, 20, 0, 20).torso(0, 0, 0).head(-15, 0, 0); }},
                  0.12f);
       }},
      {"muscle_flex", 2, {0.5f, 0.7f, 0.8f, 0, 0.2f, 0}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         p.accent();
         groove(p, Groove::Bounce, 0.8f);
         arm_keys(p, {[](Pose& q) { q.arm(B, -30, 40, -40, 80).wrist(B, 0, 0, 0); },
                      [](Pose& q) { q.arm(B, 0, 0, -90, 125).wrist(B, 30, 0, 0).torso(-6, 0, 0).head(-10, 20, 0); },
                      [](Pose& q) { q.arm(B, -30, 40, -40, 80).wrist(B, 0, 0, 0).torso(0, 0, 0).head(0, 0, 0); },
                      [](Pose& q) { q.arm(B, -50, 60, -20, 110).collar(B, 10, 15).torso(15, 0, 0).head(5, 0, 0); },
                      [](Pose& q) { q.arm(B, -30, 40, -40, 80).collar(B, 0, 0).torso(0, 0, 0).head(0, 0, 0); }},
                  0.12f)
             .tension(0.3f);
       }},
      {"row_the_boat", 2, {0.4f, 0.6f, 0.6f, 0, 0.3f, 0.2f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Bounce, 0.8f);
         arm_keys(p, {[](Pose& q) { q.arm(B, -10, 80, -30, 20).torso(15, 0, 0); },
                      [](Pose& q) { q.arm(B, -50, 10, -30, 120).torso(-8, 0, 0); },
                      [](Pose& q) { q.arm(B, -10, 80, -30, 20).torso(15, 0, 0); }},
                  0.12f);
       }},
      {"salute", 2, {0.4f, 0.6f, 0.7f, 0, 0.2f, 0}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Taps, 0.7f);
         arm_keys(p, {[](Pose& q) { q.arm(L, -60, 15, 0, 40); },
                      [](Pose& q) { q.arm(L, 15, 35, -70, 135).wrist(L, -30, 0, 50).head(-5, 0, 0); },
                      [](Pose& q) { q.arm(L, 20, 60, -30, 30).wrist(L, 0, 0, 20).head(-8, 10, 0); },
                      [](Pose& q) { q.arm(L, -60, 15, 0, 40).wrist(L, 0, 0, 0).head(0, 0, 0); }},
                  0.12f);
       }},
      {"swirl_hands", 2, {0.5f, 0.4f, 0.3f, 0.2f, 0.7f, 0.6f}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Sway, 0.6f);
         arm_keys(p, {[](Pose& q) { q.arm(L, 0, 70, -30, 60).arm(R, -20, 70, -30, 70).wrist(L, 30, 30, 40).wrist(R, -30, -20, -40); },
                      [](Pose& q) { q.arm(L, -20, 70, -30, 70).arm(R, 0, 70, -30, 60).wrist(L, -30, -20, -40).wrist(R, 30, 30, 40).torso(0, 10, 0); },
                      [](Pose& q) { q.arm(L, 0, 70, -30, 60).arm(R, -20, 70, -30, 70).wrist(L, 30, 30, 40).wrist(R, -30, -20, -40).torso(0, 0, 0); }},
                  0.1f);
       }},
      {"jazz_hands", 2, {0.6f, 0.3f, 0.8f, 0, 0.3f, 0.2f}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         p.accent();
         groove(p, Groove::Taps, 0.7f);
         arm_keys(p, {[](Pose& q) { q.arm(B, 20, 40, -30, 20).wrist(B, -40, 0, 50).hand(B, -15); },
                      [](Pose& q) { q.wrist(B, -35, 0, -20).hand(B, -20); },
                      [](Pose& q) { q.wrist(B, -40, 0, 50).hand(B, -15); },
                      [](Pose& q) { q.wrist(B, -35, 0, -20).hand(B, -20); },
                      [](Pose& q) { q.wrist(B, -40, 0, 50).hand(B, -15); }},
                  0.12f);
       }},
      {"hand_wave", 2, {0.4f, 0.4f, 0.7f, 0, 0.3f, 0.4f}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Sway, 0.5f);
         // The forearm sways with the hand, from the elbow.
         arm_keys(p, {[](Pose& q) { q.arm(L, 40, 30, -70, 80).wrist(L, 0, 35, 50); },
                      [](Pose& q) { q.arm(L, 40, 25, -70, 100).wrist(L, 0, -35, 50).head(0, 10, 0); },
                      [](Pose& q) { q.arm(L, 40, 30, -70, 80).wrist(L, 0, 35, 50).head(0, 0, 0); },
                      [](Pose& q) { q.arm(L, 40, 25, -70, 100).wrist(L, 0, -35, 50).head(0, 10, 0); },
                      [](Pose& q) { q.arm(L, 40, 30, -70, 80).wrist(L, 0, 35, 50).head(0, 0, 0); }},
                  0.12f);
       }},
      {"pendulum_arms", 2, {0.6f, 0.5f, 0.6f, 0.2f, 0.4f, 0.5f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Bounce, 0.8f);
         arm_keys(p, {[](Pose& q) { q.arm(B, -20, 70, -20, 15).torso(5, 0, 0); },
                      [](Pose& q) { q.arm(B, -40, -40, -20, 15).torso(-3, 0, 0); },
                      [](Pose& q) { q.arm(B, -20, 70, -20, 15).torso(5, 0, 0); }},
                  0.2f);
       }},
      {"overhead_press", 2, {0.6f, 0.6f, 0.8f, 0, 0.2f, 0}, kBig | kLow | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Bounce, 1.1f);
         arm_keys(p, {[](Pose& q) { q.arm(B, 10, 20, -90, 110).wrist(B, -40, 0, 0); },
                      [](Pose& q) { q.arm(B, 85, 15, -60, 10).wrist(B, -38, 0, 0).head(-15, 0, 0); },
                      [](Pose& q) { q.arm(B, 10, 20, -90, 110).head(0, 0, 0); }},
                  0.12f);
       }},
      {"airplane", 2, {0.4f, 0.3f, 0.6f, 0.2f, 0.3f, 0.4f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Sway, 1);
         arm_keys(p, {[](Pose& q) { q.arm(L, 20, 0, -10, 5).arm(R, -20, 0, -10, 5).torso(0, 0, -12).head(0, 0, -10); },
                      [](Pose& q) { q.arm(L, -20, 0, -10, 5).arm(R, 20, 0, -10, 5).torso(0, 0, 12).head(0, 0, 10); },
                      [](Pose& q) { q.arm(L, 20, 0, -10, 5).arm(R, -20, 0, -10, 5).torso(0, 0, -12).head(0, 0, -10); }},
                  0.25f);
       }},
      {"cross_body_swing", 2, {0.7f, 0.7f, 0.6f, 0, 0.5f, 0.3f}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Sway, 0.8f);
         arm_keys(p, {[](Pose& q) { q.arm(L, -10, 10, -20, 20).arm(R, -30, 80, -20, 40).torso(0, 25, 0).head(0, 20, 0); },
                      [](Pose& q) { q.arm(R, -10, 10, -20, 20).arm(L, -30, 80, -20, 40).torso(0, -25, 0).head(0, -20, 0); },
                      [](Pose& q) { q.arm(L, -10, 10, -20, 20).arm(R, -30, 80, -20, 40).torso(0, 25, 0).head(0, 20, 0); }},
                  0.25f);
       }},
      {"throw", 2, {0.5f, 0.6f, 0.8f, 0, 0.3f, 0}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         p.accent();
         groove(p, Groove::Sway, 0.8f);
         arm_keys(p, {[](Pose& q) { q.arm(L, -60, 20, 0, 30).arm(R, -60, 20, 0, 30); },
                      [](Pose& q) { q.arm(L, 40, -40, -60, 90).arm(R, 0, 60, -20, 30).torso(-5, 25, 0).wrist(L, -30, 0, 0); },
                      [](Pose& q) { q.arm(L, 20, 80, -20, 5).arm(R, -40, -20, 0, 30).torso(10, -20, 0).wrist(L, 40, 0, 30).head(0, -10, 0); },
                      [](Pose& q) { q.arm(L, -60, 20, 0, 30).arm(R, -60, 20, 0, 30).torso(0, 0, 0).wrist(L, 0, 0, 0).head(0, 0, 0); }},
                  0.12f);
       }},
      {"conductor", 3, {0, 0, 0.1f, 1, 0.1f, 0.6f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         // Beating three: down, out, up, with the left hand shaping.
         groove(p, Groove::Sway, 0.4f);
         arm_keys(p, {[](Pose& q) { q.arm(L, 30, 60, -30, 40).wrist(L, -20, 0, 20).arm(R, -20, 50, -30, 60); },
                      [](Pose& q) { q.arm(L, -10, 70, -30, 40).wrist(L, 20, 0, 20); },
                      [](Pose& q) { q.arm(L, 10, 20, -30, 30).wrist(L, -10, 0, 40).head(0, 15, 0); },
                      [](Pose& q) { q.arm(L, 30, 60, -30, 40).wrist(L, -20, 0, 20).head(0, 0, 0); }},
                  0.12f);
       }},
      {"arm_frame_sway", 3, {0, 0, 0, 1, 0.2f, 0.5f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Sway, 0.6f);
         arm_keys(p, {[](Pose& q) { q.arm(L, 20, 45, -20, 70).arm(R, 0, 40, -10, 60).head(-5, 20, 0); },
                      [](Pose& q) { q.arm(L, 35, 40, -20, 60).torso(-4, 0, 8).head(-10, 30, 6); },
                      [](Pose& q) { q.arm(L, 25, 45, -20, 70).torso(-2, 0, -4).head(-5, 15, -4); },
                      [](Pose& q) { q.arm(L, 20, 45, -20, 70).torso(0, 0, 0).head(-5, 20, 0); }},
                  0.2f);
       }},
      {"open_heart", 4, {0.1f, 0.1f, 0.3f, 0.4f, 0.2f, 1}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         // Hands gathered to the chest, then opened wide as the chest lifts.
         groove(p, Groove::Sway, 0.4f);
         arm_keys(p, {[](Pose& q) { q.arm(B, -60, 20, -10, 30); },
                      [](Pose& q) { q.arm(B, -30, 70, -20, 110).wrist(B, 20, 0, 40).torso(10, 0, 0).head(10, 0, 0); },
                      [](Pose& q) { q.arm(B, 20, 20, -20, 15).wrist(B, -30, 0, 60).torso(-12, 0, 0).head(-20, 0, 0); },
                      [](Pose& q) { q.arm(B, 0, 5, -20, 10).wrist(B, -10, 0, 30).torso(-5, 0, 0).head(-5, 0, 0); },
                      [](Pose& q) { q.arm(B, -60, 20, -10, 30).wrist(B, 0, 0, 0).torso(0, 0, 0).head(0, 0, 0); }},
                  0.25f);
       }},
      {"arm_sweep_low", 2, {0.3f, 0.4f, 0.4f, 0.3f, 0.4f, 0.9f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         groove(p, Groove::Sway, 0.9f);
         arm_keys(p, {[](Pose& q) { q.arm(B, -30, 30, -40, 15).torso(5, 15, 0).head(0, 20, 0); },
                      [](Pose& q) { q.arm(B, -55, 60, -40, 15).torso(20, 0, 0).head(10, 0, 0).wrist(B, 20, 0, 30); },
                      [](Pose& q) { q.arm(B, -30, 30, -40, 15).torso(5, -15, 0).head(0, -20, 0).wrist(B, 0, 0, 0); },
                      [](Pose& q) { q.arm(B, 10, 10, -40, 15).torso(-6, 0, 0).head(-10, 0, 0); },
                      [](Pose& q) { q.arm(B, -30, 30, -40, 15).torso(5, 15, 0).head(0, 20, 0); }},
                  0.2f);
       }},
  };
}

}  // namespace dancenet::synth::authored
