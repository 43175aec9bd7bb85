// Authored isolations: one part of the body moves while the rest holds or grooves (chest
// pops and slides, shoulder rolls, head nods, turns and slides, hip circles and bumps, body
// rolls and waves, contractions) and the wrists and hands (flicks, rolls, hand turns).
#include "authored_phrase.hpp"

namespace dancenet::synth::authored {
namespace {

using Edit = std::function<void(Pose&)>;

// A layer cycling through `poses` at evenly spaced phases and back to the first at the end.
Layer& cycle(Phrase& p, const std::vector<Edit>& poses, float lag = 0) {
  Layer& l = p.layer(lag);
  const float dt = float(p.beats()) / poses.size();
  for (size_t k = 0; k < poses.size(); ++k) l.key(k * dt, poses[k]);
  return l.close();
}

// Arms held still for an isolation: relaxed in front (the default) or on a frame.
void arms_front(Pose& q) { q.arm(B, -45, 30, -10, 70); }
void arms_wide(Pose& q) { q.arm(B, -10, 10, -30, 60); }

}  // namespace

std::vector<BaseMove> isolation_moves() {
  return {
      {"chest_pop", 1, {0.8f, 0.9f, 0.4f, 0, 0.3f, 0}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         p.base().arm(B, -55, 20, -10, 90);
         cycle(p, {[](Pose& q) { q.torso(-16, 0, 0).head(8, 0, 0).arm(B, -60, 10, -10, 90); }, [](Pose& q) { q.torso(6, 0, 0).head(-2, 0, 0).arm(B, -55, 25, -10, 90); }}, 0.12f)
             .tension(0.3f);
         groove(p, Groove::Bounce, 0.4f);
       }},
      {"chest_slide", 2, {0.6f, 0.8f, 0.3f, 0, 0.5f, 0}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         p.base().arm(B, -20, 20, -30, 90);
         cycle(p, {[](Pose& q) { q.torso(0, 0, 14).head(0, 0, -12).hips(-4, 0, 0); }, [](Pose& q) { q.torso(0, 0, -14).head(0, 0, 12).hips(4, 0, 0); }}, 0.12f);
         groove(p, Groove::Bounce, 0.4f);
       }},
      {"chest_circle", 2, {0.5f, 0.7f, 0.3f, 0, 0.6f, 0.2f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         p.base().arm(B, -30, 25, -20, 80);
         cycle(p, {[](Pose& q) { q.torso(-12, 0, 0).head(6, 0, 0); }, [](Pose& q) { q.torso(0, 0, 12).head(0, 0, -8); },
                   [](Pose& q) { q.torso(12, 0, 0).head(-6, 0, 0); }, [](Pose& q) { q.torso(0, 0, -12).head(0, 0, 8); }}, 0.12f);
         groove(p, Groove::UpBounce, 0.3f);
       }},
      {"shoulder_roll", 2, {0.6f, 0.8f, 0.4f, 0, 0.6f, 0.3f}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         p.base().arm(B, -60, 15, 0, 40);
         cycle(p, {[](Pose& q) { q.collar(B, 0, 12).torso(6, 0, 0); }, [](Pose& q) { q.collar(B, 20, 5).torso(2, 0, 0); },
                   [](Pose& q) { q.collar(B, 12, -15).torso(-6, 0, 0).head(-5, 0, 0); }, [](Pose& q) { q.collar(B, -5, -5).torso(0, 0, 0).head(0, 0, 0); }}, 0.12f);
         groove(p, Groove::Sway, 0.4f);
       }},
      {"alternating_shoulder_roll", 2, {0.6f, 0.8f, 0.4f, 0, 0.6f, 0.2f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         p.base().arm(B, -60, 15, 0, 50);
         cycle(p, {[](Pose& q) { q.collar(L, 18, 8).collar(R, -4, -8).torso(0, -8, 6); },
                   [](Pose& q) { q.collar(L, 6, -14).collar(R, 8, 10).torso(0, 0, 0); },
                   [](Pose& q) { q.collar(R, 18, 8).collar(L, -4, -8).torso(0, 8, -6); },
                   [](Pose& q) { q.collar(R, 6, -14).collar(L, 8, 10).torso(0, 0, 0); }}, 0.12f);
         groove(p, Groove::Bounce, 0.4f);
       }},
      {"shoulder_shimmy", 1, {0.5f, 0.4f, 0.5f, 0, 1, 0}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         p.base().arm(B, -35, 30, -10, 95);
         cycle(p, {[](Pose& q) { q.collar(L, 4, 14).collar(R, 4, -10).torso(4, 12, 0); }, [](Pose& q) { q.collar(R, 4, 14).collar(L, 4, -10).torso(4, -12, 0); },
                   [](Pose& q) { q.collar(L, 4, 14).collar(R, 4, -10).torso(4, 12, 0); }, [](Pose& q) { q.collar(R, 4, 14).collar(L, 4, -10).torso(4, -12, 0); }}, 0.12f);
         groove(p, Groove::Bounce, 0.5f);
       }},
      {"shoulder_pop", 2, {0.7f, 1, 0.3f, 0, 0.3f, 0}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         p.base().level(25).arm(B, -70, 10, 0, 40);
         cycle(p, {[](Pose& q) { q.collar(L, 22, 5).torso(12, 6, 8).head(8, 0, 12); }, [](Pose& q) { q.collar(L, 0, 0).torso(10, 0, 0).head(5, 0, 0); },
                   [](Pose& q) { q.collar(R, 22, 5).torso(12, -6, -8).head(8, 0, -12); }, [](Pose& q) { q.collar(R, 0, 0).torso(10, 0, 0).head(5, 0, 0); }}, 0.12f)
             .tension(0.3f);
         groove(p, Groove::Bounce, 0.6f);
       }},
      {"shoulder_shrug", 1, {0.5f, 0.7f, 0.5f, 0, 0.3f, 0.2f}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         p.base().arm(B, -50, 20, -30, 80).wrist(B, -30, 0, 60);
         cycle(p, {[](Pose& q) { q.collar(B, 0, 0).head(0, 0, 0); }, [](Pose& q) { q.collar(B, 22, 0).head(-5, 0, 8).arm(B, -40, 20, -30, 80); }}, 0.12f);
         groove(p, Groove::UpBounce, 0.4f);
       }},
      {"head_nod", 1, {1, 1, 0.9f, 0, 0.3f, 0.1f}, kBig | kHalf | kLow,
       [](Phrase& p, const Params&) {
         p.base().arm(B, -55, 25, 0, 80);
         cycle(p, {[](Pose& q) { q.head(25, 0, 0).torso(6, 0, 0); }, [](Pose& q) { q.head(-8, 0, 0).torso(0, 0, 0); }}, 0.12f);
         groove(p, Groove::Bounce, 0.6f);
       }},
      {"head_bang", 1, {0.3f, 0.3f, 1, 0, 0, 0}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         p.base().level(25).arm(B, -60, 20, 0, 35);
         cycle(p, {[](Pose& q) { q.head(40, 0, 0).torso(22, 0, 0); }, [](Pose& q) { q.head(-15, 0, 0).torso(5, 0, 0); }}, 0.12f);
         groove(p, Groove::Bounce, 0.8f);
       }},
      {"head_turns", 2, {0.5f, 0.7f, 0.5f, 0.2f, 0.4f, 0.3f}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         p.base().arm(B, -45, 30, -10, 70);
         cycle(p, {[](Pose& q) { q.head(0, 0, 0); }, [](Pose& q) { q.head(-3, 55, 0); }, [](Pose& q) { q.head(0, 0, 0); }, [](Pose& q) { q.head(-3, -55, 0); }}, 0.12f)
             .tension(0.4f);
         groove(p, Groove::Sway, 0.4f);
       }},
      {"head_tilt", 2, {0.4f, 0.5f, 0.4f, 0.3f, 0.3f, 0.6f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         cycle(p, {[](Pose& q) { q.head(0, 10, 30); }, [](Pose& q) { q.head(0, -10, -30); }}, 0.12f);
         groove(p, Groove::Sway, 0.5f);
         p.layer(0.2f).key(0, arms_front).key(1, [](Pose& q) { q.arm(L, -40, 30, -10, 60).arm(R, -50, 30, -10, 80); }).close();
       }},
      {"head_slide", 2, {0.6f, 0.6f, 0.3f, 0, 0.3f, 0}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         // The neck leans one way, the head tilts back: the head seems to slide sideways.
         p.base().arm(B, 10, 30, -90, 120).wrist(B, 40, 0, 0);
         cycle(p, {[](Pose& q) { q.head(0, 0, 0).torso(0, 0, 0); }, [](Pose& q) { q.head(0, 0, -18).neck(0, 0, 22).torso(0, 0, -4); },
                   [](Pose& q) { q.head(0, 0, 0).torso(0, 0, 0); }, [](Pose& q) { q.head(0, 0, 18).neck(0, 0, -22).torso(0, 0, 4); }}, 0.12f);
         groove(p, Groove::Bounce, 0.4f);
       }},
      {"head_circle", 4, {0.3f, 0.5f, 0.5f, 0.2f, 0.3f, 0.6f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         p.base().arm(B, -50, 20, -10, 50);
         cycle(p, {[](Pose& q) { q.head(30, 0, 0); }, [](Pose& q) { q.head(0, 10, 30); }, [](Pose& q) { q.head(-25, 0, 0); }, [](Pose& q) { q.head(0, -10, -30); }}, 0.12f);
         groove(p, Groove::Sway, 0.5f);
       }},
      {"neck_bob", 1, {0.6f, 0.9f, 0.4f, 0, 0.2f, 0}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         p.base().level(22).arm(B, -60, 20, 0, 90);
         cycle(p, {[](Pose& q) { q.head(-20, 0, 0).torso(14, 0, 0); }, [](Pose& q) { q.head(15, 0, 0).torso(4, 0, 0); }}, 0.12f);
         groove(p, Groove::Bounce, 0.6f);
       }},
      {"hip_circle", 2, {0.4f, 0.6f, 0.3f, 0, 1, 0.4f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         p.base().level(22).arm(B, -30, 20, -20, 90);
         cycle(p, {[](Pose& q) { q.hips(10, 0, 0).root(0.04f, 0); }, [](Pose& q) { q.hips(0, 0, 12).root(0, -0.03f); },
                   [](Pose& q) { q.hips(-10, 0, 0).root(-0.04f, 0); }, [](Pose& q) { q.hips(0, 0, -10).root(0, 0.03f); }}, 0.12f);
       }},
      {"figure_eight_hips", 4, {0.2f, 0.4f, 0.2f, 0, 1, 0.3f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         p.base().level(22).arm(L, 30, 20, -40, 80).arm(R, -30, 20, -20, 90).wrist(L, -20, 0, 60);
         cycle(p, {[](Pose& q) { q.hips(10, 15, 0).root(0.04f, 0); }, [](Pose& q) { q.hips(0, 0, 8); }, [](Pose& q) { q.hips(-10, -15, 0).root(-0.04f, 0); },
                   [](Pose& q) { q.hips(0, 0, -6).root(0, 0); }}, 0.12f);
       }},
      {"hip_sway", 2, {0.3f, 0.5f, 0.3f, 0.2f, 1, 0.5f}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         p.base().arm(B, -35, 30, -10, 95).wrist(B, 10, 0, 30);
         groove(p, Groove::Sway, 1.4f);
         p.layer(0.2f).key(0).key(1, [](Pose& q) { q.torso(0, 0, 6).head(0, 10, 6); }).close();
       }},
      {"hip_bump", 2, {0.6f, 0.6f, 0.5f, 0, 0.7f, 0}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         p.base().level(20).arm(B, -40, 30, -20, 90);
         cycle(p, {[](Pose& q) { q.hips(14, 0, 0).root(0.06f, 0).torso(0, 0, 6); }, [](Pose& q) { q.hips(0, 0, 0).root(0, 0).torso(0, 0, 0); },
                   [](Pose& q) { q.hips(-14, 0, 0).root(-0.06f, 0).torso(0, 0, -6); }, [](Pose& q) { q.hips(0, 0, 0).root(0, 0).torso(0, 0, 0); }}, 0.12f)
             .tension(0.3f);
       }},
      {"hip_twist", 2, {0.5f, 0.6f, 0.5f, 0, 0.9f, 0}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         p.base().level(22).arm(B, -35, 30, -10, 95);
         cycle(p, {[](Pose& q) { q.hips(0, 22, 0).torso(0, -15, 0); }, [](Pose& q) { q.hips(0, -22, 0).torso(0, 15, 0); }}, 0.12f);
         groove(p, Groove::Bounce, 0.5f);
       }},
      {"pelvic_tilt", 2, {0.6f, 0.8f, 0.3f, 0, 0.6f, 0}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         p.base().level(28).arm(B, -40, 30, -20, 100);
         cycle(p, {[](Pose& q) { q.hips(0, 0, 14).torso(-8, 0, 0); }, [](Pose& q) { q.hips(0, 0, -12).torso(10, 0, 0); }}, 0.12f);
         groove(p, Groove::Bounce, 0.4f);
       }},
      {"body_roll", 2, {0.6f, 0.8f, 0.4f, 0, 0.7f, 0.6f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         // A wave down the body: head, chest, belly, hips, knees.
         p.base().arm(B, -40, 30, -20, 70);
         cycle(p, {[](Pose& q) { q.head(20, 0, 0).torso(-8, 0, 0); }, [](Pose& q) { q.head(0, 0, 0).torso(18, 0, 0).hips(0, 0, -8); },
                   [](Pose& q) { q.torso(10, 0, 0).hips(0, 0, 14).level(30); }, [](Pose& q) { q.torso(-6, 0, 0).hips(0, 0, 0).level(40); }}, 0.12f);
       }},
      {"body_roll_up", 2, {0.5f, 0.7f, 0.3f, 0, 0.7f, 0.6f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         p.base().arm(B, -40, 30, -20, 70);
         cycle(p, {[](Pose& q) { q.level(40).torso(-6, 0, 0); }, [](Pose& q) { q.level(30).hips(0, 0, 14).torso(10, 0, 0); },
                   [](Pose& q) { q.level(18).hips(0, 0, -8).torso(18, 0, 0); }, [](Pose& q) { q.hips(0, 0, 0).torso(-8, 0, 0).head(20, 0, 0); }}, 0.12f);
       }},
      {"side_body_wave", 2, {0.5f, 0.8f, 0.3f, 0, 0.6f, 0.4f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         p.base().arm(B, 0, 10, -20, 20);
         cycle(p, {[](Pose& q) { q.head(0, 0, 20).torso(0, 0, -6); }, [](Pose& q) { q.head(0, 0, 0).torso(0, 0, 16).collar(L, 15, 0); },
                   [](Pose& q) { q.torso(0, 0, -6).hips(12, 0, 0).collar(L, 0, 0).root(0.05f, 0); }, [](Pose& q) { q.hips(0, 0, 0).root(0, 0).torso(0, 0, 0); }}, 0.12f);
       }},
      {"torso_twist", 2, {0.5f, 0.6f, 0.6f, 0, 0.6f, 0.3f}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         p.base().arm(B, -20, 40, -20, 100);
         cycle(p, {[](Pose& q) { q.torso(0, 40, 0).head(0, 15, 0); }, [](Pose& q) { q.torso(0, -40, 0).head(0, -15, 0); }}, 0.12f);
         groove(p, Groove::Bounce, 0.5f);
       }},
      {"side_bend", 2, {0.3f, 0.3f, 0.4f, 0.3f, 0.3f, 0.8f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         cycle(p, {[](Pose& q) { q.torso(0, 0, 25).arm(R, 80, 20, -20, 20).arm(L, -60, 10, 0, 20).head(0, 0, 10); },
                   [](Pose& q) { q.torso(0, 0, -25).arm(L, 80, 20, -20, 20).arm(R, -60, 10, 0, 20).head(0, 0, -10); }},
               0.25f);
         groove(p, Groove::Sway, 0.6f);
       }},
      {"contraction", 2, {0, 0.2f, 0.2f, 0.2f, 0.1f, 1}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         // Graham contraction and release: the spine curls in from the pelvis, then arches open.
         p.layer()
             .key(0, [](Pose& q) { q.arm(B, -30, 40, -20, 40); })
             .key(0.75f, [](Pose& q) { q.torso(40, 0, 0).head(30, 0, 0).hips(0, 0, -15).level(35).arm(B, -20, 70, -20, 90).wrist(B, 30, 0, 0); })
             .key(1.5f, [](Pose& q) { q.torso(-15, 0, 0).head(-25, 0, 0).hips(0, 0, 8).level(15).arm(B, 20, 10, -20, 15).wrist(B, -30, 0, 40); })
             .key(2, [](Pose& q) { q.torso(0, 0, 0).head(0, 0, 0).hips(0, 0, 0).arm(B, -30, 40, -20, 40).wrist(B, 0, 0, 0); });
       }},
      {"wrist_flicks", 1, {0.6f, 0.7f, 0.5f, 0, 0.5f, 0.2f}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         p.base().arm(B, -30, 40, -30, 90);
         cycle(p, {[](Pose& q) { q.wrist(B, 40, 0, 20).hand(B, 10); }, [](Pose& q) { q.wrist(B, -40, 0, -10).hand(B, -15); }}, 0.12f).tension(0.3f);
         groove(p, Groove::Bounce, 0.5f);
       }},
      {"wrist_rolls", 2, {0.5f, 0.5f, 0.3f, 0.1f, 0.8f, 0.5f}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         p.base().arm(B, -10, 50, -30, 80);
         cycle(p, {[](Pose& q) { q.wrist(B, 35, 0, 0); }, [](Pose& q) { q.wrist(B, 0, 40, 40); }, [](Pose& q) { q.wrist(B, -35, 0, 0); },
                   [](Pose& q) { q.wrist(B, 0, -40, -40); }}, 0.12f);
         groove(p, Groove::Sway, 0.5f);
       }},
      {"hand_turns", 2, {0.5f, 0.6f, 0.4f, 0.2f, 0.7f, 0.4f}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         // Palms up, palms down, one hand after the other.
         p.base().arm(B, -30, 50, -10, 80);
         cycle(p, {[](Pose& q) { q.wrist(L, 0, 0, 60).wrist(R, 0, 0, -50); }, [](Pose& q) { q.wrist(L, 0, 0, -50).wrist(R, 0, 0, 60); }}, 0.05f);
         groove(p, Groove::Taps, 0.6f);
       }},
      {"finger_snaps", 2, {0.4f, 0.5f, 0.7f, 0.3f, 0.3f, 0.4f}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         p.base().arm(B, -20, 30, -60, 120);
         cycle(p, {[](Pose& q) { q.wrist(B, 20, 0, 20).hand(B, 15).head(5, 0, 0); }, [](Pose& q) { q.wrist(B, -25, 0, 40).hand(B, -10).head(-3, 0, 0); }}, 0.12f)
             .tension(0.3f);
         groove(p, Groove::Taps, 0.7f);
       }},
      {"knee_bounce", 1, {1, 0.9f, 0.8f, 0.1f, 0.6f, 0.3f}, kBig | kHalf | kLow,
       [](Phrase& p, const Params&) {
         p.base().arm(B, -50, 30, 0, 80);
         groove(p, Groove::Bounce, 1.4f);
         every_beat(p, 0, [](Pose& q) { q.torso(6, 0, 0).head(10, 0, 0).arm(B, -55, 25, 0, 85); }, 0.1f);
       }},
      {"knee_pops", 2, {0.7f, 0.8f, 0.4f, 0, 0.4f, 0}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         // One heel lifts and its knee pops forward, then the other.
         p.base().arm(B, -45, 30, -10, 80);
         footwork(p, {{0, 0.5f, L, 0.02f, 0.02f, false, 0.03f, 25}, {0.5f, 1, L, 0.02f, 0, false, 0.01f},
                      {1, 1.5f, R, -0.02f, 0.02f, false, 0.03f, 25}, {1.5f, 2, R, -0.02f, 0, false, 0.01f}},
                  6);
         cycle(p, {[](Pose& q) { q.torso(4, -8, 0); }, [](Pose& q) { q.torso(4, 8, 0); }}, 0.1f);
       }},
      {"heel_bounce", 1, {0.7f, 0.5f, 0.7f, 0.3f, 0.4f, 0.3f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         p.base().arm(B, -60, 20, -10, 40);
         cycle(p, {[](Pose& q) { q.lift(B, 0, 20).level(6); }, [](Pose& q) { q.lift(B, 0, 0).level(18); }});
         every_beat(p, 0, [](Pose& q) { q.head(-6, 0, 0).collar(B, 6, 0).arm(B, -55, 25, -10, 50); }, 0.25f);
       }},
      {"tutting", 4, {0.6f, 0.8f, 0.3f, 0, 0.1f, 0}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         // Arms and hands in right angles, changing on each beat.
         groove(p, Groove::Sway, 0.4f);
         p.layer(0.15f)
             .tension(0.2f)
             .key(0, [](Pose& q) { q.arm(B, 0, 30, -80, 90).wrist(B, 0, 0, 0); })
             .key(1, [](Pose& q) { q.arm(L, 0, 60, 0, 90).arm(R, 0, 30, -80, 90).wrist(L, 40, 0, 0); })
             .key(2, [](Pose& q) { q.arm(R, 0, 60, 0, 90).arm(L, 20, 20, -80, 90).wrist(R, -40, 0, 0).wrist(L, 0, 0, 60); })
             .key(3, [](Pose& q) { q.arm(B, 10, 45, -45, 90).wrist(B, 40, 0, 0).head(0, 10, 0); })
             .key(4, [](Pose& q) { q.arm(B, 0, 30, -80, 90).wrist(B, 0, 0, 0).head(0, 0, 0); });
       }},
      {"popping_hits", 2, {0.7f, 1, 0.4f, 0, 0.1f, 0}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         p.accent();
         cycle(p, {[](Pose& q) { q.arm(B, -40, 40, -20, 90).torso(-8, 0, 0).collar(B, 8, 0).wrist(B, -30, 0, 0); },
                   [](Pose& q) { q.arm(B, -45, 35, -20, 85).torso(2, 0, 0).collar(B, 0, 0).wrist(B, 10, 0, 0); },
                   [](Pose& q) { q.arm(L, -10, 20, -60, 110).arm(R, -50, 30, -20, 80).torso(-6, 10, 0).collar(L, 10, 0).head(0, 20, 0).wrist(L, -30, 0, 0); },
                   [](Pose& q) { q.arm(B, -45, 35, -20, 85).torso(2, 0, 0).collar(B, 0, 0).head(0, 0, 0).wrist(B, 10, 0, 0); }}, 0.12f)
             .tension(0.5f);
         groove(p, Groove::Bounce, 0.7f);
       }},
      {"lean_back_forward", 2, {0.5f, 0.7f, 0.5f, 0, 0.3f, 0.5f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         cycle(p, {[](Pose& q) { q.torso(-12, 0, 0).head(-10, 0, 0).hips(0, 0, -8).arm(B, -45, -30, 0, 45); },
                   [](Pose& q) { q.torso(22, 0, 0).head(15, 0, 0).hips(0, 0, 6).arm(B, -50, 40, 0, 80); }},
               0);
         groove(p, Groove::UpBounce, 0.4f);
       }},
      {"belly_roll", 2, {0.2f, 0.3f, 0.2f, 0, 1, 0.3f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         p.base().level(22);
         arms_wide(p.base());
         cycle(p, {[](Pose& q) { q.torso(-10, 0, 0).hips(0, 0, -6); }, [](Pose& q) { q.torso(0, 0, 0).hips(0, 0, 12); },
                   [](Pose& q) { q.torso(12, 0, 0).hips(0, 0, 4); }, [](Pose& q) { q.torso(4, 0, 0).hips(0, 0, -10); }}, 0.12f);
       }},
      {"breath", 4, {0, 0, 0.2f, 0.5f, 0.1f, 1}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         // A slow breath: the chest lifts, the arms float up from the sides and settle.
         cycle(p, {[](Pose& q) { q.torso(5, 0, 0).head(5, 0, 0).arm(B, -65, 15, -10, 25).wrist(B, 10, 0, 0).collar(B, 0, 0); },
                   [](Pose& q) { q.torso(-10, 0, 0).head(-15, 0, 0).arm(B, -20, 20, -20, 15).wrist(B, -25, 0, 40).collar(B, 10, 0); }},
               0.2f);
         groove(p, Groove::Sway, 0.3f);
       }},
      {"shoulder_isolation", 2, {0.5f, 0.7f, 0.3f, 0, 0.3f, 0}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         // Both shoulders forward and back, the arms hanging loose.
         p.base().arm(B, -70, 10, 0, 20);
         cycle(p, {[](Pose& q) { q.collar(B, 4, 18).torso(8, 0, 0); }, [](Pose& q) { q.collar(B, 4, -15).torso(-6, 0, 0); }}, 0.12f).tension(0.2f);
         groove(p, Groove::Bounce, 0.5f);
       }},
      {"rib_circle", 4, {0.5f, 0.6f, 0.3f, 0, 0.5f, 0.2f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         p.base().arm(B, 10, 20, -80, 110).wrist(B, 30, 0, 0);
         cycle(p, {[](Pose& q) { q.torso(0, 0, 12).head(0, 0, -10); }, [](Pose& q) { q.torso(-10, 0, 0).head(8, 0, 0); },
                   [](Pose& q) { q.torso(0, 0, -12).head(0, 0, 10); }, [](Pose& q) { q.torso(10, 0, 0).head(-8, 0, 0); }}, 0.12f);
         groove(p, Groove::Sway, 0.3f);
       }},
  };
}

}  // namespace dancenet::synth::authored
