// Authored steps: footwork that shifts the weight from foot to foot more or less in place
// (step-touch, grapevine, boxes, rocks, cha-cha, salsa and waltz basics, kicks and taps),
// each with its arms. Feet are placed in foot() coordinates (metres from their rest place,
// x to the body's left); the body arrives over each weighted step, and the mirror image
// (made by the choreographer) dances the other side.
#include "authored_phrase.hpp"

namespace dancenet::synth::authored {
namespace {

// The base's direction, or the variant's.
float dir_of(const Params& a, float natural) { return a.dir < 0 ? natural : a.dir; }

// A foot position `dist` metres from the feet's rest places in direction `dir` (degrees).
Eigen::Vector2f toward(float dir, float dist, float side = 0) { return turned(dir, side, dist); }

// Arm carriages of the styles.
void salsa_arms(Pose& q) { q.arm(B, -35, 30, -10, 95).wrist(B, 10, 0, 30); }
void frame_arms(Pose& q) { q.arm(L, 20, 45, -20, 70).arm(R, 0, 40, -10, 60).head(-5, 20, 0); }
void guard_arms(Pose& q) { q.arm(B, -45, 35, 0, 80); }

// Arms swaying with the hips, a soft sideways swing toward the supporting side at every beat.
void arm_sway(Phrase& p, float amount, float lag = 0.2f) {
  Layer& arms = p.layer(lag);
  for (int b = 0; b <= p.beats(); ++b) {
    const float s = b % 2 ? -amount : amount;
    arms.key(float(b), [&](Pose& q) { q.arm(L, -60 + s, 25, -10, 40 + s).arm(R, -60 - s, 25, -10, 40 - s).torso(0, 0, 0.2f * s); });
  }
}

// A rock onto the left foot at `out` (passing `via` metres ahead of the straight line), the
// right foot replacing, the left coming home; between phases t0 and t1.
void rock(Phrase& p, const Eigen::Vector2f& out, float t0, float t1, float via = 0, float sway = 6) {
  const float half = (t1 - t0) / 2;
  footwork(p, {{t0, t0 + half, L, out.x(), out.y(), true, 0.06f, 0, via},
               {t0 + half, t0 + 1.5f * half, R, -0.02f, 0, true, 0.03f},
               {t0 + 1.5f * half, t1, L, 0.02f, 0, true, 0.06f, 0, via}},
           sway);
}

}  // namespace

std::vector<BaseMove> step_moves() {
  return {
      {"step_touch", 2, {1, 0.8f, 0.8f, 0, 0.5f, 0.4f}, kLow | kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.24f, 0}, {1, 2, R, 0.22f, 0, false, 0.04f, 10}});
         p.layer(0.12f).key(0).key(1, [](Pose& q) { q.arm(B, -45, 45, 0, 85).torso(6, 0, 4).head(8, 10, 0); }).close();
       }},
      {"side_step_close", 2, {0.9f, 0.7f, 0.9f, 0.3f, 0.6f, 0.6f}, kLow | kBig | kHalf,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.26f, 0}, {1, 2, R, 0.24f, 0}});
         arm_swing(p, L, 25, 40);
       }},
      {"double_side_step", 4, {0.9f, 0.6f, 0.8f, 0, 0.5f, 0.3f}, kLow | kBig,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.24f, 0}, {1, 2, R, 0.22f, 0}, {2, 3, L, 0.46f, 0}, {3, 4, R, 0.44f, 0, false, 0.04f, 15}});
         p.layer(0.15f)
             .key(0)
             .key(1, [](Pose& q) { q.arm(B, -20, 60, 0, 90).wrist(B, 20, 0, 40); })
             .key(2, [](Pose& q) { q.arm(B, -70, 10, 0, 20).wrist(B, 0, 0, 0); })
             .key(3, [](Pose& q) { q.arm(B, -20, 60, 0, 90).wrist(B, 20, 0, 40); })
             .close();
       }},
      {"rock_step", 2, {0.6f, 0.5f, 0.8f, 0.2f, 0.9f, 0.4f}, kLow | kBig | kDouble,
       [](Phrase& p, const Params& a) {
         rock(p, Eigen::Vector2f(0.02f, 0) + toward(dir_of(a, 0), 0.26f), 0, 2);
         p.layer(0.1f).key(0).key(1, [](Pose& q) { q.torso(8, -10, 0).arm(L, -60, -20, 0, 70).arm(R, -55, 35, 0, 80); }).close();
       },
       {90, 180}},
      {"grapevine", 4, {0.9f, 0.6f, 0.9f, 0, 0.5f, 0.3f}, kLow | kBig | kHalf,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.26f, 0}, {1, 2, R, 0.26f, -0.02f, true, 0.05f, 0, -0.14f},
                      {2, 3, L, 0.52f, 0}, {3, 4, R, 0.48f, 0, false, 0.04f, 15}});
         arm_swing(p, L, 30, 60);
       }},
      {"jazz_box", 4, {0.8f, 0.6f, 0.9f, 0.2f, 0.5f, 0.5f}, kLow | kBig | kHalf,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, R, 0.14f, 0.16f, true, 0.07f, 0, 0.05f},
                      {1, 2, L, 0.0f, -0.12f},
                      {2, 3, R, -0.12f, -0.06f},
                      {3, 4, L, 0.02f, 0.02f}});
         p.layer(0.15f)
             .key(0)
             .key(1, [](Pose& q) { q.torso(5, 15, 0).arm(L, -40, 50, 0, 80).arm(R, -65, -10, 0, 30).head(0, 15, 0); })
             .key(2, [](Pose& q) { q.torso(-3, 0, 0).arm(B, -50, 20, -20, 60); })
             .key(3, [](Pose& q) { q.torso(5, -15, 0).arm(R, -40, 50, 0, 80).arm(L, -65, -10, 0, 30).head(0, -15, 0); })
             .close();
       }},
      {"box_step", 4, {0.5f, 0.4f, 0.6f, 0.6f, 0.7f, 0.6f}, kLow | kBig | kHalf,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.02f, 0.24f}, {1, 2, R, -0.2f, 0.24f}, {2, 3, L, -0.18f, 0.24f},
                      {3, 4, R, -0.2f, 0.0f}});
         p.layer(0.2f)
             .key(0, salsa_arms)
             .key(1, [](Pose& q) { q.torso(0, -8, 0).head(0, -10, 0); })
             .key(2, [](Pose& q) { q.torso(-3, 8, 4).head(-5, 10, 0); })
             .key(3, [](Pose& q) { q.torso(2, 0, 0).head(0, 0, 0); })
             .key(4, salsa_arms);
       }},
      {"waltz_box", 6, {0, 0, 0, 1, 0.2f, 0.7f}, kBig | kLow,
       [](Phrase& p, const Params&) {
         p.base().level(12);
         auto rise = [](Pose& q) { q.level(4).lift(B, 0, 18); };
         auto fall = [](Pose& q) { q.level(22).lift(B, 0, 0); };
         footwork(p, {{0, 1, L, 0.02f, 0.28f, true, 0.04f, 0, 0, 0, fall},
                      {1, 2, R, -0.22f, 0.28f, true, 0.04f, 0, 0, 0, rise},
                      {2, 3, L, -0.2f, 0.28f, true, 0.03f, 0, 0, 0, rise},
                      {3, 4, R, -0.22f, 0.0f, true, 0.04f, 0, 0, 0, fall},
                      {4, 5, L, 0.0f, 0.0f, true, 0.04f, 0, 0, 0, rise},
                      {5, 6, R, -0.02f, 0.0f, true, 0.03f, 0, 0, 0, fall}},
                  3);
         p.layer(0.25f).key(0, frame_arms).key(1.5f, [](Pose& q) { q.torso(-4, 0, 6).head(-8, 25, 5); }).key(3, [](Pose& q) { q.torso(-2, 0, -5).head(-5, 15, -4); }).key(4.5f, [](Pose& q) { q.torso(-4, 0, 6).head(-8, 25, 5); }).key(6, frame_arms);
       }},
      {"waltz_balance", 3, {0, 0, 0, 1, 0.2f, 0.8f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.26f, 0, true, 0.04f, 0, 0, 0, [](Pose& q) { q.level(24); }},
                      {1, 2, R, 0.2f, -0.08f, false, 0.03f, 25, 0, 0, [](Pose& q) { q.level(6).lift(L, 0, 12); }},
                      {2, 3, L, 0.26f, 0, true, 0.02f, 0, 0, 0, [](Pose& q) { q.level(15); }}});
         p.layer(0.2f)
             .key(0, frame_arms)
             .key(1, [](Pose& q) { q.torso(-2, 10, 8).head(-10, 30, 8); })
             .key(2, [](Pose& q) { q.torso(-6, 5, 4).head(-12, 20, 4).arm(L, 30, 35, -20, 60); })
             .key(3, frame_arms);
       }},
      {"waltz_hesitation", 3, {0, 0, 0, 1, 0, 0.8f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.02f, 0.3f, true, 0.03f, 0, 0, 0, [](Pose& q) { q.level(25); }},
                      {1, 3, R, -0.04f, 0.24f, false, 0.02f, 20, 0, 0, [](Pose& q) { q.level(8); }}});
         p.layer(0.3f).key(0, frame_arms).key(1, [](Pose& q) { q.torso(-6, -6, 6).head(-12, 35, 6); }).key(3, frame_arms);
       }},
      {"chasse_in_place", 2, {0.6f, 0.3f, 0.6f, 0.5f, 0.8f, 0.4f}, kLow | kBig | kDouble,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.2f, 0}, {1, 1.5f, R, 0.16f, 0, true, 0.04f}, {1.5f, 2, L, 0.36f, 0, true, 0.05f}}, 6);
         p.layer(0.15f).key(0, salsa_arms).key(1, [](Pose& q) { q.arm(L, -10, 30, -20, 70).wrist(L, -20, 0, 60).head(0, 15, 0); }).key(2, salsa_arms);
       }},
      {"cha_cha_basic", 4, {0.2f, 0.2f, 0.3f, 0, 1, 0.2f}, kBig | kHalf | kLow,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.02f, 0.22f}, {1, 2, R, -0.02f, 0}, {2, 2.5f, L, 0.14f, 0, true, 0.04f},
                      {2.5f, 3, R, 0.1f, 0, true, 0.04f}, {3, 4, L, 0.24f, 0}},
                  9);
         p.layer(0.2f)
             .key(0, salsa_arms)
             .key(1, [](Pose& q) { q.arm(R, -20, 20, -30, 60).torso(0, 10, 0); })
             .key(2, [](Pose& q) { q.arm(R, -35, 30, -10, 95).torso(0, 0, 0); })
             .key(3, [](Pose& q) { q.arm(L, -15, 10, -30, 50).wrist(L, -25, 0, 50); })
             .key(4, salsa_arms);
       }},
      {"mambo_basic", 4, {0, 0, 0, 0, 1, 0}, kBig | kHalf | kLow,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.02f, 0.22f}, {1, 2, R, -0.02f, 0}, {2, 3, L, 0.02f, 0}}, 10);
         p.layer(0.25f)
             .key(0, salsa_arms)
             .key(1, [](Pose& q) { q.torso(-2, -12, 0).hips(0, 12, 0).head(0, 8, 0); })
             .key(2, [](Pose& q) { q.torso(0, 6, 0).hips(0, -6, 0); })
             .key(3.5f, [](Pose& q) { q.arm(L, 10, 20, -40, 60).wrist(L, -30, 10, 50).head(-5, 15, 0); })
             .key(4, salsa_arms);
       }},
      {"salsa_side_basic", 4, {0, 0, 0, 0, 1, 0.1f}, kBig | kLow,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.24f, 0}, {1, 2, R, -0.02f, 0}, {2, 3, L, 0.02f, 0}}, 10);
         p.layer(0.2f)
             .key(0, salsa_arms)
             .key(1, [](Pose& q) { q.torso(0, 0, 8).head(0, 15, 6); })
             .key(2, [](Pose& q) { q.torso(0, 0, -4).head(0, 0, 0); })
             .key(3.5f, [](Pose& q) { q.arm(R, 0, 10, -40, 70).wrist(R, -30, 0, 60); })
             .key(4, salsa_arms);
       }},
      {"salsa_back_basic", 4, {0, 0, 0, 0, 1, 0}, kBig | kLow,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.06f, -0.22f}, {1, 2, R, -0.02f, 0}, {2, 3, L, 0.02f, 0}}, 10);
         p.layer(0.2f)
             .key(0, salsa_arms)
             .key(1, [](Pose& q) { q.torso(-4, 20, 0).hips(0, -15, 0).head(-5, 25, 0).arm(L, -20, -10, -20, 40); })
             .key(2, [](Pose& q) { q.torso(0, 0, 0).hips(0, 0, 0).head(0, 0, 0); })
             .key(4, salsa_arms);
       }},
      {"cumbia_step", 2, {0, 0.3f, 0, 0, 1, 0}, kBig | kDouble | kLow,
       [](Phrase& p, const Params&) {
         rock(p, {0.04f, -0.2f}, 0, 2, 0, 7);
         p.layer(0.1f)
             .key(0, salsa_arms)
             .key(1, [](Pose& q) { q.torso(6, 15, 0).arm(L, -10, 40, -20, 50).head(5, 15, 0); })
             .key(2, salsa_arms);
       }},
      {"merengue_march", 2, {0.2f, 0.2f, 0.2f, 0, 1, 0}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.02f, 0, true, 0.03f}, {1, 2, R, -0.02f, 0, true, 0.03f}}, 12);
         p.layer(0.1f)
             .key(0, salsa_arms)
             .key(1, [](Pose& q) { q.torso(0, 10, 6).arm(L, -30, 20, -10, 100).arm(R, -40, 40, -10, 90); })
             .close();
       }},
      {"bachata_basic", 4, {0, 0.2f, 0, 0, 1, 0.4f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.22f, 0}, {1, 2, R, 0.18f, 0}, {2, 3, L, 0.4f, 0},
                      {3, 4, R, 0.34f, 0.02f, false, 0.06f, 30, 0, 0, [](Pose& q) { q.sway(14); }}},
                  8);
         p.layer(0.2f)
             .key(0, salsa_arms)
             .key(3, [](Pose& q) { q.torso(0, 0, -6).arm(B, -30, 40, -10, 90); })
             .key(4, [](Pose& q) { q.torso(-3, 0, -10).head(0, -15, -5).wrist(B, -20, 0, 40); });
       }},
      {"pas_de_bourree", 2, {0.4f, 0.3f, 0.6f, 0.3f, 0.2f, 0.9f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 0.5f, R, 0.04f, -0.12f, true, 0.06f, 20}, {0.5f, 1, L, 0.2f, -0.02f, true, 0.05f, 15},
                      {1, 2, R, 0.16f, 0.06f}});
         p.layer(0.15f)
             .key(0)
             .key(0.5f, [](Pose& q) { q.arm(L, -20, 60, -20, 50).arm(R, 0, -10, -20, 20).head(-8, 20, 0).torso(-5, 10, 0); })
             .key(2, [](Pose& q) { q.arm(B, -60, 20, -10, 30).torso(0, 0, 0).head(0, 0, 0); });
       }},
      {"kick_ball_change", 2, {0.8f, 0.7f, 0.9f, 0, 0.3f, 0.3f}, kBig | kLow | kDouble,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.02f, 0.62f, false, 0.25f, 30, 0, 0, [](Pose& q) { q.lift(L, 0.42f, 40); }},
                      {1, 1.5f, L, 0.02f, -0.1f, true, 0.12f, 25},
                      {1.5f, 2, R, -0.02f, 0, true, 0.04f}});
         p.layer(0.1f)
             .key(0)
             .key(1, [](Pose& q) { q.torso(-8, 0, 0).arm(L, -40, -30, 0, 40).arm(R, -20, 60, 0, 50).head(-5, 0, 0); })
             .key(2, guard_arms);
       }},
      {"heel_digs", 2, {0.8f, 0.8f, 0.7f, 0, 0.4f, 0}, kBig | kLow | kDouble,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 0.5f, L, 0.04f, 0.26f, false, 0.05f, -25}, {0.5f, 1, L, 0.02f, 0, true, 0.05f},
                      {1, 1.5f, R, -0.04f, 0.26f, false, 0.05f, -25}, {1.5f, 2, R, -0.02f, 0, true, 0.05f}});
         p.layer(0.1f)
             .key(0, guard_arms)
             .key(0.5f, [](Pose& q) { q.arm(L, -70, -20, 0, 60).arm(R, -30, 50, 0, 90).torso(8, -10, 0).collar(R, 8, 10); })
             .key(1, guard_arms)
             .key(1.5f, [](Pose& q) { q.arm(R, -70, -20, 0, 60).arm(L, -30, 50, 0, 90).torso(8, 10, 0).collar(L, 8, 10); })
             .key(2, guard_arms);
       }},
      {"heel_toe", 2, {0.6f, 0.7f, 0.6f, 0, 0.5f, 0}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 0.5f, L, 0.06f, 0.24f, false, 0.05f, -25}, {0.5f, 1, L, 0.04f, -0.14f, false, 0.06f, 35},
                      {1, 1.5f, L, 0.06f, 0.24f, false, 0.06f, -25}, {1.5f, 2, L, 0.22f, 0, true, 0.06f}});
         p.layer(0.12f)
             .key(0)
             .key(0.5f, [](Pose& q) { q.torso(-6, 0, 0).arm(B, -55, -15, 0, 60); })
             .key(1, [](Pose& q) { q.torso(10, 0, 0).arm(B, -50, 40, 0, 90); })
             .key(1.5f, [](Pose& q) { q.torso(-6, 0, 0).arm(B, -55, -15, 0, 60); })
             .key(2, [](Pose& q) { q.torso(0, 0, 0).arm(B, -72, 8, 0, 12); });
       }},
      {"running_man", 2, {1, 0.9f, 0.5f, 0, 0.1f, 0}, kBig | kLow | kDouble,
       [](Phrase& p, const Params&) {
         p.base().level(20);
         // The left knee comes up as the right foot slides back; the left steps down as the
         // right knee comes up; a slide of the standing foot (scuffed, just off the floor).
         footwork(p, {{0, 0.5f, L, 0.02f, 0.06f, false, 0.36f, 20, 0, 0, [](Pose& q) { q.lift(L, 0.3f, 20); }},
                      {0, 0.5f, R, -0.02f, -0.2f, false, 0.03f},
                      {0.5f, 1, L, 0.02f, 0.12f, true, 0.02f},
                      {0.5f, 1, R, -0.02f, 0.06f, false, 0.36f, 20, 0, 0, [](Pose& q) { q.lift(R, 0.3f, 20); }},
                      {1, 1.5f, L, 0.02f, -0.08f, false, 0.03f},
                      {1.5f, 2, R, -0.02f, 0.0f, true, 0.06f}},
                  3);
         arm_swing(p, L, 45, 90, 0.1f);
       }},
      {"charleston", 4, {0.5f, 0.3f, 0.8f, 0.2f, 0.3f, 0.3f}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.02f, 0.22f},
                      {1, 2, R, -0.02f, 0.6f, false, 0.22f, 30, 0, 0, [](Pose& q) { q.lift(R, 0.36f, 35); }},
                      {2, 3, R, -0.02f, 0.0f},
                      {3, 4, L, 0.02f, -0.22f, false, 0.05f, 30}},
                  6);
         p.layer(0.1f)
             .key(0, [](Pose& q) { q.arm(B, -40, 40, 0, 60).wrist(B, 30, 0, 30); })
             .key(1, [](Pose& q) { q.arm(B, -50, -20, 0, 40).wrist(B, -30, 0, -30).torso(-8, 0, 0); })
             .key(2, [](Pose& q) { q.arm(B, -40, 40, 0, 60).wrist(B, 30, 0, 30).torso(5, 0, 0); })
             .key(3, [](Pose& q) { q.arm(B, -30, 60, 0, 70).wrist(B, -30, 0, -30).torso(14, 0, 0); })
             .key(4, [](Pose& q) { q.arm(B, -40, 40, 0, 60).wrist(B, 30, 0, 30).torso(0, 0, 0); });
       }},
      {"toe_taps_side", 2, {0.8f, 0.7f, 0.7f, 0, 0.4f, 0.3f}, kBig | kDouble | kLow,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 0.5f, L, 0.24f, 0, false, 0.05f, 30}, {0.5f, 1, L, 0.02f, 0, true, 0.05f},
                      {1, 1.5f, R, -0.24f, 0, false, 0.05f, 30}, {1.5f, 2, R, -0.02f, 0, true, 0.05f}});
         p.layer(0.1f)
             .key(0)
             .key(0.5f, [](Pose& q) { q.arm(L, 0, 0, -30, 30).wrist(L, -20, 0, 30).head(0, 20, 0); })
             .key(1, [](Pose& q) { q.arm(B, -72, 8, 0, 12).wrist(B, 0, 0, 0).head(0, 0, 0); })
             .key(1.5f, [](Pose& q) { q.arm(R, 0, 0, -30, 30).wrist(R, -20, 0, 30).head(0, -20, 0); })
             .key(2, [](Pose& q) { q.arm(B, -72, 8, 0, 12).wrist(B, 0, 0, 0).head(0, 0, 0); });
       }},
      {"march", 2, {0.5f, 0.5f, 0.8f, 0, 0.3f, 0.2f}, kBig | kDouble | kLow,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.02f, 0.02f, true, 0.16f}, {1, 2, R, -0.02f, 0, true, 0.16f}});
         arm_swing(p, L, 40, 70, 0.05f);
       }},
      {"knee_lifts", 2, {0.7f, 0.5f, 0.8f, 0, 0.2f, 0}, kBig | kLow,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.02f, 0.02f, true, 0.5f, 20}, {1, 2, R, -0.02f, 0, true, 0.5f, 20}});
         p.layer(0.05f)
             .key(0)
             .key(0.5f, [](Pose& q) { q.arm(R, -20, 60, 0, 110).arm(L, -60, -20, 0, 60).torso(10, 12, 0); })
             .key(1, [](Pose& q) { q.arm(B, -72, 8, 0, 12).torso(0, 0, 0); })
             .key(1.5f, [](Pose& q) { q.arm(L, -20, 60, 0, 110).arm(R, -60, -20, 0, 60).torso(10, -12, 0); })
             .key(2, [](Pose& q) { q.arm(B, -72, 8, 0, 12).torso(0, 0, 0); });
       }},
      {"cross_over", 2, {0.7f, 0.8f, 0.6f, 0, 0.5f, 0.2f}, kBig | kDouble | kLow,
       [](Phrase& p, const Params&) {
         rock(p, {-0.12f, 0.12f}, 0, 2, 0.06f);
         p.layer(0.12f)
             .key(0)
             .key(1, [](Pose& q) { q.torso(10, -20, 0).arm(L, -30, 60, 0, 90).arm(R, -60, -20, 0, 50).head(5, -15, 0); })
             .close();
       }},
      {"house_shuffle", 2, {1, 0.3f, 0.3f, 0, 0.1f, 0}, kBig | kDouble | kLow,
       [](Phrase& p, const Params&) {
         p.base().level(22);
         footwork(p, {{0, 0.5f, L, 0.04f, 0.18f, false, 0.1f, 10},
                      {0.5f, 1, L, 0.06f, -0.04f, true, 0.05f},
                      {0.5f, 1, R, -0.1f, 0.1f, false, 0.08f},
                      {1, 1.5f, R, -0.04f, -0.04f, true, 0.06f},
                      {1.5f, 2, L, 0.02f, 0, true, 0.05f}},
                  3);
         p.layer(0.1f).key(0, guard_arms).key(0.5f, [](Pose& q) { q.arm(B, -50, 50, 0, 100).torso(10, 0, 0); }).key(2, guard_arms);
         every_beat(p, 0, [](Pose& q) { q.head(12, 0, 0); }, 0.1f);
       }},
      {"side_lunge", 2, {0.4f, 0.6f, 0.5f, 0, 0.3f, 0.7f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.34f, 0, true, 0.06f, 0, 0, 0, [](Pose& q) { q.level(45); }},
                      {1, 2, L, 0.02f, 0, true, 0.05f, 0, 0, 0, [](Pose& q) { q.level(15); }}});
         p.layer(0.15f)
             .key(0)
             .key(1, [](Pose& q) { q.torso(5, 0, 12).arm(L, 10, 0, -20, 10).arm(R, -30, 30, 0, 40).head(0, 25, 0); })
             .close();
       }},
      {"forward_lunge", 2, {0.3f, 0.5f, 0.5f, 0.2f, 0.3f, 0.8f}, kBig | kHalf,
       [](Phrase& p, const Params& a) {
         const Eigen::Vector2f out = Eigen::Vector2f(0.02f, 0) + toward(dir_of(a, 0), 0.36f);
         footwork(p, {{0, 1, L, out.x(), out.y(), true, 0.06f, 0, 0, 0, [](Pose& q) { q.level(40); }},
                      {1, 2, L, 0.02f, 0, true, 0.05f, 0, 0, 0, [](Pose& q) { q.level(15); }}});
         p.layer(0.15f)
             .key(0)
             .key(1, [](Pose& q) { q.torso(-6, 0, 0).arm(L, 40, 70, 0, 10).arm(R, -20, -30, 0, 10).head(-15, 0, 0); })
             .close();
       },
       {45}},
      {"two_step", 2, {0.7f, 1, 0.6f, 0, 0.4f, 0.3f}, kBig | kDouble | kLow,
       [](Phrase& p, const Params&) {
         p.base().level(24);
         footwork(p, {{0, 1, L, 0.2f, 0}, {1, 2, R, 0.16f, 0, true, 0.05f}}, 5);
         every_beat(p, 0, [](Pose& q) { q.level(34).head(14, 0, 0).torso(8, 0, 0); }, 0.05f);
         p.layer(0.15f)
             .key(0, [](Pose& q) { q.arm(B, -60, 25, -10, 80); })
             .key(1, [](Pose& q) { q.arm(L, -40, 0, -20, 90).arm(R, -50, 45, -10, 100).wrist(B, 15, 0, 30); })
             .close();
       }},
      {"skate_step", 2, {0.6f, 0.8f, 0.4f, 0, 0.3f, 0.3f}, kBig | kDouble | kLow,
       [](Phrase& p, const Params&) {
         p.base().level(22);
         footwork(p, {{0, 1, L, 0.24f, -0.12f, true, 0.06f}, {1, 2, R, 0.04f, -0.2f, false, 0.12f, 20, -0.1f}}, 6);
         p.layer(0.15f)
             .key(0)
             .key(1, [](Pose& q) { q.torso(15, 15, 5).arm(L, -40, -40, 0, 40).arm(R, -20, 60, 0, 70); })
             .close();
       }},
      {"v_step", 4, {0.7f, 0.6f, 0.8f, 0, 0.4f, 0.3f}, kBig | kHalf | kLow,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.18f, 0.2f}, {1, 2, R, -0.18f, 0.2f}, {2, 3, L, 0.02f, 0}, {3, 4, R, -0.02f, 0}});
         p.layer(0.12f)
             .key(0)
             .key(1, [](Pose& q) { q.arm(L, 40, 30, 0, 10); })
             .key(2, [](Pose& q) { q.arm(B, 40, 30, 0, 10).head(-10, 0, 0); })
             .key(3, [](Pose& q) { q.arm(L, -72, 8, 0, 12).head(0, 0, 0); })
             .key(4, [](Pose& q) { q.arm(R, -72, 8, 0, 12); });
       }},
      {"a_step", 4, {0.6f, 0.6f, 0.7f, 0, 0.4f, 0.3f}, kBig | kHalf | kLow,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.18f, -0.2f}, {1, 2, R, -0.18f, -0.2f}, {2, 3, L, 0.02f, 0}, {3, 4, R, -0.02f, 0}});
         p.layer(0.12f)
             .key(0)
             .key(1, [](Pose& q) { q.arm(L, -30, -20, 0, 80).torso(8, 0, 0); })
             .key(2, [](Pose& q) { q.arm(B, -30, -20, 0, 80).torso(12, 0, 0); })
             .key(3, [](Pose& q) { q.arm(L, -40, 60, 0, 90).torso(0, 0, 0); })
             .key(4, [](Pose& q) { q.arm(B, -72, 8, 0, 12); });
       }},
      {"sailor_step", 2, {0.4f, 0.4f, 0.6f, 0, 0.3f, 0.4f}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 0.5f, L, -0.04f, -0.1f, true, 0.06f, 15, -0.06f}, {0.5f, 1, R, -0.2f, 0, true, 0.05f},
                      {1, 2, L, 0.06f, 0.02f}});
         p.layer(0.12f)
             .key(0)
             .key(0.5f, [](Pose& q) { q.torso(-5, -15, 6).arm(R, -10, 10, -20, 30).arm(L, -50, 40, 0, 70); })
             .key(2, [](Pose& q) { q.torso(0, 0, 0).arm(B, -72, 8, 0, 12); });
       }},
      {"ball_change", 1, {0.8f, 0.7f, 0.7f, 0, 0.4f, 0.2f}, kBig | kHalf | kLow,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 0.5f, L, 0.02f, -0.1f, true, 0.06f, 25}, {0.5f, 1, R, -0.02f, 0, true, 0.05f}});
         p.layer(0.1f).key(0).key(0.5f, [](Pose& q) { q.torso(-6, 0, 0).arm(B, -60, -15, 0, 50).collar(B, 8, 0); }).close();
       }},
      {"hitch_step", 2, {0.6f, 0.4f, 0.8f, 0, 0.2f, 0.3f}, kBig | kLow,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.22f, 0.04f}, {1, 2, R, -0.02f, 0.12f, false, 0.4f, 15, 0, 0, [](Pose& q) { q.lift(R, 0.34f, 15); }}});
         p.layer(0.1f)
             .key(0)
             .key(1, [](Pose& q) { q.arm(B, -30, 20, -20, 80).torso(-5, 10, 0); })
             .key(2, [](Pose& q) { q.arm(L, 60, 10, 0, 30).arm(R, -50, 40, 0, 70).torso(-8, 0, 0).head(-15, 10, 0); });
       }},
      {"stomp_clap", 2, {0.5f, 0.7f, 1, 0, 0.3f, 0}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         p.base().level(20);
         footwork(p, {{0, 1, L, 0.16f, 0.02f, true, 0.14f}, {1, 2, R, -0.1f, 0, true, 0.14f}}, 6);
         p.layer(0.05f)
             .key(0, [](Pose& q) { q.arm(B, -40, 40, -20, 60); })
             .key(0.5f, [](Pose& q) { q.arm(B, -20, 55, -10, 50).wrist(B, 20, 0, 30).torso(10, 0, 0); })
             .key(1, [](Pose& q) { q.arm(B, -10, 75, -20, 55).wrist(B, 0, 0, 60).torso(14, 0, 0); })
             .key(1.5f, [](Pose& q) { q.arm(B, -20, 55, -10, 50).wrist(B, 20, 0, 30).torso(6, 0, 0); })
             .key(2, [](Pose& q) { q.arm(B, -40, 40, -20, 60).wrist(B, 0, 0, 0).torso(0, 0, 0); });
       }},
      {"rumba_box", 4, {0, 0, 0, 0.3f, 1, 0.4f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.02f, 0.22f}, {1, 2, R, -0.22f, 0.18f}, {2, 3, L, -0.2f, 0.18f},
                      {3, 4, R, -0.2f, -0.02f}},
                  10);
         p.layer(0.25f)
             .key(0, salsa_arms)
             .key(1, [](Pose& q) { q.arm(L, 5, 30, -40, 50).wrist(L, -30, 10, 60).head(-5, 20, 0); })
             .key(2.5f, [](Pose& q) { q.arm(L, -35, 30, -10, 95).wrist(L, 10, 0, 30).arm(R, 5, 30, -40, 50).wrist(R, -30, 10, 60).head(-5, -20, 0); })
             .key(4, salsa_arms);
       }},
      {"samba_bounce", 2, {0.2f, 0.2f, 0.3f, 0, 1, 0}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         p.base().level(22);
         footwork(p, {{0, 0.75f, L, 0.02f, 0.18f}, {0.75f, 1, R, -0.02f, 0, true, 0.04f, 20},
                      {1, 1.75f, L, 0.02f, -0.02f, true, 0.05f}, {1.75f, 2, R, -0.02f, 0, true, 0.04f}},
                  8);
         every_beat(p, 0, [](Pose& q) { q.level(36).hips(0, 0, 10).torso(-6, 0, 0); });
         p.layer(0.15f)
             .key(0, [](Pose& q) { q.arm(L, 10, 30, -30, 60).arm(R, -40, -10, 0, 60).wrist(L, -30, 0, 50); })
             .key(1, [](Pose& q) { q.arm(R, 10, 30, -30, 60).arm(L, -40, -10, 0, 60).wrist(R, -30, 0, 50).wrist(L, 0, 0, 0); })
             .close();
       }},
      {"heel_swivel_step", 2, {0.6f, 0.8f, 0.5f, 0, 0.4f, 0}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         p.base().level(24);
         footwork(p, {{0, 0.5f, L, 0.12f, 0.06f, false, 0.05f, -20}, {0.5f, 1, L, 0.14f, 0, true, 0.05f},
                      {1, 1.5f, R, 0.0f, 0.06f, false, 0.05f, -20}, {1.5f, 2, R, 0.0f, 0, true, 0.05f}},
                  5);
         p.layer(0.1f)
             .key(0, guard_arms)
             .key(0.5f, [](Pose& q) { q.torso(6, -15, 0).arm(L, -30, 60, 0, 100).head(0, -10, 0); })
             .key(1.5f, [](Pose& q) { q.torso(6, 15, 0).arm(L, -45, 35, 0, 80).arm(R, -30, 60, 0, 100).head(0, 10, 0); })
             .key(2, guard_arms);
       }},
      {"cross_kick", 2, {0.7f, 0.7f, 0.8f, 0, 0.2f, 0}, kBig | kLow,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, -0.12f, 0.56f, false, 0.22f, 30, 0, 0, [](Pose& q) { q.lift(L, 0.4f, 35); }},
                      {1, 2, L, 0.22f, 0, true, 0.1f}});
         p.layer(0.1f)
             .key(0)
             .key(1, [](Pose& q) { q.torso(-6, -12, 0).arm(L, 0, -20, -20, 20).arm(R, -10, 60, 0, 40); })
             .key(2, [](Pose& q) { q.torso(0, 0, 0).arm(B, -60, 20, 0, 40); });
       }},
      {"back_taps", 2, {0.5f, 0.6f, 0.6f, 0, 0.5f, 0.5f}, kBig | kDouble | kHalf,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 0.5f, L, 0.06f, -0.24f, false, 0.05f, 30}, {0.5f, 1, L, 0.02f, 0.0f, true, 0.06f},
                      {1, 1.5f, R, -0.06f, -0.24f, false, 0.05f, 30}, {1.5f, 2, R, -0.02f, 0.0f, true, 0.06f}});
         p.layer(0.2f)
             .key(0)
             .key(0.5f, [](Pose& q) { q.torso(-6, 15, 0).arm(L, -40, -30, -20, 40).arm(R, -20, 50, -20, 60).head(-10, 20, 0); })
             .key(1)
             .key(1.5f, [](Pose& q) { q.torso(-6, -15, 0).arm(R, -40, -30, -20, 40).arm(L, -20, 50, -20, 60).head(-10, -20, 0); })
             .key(2, [](Pose& q) { q.torso(0, 0, 0).arm(B, -72, 8, 0, 12).head(0, 0, 0); });
       }},
      {"sway_step", 2, {0.2f, 0.3f, 0.4f, 0.5f, 0.5f, 1}, kBig | kHalf | kLow,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.2f, 0}, {1, 2, R, 0.16f, 0, false, 0.03f, 15}}, 8);
         arm_sway(p, 12);
         p.layer(0.3f).key(0).key(1, [](Pose& q) { q.head(5, 10, 10); }).close();
       }},
      {"mambo_cross", 4, {0.1f, 0.2f, 0.1f, 0, 1, 0}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, -0.12f, 0.18f, true, 0.07f, 0, 0.05f}, {1, 2, R, -0.02f, 0}, {2, 3, L, 0.02f, 0}}, 10);
         p.layer(0.2f)
             .key(0, salsa_arms)
             .key(1, [](Pose& q) { q.torso(0, -18, 0).hips(0, 18, 0).arm(R, 0, 10, -40, 60).wrist(R, -30, 0, 50).head(0, -20, 0); })
             .key(2.5f, [](Pose& q) { q.torso(0, 0, 0).hips(0, 0, 0).head(0, 0, 0); })
             .key(4, salsa_arms);
       }},
  };
}

}  // namespace dancenet::synth::authored
