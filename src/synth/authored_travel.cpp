// Authored travel: moves that carry the dancer across the floor (walks, struts, chassés,
// slides, progressive waltz and tango walks), forward by default, their variants along other
// directions. The root moves with the weighted feet (footwork), so the feet are placed where
// the body goes.
#include "authored_phrase.hpp"

namespace dancenet::synth::authored {
namespace {

float dir_of(const Params& a, float natural) { return a.dir < 0 ? natural : a.dir; }

// A walk along direction `dir`: `n` steps from t0, one every `dt` beats, alternating feet
// (`first` first), each foot landing `stride` m beyond the other, `width` m out from its own
// line (negative: crossing toward the centre line, a catwalk). `edit` changes every landing.
std::vector<Step> walk(float dir, float stride, int n, float t0, float dt, float lift = 0.07f, Side first = L,
                       float width = 0.0f, float toe = 0, const std::function<void(Pose&)>& edit = {}) {
  std::vector<Step> steps;
  for (int k = 0; k < n; ++k) {
    const Side foot = (k % 2 == 0) == (first == L) ? L : R;
    const float side = foot == L ? 1.0f : -1.0f;
    const Eigen::Vector2f at = turned(dir, side * (0.02f + width), stride * (k + 1));
    steps.push_back({t0 + k * dt, t0 + (k + 1) * dt, foot, at.x(), at.y(), true, lift, toe, 0, 0, edit});
  }
  return steps;
}

// Side-travelling chassé along `dir`: step, close, step (one chassé per `dt`·2 beats).
std::vector<Step> chasse(float dir, float size, int n, float dt) {
  std::vector<Step> steps;
  for (int k = 0; k < n; ++k) {
    const float t = 2 * k * dt;
    const Eigen::Vector2f out = turned(dir, 0, size * (2 * k + 1)), close = turned(dir, 0, size * (2 * k + 1) - 0.04f),
                          on = turned(dir, 0, size * (2 * k + 2));
    steps.push_back({t, t + dt, L, 0.02f + out.x(), out.y()});
    steps.push_back({t + dt, t + 1.5f * dt, R, close.x() - 0.02f, close.y(), true, 0.04f});
    steps.push_back({t + 1.5f * dt, t + 2 * dt, L, 0.02f + on.x(), on.y(), true, 0.05f});
  }
  return steps;
}

void salsa_arms(Pose& q) { q.arm(B, -35, 30, -10, 95).wrist(B, 10, 0, 30); }
void tango_arms(Pose& q) { q.arm(L, 10, 50, -30, 80).arm(R, -10, 45, -10, 70).head(-5, 35, 0).torso(-3, 0, 0); }

}  // namespace

std::vector<BaseMove> travel_moves() {
  return {
      {"walk", 4, {0.6f, 0.6f, 0.8f, 0.4f, 0.6f, 0.8f}, kLow | kHalf | kBig,
       [](Phrase& p, const Params& a) {
         footwork(p, walk(dir_of(a, 0), 0.3f, 4, 0, 1));
         arm_swing(p, L, 30, 25);
       },
       {45, 90, 135, 180}},
      {"strut", 4, {0.6f, 0.8f, 1, 0, 0.5f, 0}, kBig | kHalf | kLow,
       [](Phrase& p, const Params& a) {
         footwork(p, walk(dir_of(a, 0), 0.32f, 4, 0, 1, 0.1f), 9);
         arm_swing(p, L, 35, 60, 0.1f);
         every_beat(p, 0, [](Pose& q) { q.head(10, 0, 0).collar(B, 8, 0).torso(6, 0, 0); }, 0.1f);
       },
       {45, 180}},
      {"catwalk", 4, {0.7f, 0.4f, 0.8f, 0, 0.6f, 0.4f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         footwork(p, walk(0, 0.3f, 4, 0, 1, 0.06f, L, -0.07f, 5), 12);
         Layer& arms = p.layer(0.2f);
         for (int b = 0; b <= 4; ++b) {
           const float s = b % 2 ? -1.0f : 1.0f;
           arms.key(float(b), [&](Pose& q) {
             q.arm(L, -65, 20 * s, -10, 25 + 10 * s).arm(R, -65, -20 * s, -10, 25 - 10 * s).torso(-3, 6 * s, 0).head(-5, -4 * s, 0).wrist(B, 15, 0, 20);
           });
         }
       }},
      {"jog", 2, {0.7f, 0.5f, 0.9f, 0, 0.4f, 0}, kBig | kDouble | kLow,
       [](Phrase& p, const Params& a) {
         footwork(p, walk(dir_of(a, 0), 0.26f, 4, 0, 0.5f, 0.12f), 3);
         arm_swing(p, L, 40, 90, 0.1f);
       },
       {180}},
      {"chasse", 2, {0.5f, 0.3f, 0.6f, 0.6f, 0.8f, 0.5f}, kBig | kDouble | kLow,
       [](Phrase& p, const Params& a) {
         footwork(p, chasse(dir_of(a, 90), 0.2f, 1, 1), 5);
         p.layer(0.15f)
             .key(0)
             .key(1, [](Pose& q) { q.arm(L, 10, 10, -20, 20).arm(R, -20, 50, -10, 40).head(0, 25, 0).torso(-4, 0, 5); })
             .close();
       },
       {0, 45, 180}},
      {"side_slide", 4, {0.8f, 0.6f, 0.7f, 0.2f, 0.5f, 0.4f}, kBig | kHalf | kLow,
       [](Phrase& p, const Params&) {
         footwork(p, chasse(90, 0.22f, 2, 1), 5);
         p.layer(0.2f)
             .key(0)
             .key(1, [](Pose& q) { q.arm(B, -40, 50, -10, 80).torso(6, 0, 0); })
             .key(2, [](Pose& q) { q.arm(B, 0, 10, -30, 20).torso(-4, 0, 0).head(-5, 20, 0); })
             .key(3, [](Pose& q) { q.arm(B, -40, 50, -10, 80).torso(6, 0, 0).head(0, 0, 0); })
             .close();
       }},
      {"gallop", 2, {0.5f, 0.3f, 0.8f, 0, 0.5f, 0}, kBig | kDouble,
       [](Phrase& p, const Params& a) {
         const float d = dir_of(a, 0);
         const Eigen::Vector2f s1 = turned(d, 0.02f, 0.3f), s2 = turned(d, -0.02f, 0.24f), s3 = turned(d, 0.02f, 0.6f),
                               s4 = turned(d, -0.02f, 0.54f);
         footwork(p, {{0, 0.75f, L, s1.x(), s1.y(), true, 0.1f}, {0.75f, 1, R, s2.x(), s2.y(), true, 0.08f},
                      {1, 1.75f, L, s3.x(), s3.y(), true, 0.1f}, {1.75f, 2, R, s4.x(), s4.y(), true, 0.08f}});
         every_beat(p, 0, [](Pose& q) { q.arm(B, -40, 30, -20, 80).torso(5, 0, 0); }, 0.1f);
       },
       {90}},
      {"triple_step_travel", 2, {0.3f, 0.2f, 0.4f, 0, 1, 0.2f}, kBig | kDouble,
       [](Phrase& p, const Params& a) {
         footwork(p, walk(dir_of(a, 0), 0.16f, 3, 0, 2.0f / 3), 9);
         p.layer(0.15f).key(0, salsa_arms).key(1, [](Pose& q) { q.torso(0, 12, 0).head(0, -10, 0); }).key(2, salsa_arms);
       },
       {180}},
      {"waltz_progressive", 3, {0, 0, 0, 1, 0, 0.6f}, kBig | kHalf,
       [](Phrase& p, const Params& a) {
         const float d = dir_of(a, 0);
         const Eigen::Vector2f s1 = turned(d, 0.02f, 0.32f), s2 = turned(d, -0.16f, 0.52f), s3 = turned(d, -0.14f, 0.52f);
         footwork(p, {{0, 1, L, s1.x(), s1.y(), true, 0.04f, 0, 0, 0, [](Pose& q) { q.level(24); }},
                      {1, 2, R, s2.x(), s2.y(), true, 0.04f, 0, 0, 0, [](Pose& q) { q.level(5).lift(B, 0, 15); }},
                      {2, 3, L, s3.x(), s3.y(), true, 0.03f, 0, 0, 0, [](Pose& q) { q.level(10).lift(B, 0, 5); }}},
                  3);
         p.layer(0.25f)
             .key(0, [](Pose& q) { q.arm(L, 20, 45, -20, 70).arm(R, 0, 40, -10, 60).head(-5, 20, 0); })
             .key(1.5f, [](Pose& q) { q.torso(-5, 0, 6).head(-10, 30, 6); })
             .key(3, [](Pose& q) { q.torso(-2, 0, 0).head(-5, 20, 0); });
       },
       {180}},
      {"promenade", 4, {0, 0, 0, 0.4f, 1, 0.3f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         footwork(p, walk(90, 0.22f, 4, 0, 1, 0.05f, R, 0, 0, [](Pose& q) { q.hips(0, 20, 0); }), 8);
         p.layer(0.2f)
             .key(0, [](Pose& q) { q.arm(L, 30, -10, -30, 30).arm(R, -35, 30, -10, 95).head(0, 40, 0).torso(0, 15, 0); })
             .key(2, [](Pose& q) { q.arm(L, 40, 0, -40, 20).head(-5, 45, 0); })
             .key(4, [](Pose& q) { q.arm(L, 30, -10, -30, 30).head(0, 40, 0); });
       }},
      {"tango_walk", 4, {0, 0, 0, 0.3f, 0.9f, 0.4f}, kBig | kHalf,
       [](Phrase& p, const Params& a) {
         p.base().level(25);
         const float d = dir_of(a, 0);
         const Eigen::Vector2f s1 = turned(d, 0.02f, 0.34f), s2 = turned(d, -0.02f, 0.68f), s3 = turned(d, 0.06f, 0.96f),
                               s4 = turned(d, -0.14f, 0.96f), s5 = turned(d, -0.1f, 0.96f);
         // Slow, slow, quick, quick, slow.
         footwork(p, {{0, 1, L, s1.x(), s1.y(), true, 0.03f}, {1, 2, R, s2.x(), s2.y(), true, 0.03f},
                      {2, 2.5f, L, s3.x(), s3.y(), true, 0.03f}, {2.5f, 3, R, s4.x(), s4.y(), true, 0.03f},
                      {3, 4, L, s5.x(), s5.y(), false, 0.02f, 10}},
                  2);
         p.layer(0.1f)
             .key(0, tango_arms)
             .key(1, [](Pose& q) { q.torso(-3, 10, 0); })
             .key(2, [](Pose& q) { q.torso(-3, -8, 0); })
             .key(3, [](Pose& q) { q.torso(-5, 0, 0).head(-8, 55, 0); })
             .key(4, tango_arms);
       },
       {180}},
      {"samba_walk", 2, {0.1f, 0.1f, 0.2f, 0, 1, 0}, kBig | kDouble,
       [](Phrase& p, const Params& a) {
         const float d = dir_of(a, 0);
         const Eigen::Vector2f s1 = turned(d, 0.02f, 0.26f), s2 = turned(d, -0.04f, 0.1f), s3 = turned(d, 0.02f, 0.22f),
                               s4 = turned(d, -0.02f, 0.5f);
         footwork(p, {{0, 0.75f, L, s1.x(), s1.y()}, {0.75f, 1, R, s2.x(), s2.y(), true, 0.04f, 20},
                      {1, 1.25f, L, s3.x(), s3.y(), true, 0.03f}, {1.25f, 2, R, s4.x(), s4.y()}},
                  8);
         every_beat(p, 0, [](Pose& q) { q.hips(0, 0, 10).torso(-8, 0, 0); });
         p.layer(0.15f)
             .key(0, [](Pose& q) { q.arm(L, 20, 30, -30, 40).arm(R, -30, -20, 0, 50).wrist(L, -20, 0, 60); })
             .key(1, [](Pose& q) { q.arm(R, 20, 30, -30, 40).arm(L, -30, -20, 0, 50).wrist(R, -20, 0, 60).wrist(L, 0, 0, 0); })
             .close();
       }},
      {"lunge_walk", 4, {0.2f, 0.5f, 0.4f, 0, 0.2f, 0.8f}, kBig | kHalf,
       [](Phrase& p, const Params& a) {
         footwork(p, walk(dir_of(a, 0), 0.42f, 2, 0, 2, 0.08f, L, 0.02f, 0, [](Pose& q) { q.level(38); }), 4);
         p.layer(0.3f)
             .key(0)
             .key(1, [](Pose& q) { q.arm(B, 30, 60, -20, 20).torso(-8, 0, 0).head(-15, 0, 0); })
             .key(2, [](Pose& q) { q.arm(B, -50, 20, 0, 20).torso(10, 0, 0).head(5, 0, 0); })
             .key(3, [](Pose& q) { q.arm(B, 30, 60, -20, 20).torso(-8, 0, 0).head(-15, 0, 0); })
             .key(4, [](Pose& q) { q.arm(B, -50, 20, 0, 20).torso(10, 0, 0).head(5, 0, 0); });
       },
       {180}},
      {"drag_step", 2, {0.5f, 0.7f, 0.6f, 0, 0.4f, 0.6f}, kBig | kHalf,
       [](Phrase& p, const Params& a) {
         const float d = dir_of(a, 90);
         const Eigen::Vector2f s1 = turned(d, 0.02f, 0.4f), s2 = turned(d, -0.02f, 0.32f);
         footwork(p, {{0, 0.5f, L, s1.x(), s1.y(), true, 0.08f, 0, 0, 0, [](Pose& q) { q.level(32); }},
                      {0.5f, 2, R, s2.x(), s2.y(), false, 0.025f, 25, 0, 0, [](Pose& q) { q.level(12); }}},
                  6);
         p.layer(0.2f)
             .key(0)
             .key(0.5f, [](Pose& q) { q.arm(L, 0, 10, -20, 20).arm(R, -40, 50, 0, 60).torso(0, 0, 10).head(0, 25, 0); })
             .key(2, [](Pose& q) { q.arm(B, -65, 20, 0, 30).torso(0, 0, 0).head(0, 0, 0); });
       },
       {0, 180}},
      {"zigzag", 4, {0.7f, 0.6f, 0.7f, 0, 0.5f, 0.2f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.22f, 0.2f}, {1, 2, R, 0.18f, 0.22f, false, 0.04f, 20},
                      {2, 3, R, -0.04f, 0.44f}, {3, 4, L, 0.0f, 0.46f, false, 0.04f, 20}});
         p.layer(0.12f)
             .key(0)
             .key(1, [](Pose& q) { q.torso(4, 15, 0).arm(L, 30, 40, 0, 30).arm(R, -40, 40, 0, 90).head(0, 20, 0); })
             .key(2, [](Pose& q) { q.arm(B, -60, 20, 0, 40).torso(0, 0, 0).head(0, 0, 0); })
             .key(3, [](Pose& q) { q.torso(4, -15, 0).arm(R, 30, 40, 0, 30).arm(L, -40, 40, 0, 90).head(0, -20, 0); })
             .key(4, [](Pose& q) { q.arm(B, -60, 20, 0, 40).torso(0, 0, 0).head(0, 0, 0); });
       }},
      {"backpedal", 2, {0.6f, 0.6f, 0.7f, 0, 0.3f, 0}, kBig | kDouble,
       [](Phrase& p, const Params& a) {
         footwork(p, walk(dir_of(a, 180), 0.18f, 4, 0, 0.5f, 0.08f, L, 0, 20), 3);
         p.layer(0.1f).key(0).key(1, [](Pose& q) { q.torso(-6, 0, 0).arm(B, -30, 50, -20, 60).wrist(B, -30, 0, 40); }).close();
       },
       {135}},
      {"sneak_walk", 4, {0.4f, 0.7f, 0.5f, 0, 0.2f, 0.3f}, kBig | kHalf,
       [](Phrase& p, const Params& a) {
         p.base().level(40);
         footwork(p, walk(dir_of(a, 0), 0.32f, 4, 0, 1, 0.12f, L, 0, 20), 3);
         p.layer(0.2f)
             .key(0, [](Pose& q) { q.torso(25, 0, 0).head(-20, 0, 0).arm(B, -30, 50, -30, 110).wrist(B, 40, 0, 0); })
             .key(1, [](Pose& q) { q.head(-20, 25, 0); })
             .key(3, [](Pose& q) { q.head(-20, -25, 0); })
             .key(4, [](Pose& q) { q.head(-20, 0, 0); });
       },
       {90, 180}},
      {"stomp_walk", 4, {0.4f, 0.7f, 1, 0, 0.2f, 0}, kBig | kHalf,
       [](Phrase& p, const Params& a) {
         p.base().level(22);
         footwork(p, walk(dir_of(a, 0), 0.3f, 4, 0, 1, 0.18f, L, 0.04f), 6);
         arm_swing(p, L, 35, 100, 0.05f);
         every_beat(p, 0, [](Pose& q) { q.torso(12, 0, 0).head(15, 0, 0); });
       },
       {180}},
      {"swagger_walk", 4, {0.5f, 1, 0.5f, 0, 0.3f, 0}, kBig | kHalf | kLow,
       [](Phrase& p, const Params& a) {
         p.base().level(28);
         footwork(p, walk(dir_of(a, 0), 0.26f, 4, 0, 1, 0.06f, L, 0.03f), 7);
         every_beat(p, 0, [](Pose& q) { q.level(40).head(15, 0, 0).torso(10, 0, 0); }, 0.05f);
         Layer& arms = p.layer(0.2f);
         for (int b = 0; b <= 4; ++b) {
           const float s = b % 2 ? -1.0f : 1.0f;
           arms.key(float(b), [&](Pose& q) { q.arm(L, -70, 25 * s, 0, 40).arm(R, -70, -25 * s, 0, 40).torso(10, -12 * s, 0).collar(L, 6 * s, 0).collar(R, -6 * s, 0); });
         }
       },
       {45, 180}},
      {"heel_walk", 4, {0.4f, 0.6f, 0.6f, 0, 0.3f, 0}, kBig | kHalf,
       [](Phrase& p, const Params& a) {
         footwork(p, walk(dir_of(a, 0), 0.24f, 4, 0, 1, 0.05f, L, 0.02f, -22), 4);
         p.layer(0.15f)
             .key(0, [](Pose& q) { q.arm(B, -30, 20, -60, 90).wrist(B, -30, 0, 0); })
             .key(1, [](Pose& q) { q.torso(0, 10, 0).head(0, -10, 0); })
             .key(3, [](Pose& q) { q.torso(0, -10, 0).head(0, 10, 0); })
             .key(4, [](Pose& q) { q.torso(0, 0, 0).head(0, 0, 0); });
       },
       {180}},
      {"tiptoe_walk", 4, {0.2f, 0.3f, 0.4f, 0.5f, 0.3f, 0.8f}, kBig | kHalf,
       [](Phrase& p, const Params& a) {
         p.base().level(4).lift(B, 0, 25);
         footwork(p, walk(dir_of(a, 0), 0.2f, 4, 0, 1, 0.06f, L, -0.03f, 25), 3);
         p.layer(0.25f)
             .key(0, [](Pose& q) { q.arm(B, -30, 20, -20, 30).wrist(B, -30, 0, 30).torso(-5, 0, 0).head(-10, 0, 0); })
             .key(2, [](Pose& q) { q.arm(B, -10, 30, -20, 25).wrist(B, 20, 0, -10); })
             .key(4, [](Pose& q) { q.arm(B, -30, 20, -20, 30).wrist(B, -30, 0, 30); });
       },
       {90, 180}},
      {"march_forward", 4, {0.4f, 0.4f, 0.8f, 0, 0.2f, 0}, kBig | kHalf | kDouble,
       [](Phrase& p, const Params& a) {
         footwork(p, walk(dir_of(a, 0), 0.2f, 4, 0, 1, 0.3f, L, 0.02f), 3);
         arm_swing(p, L, 55, 80, 0.05f);
       },
       {180}},
      {"kick_walk", 4, {0.5f, 0.4f, 0.8f, 0, 0.4f, 0.2f}, kBig | kHalf,
       [](Phrase& p, const Params& a) {
         const float d = dir_of(a, 0);
         std::vector<Step> steps;
         for (int k = 0; k < 2; ++k) {
           const Side foot = k ? R : L;
           const float side = k ? -1.0f : 1.0f;
           const Eigen::Vector2f kick = turned(d, 0.02f * side, 0.3f * k + 0.6f), land = turned(d, 0.02f * side, 0.3f * (k + 1));
           const float t = 2.0f * k;
           steps.push_back({t, t + 1, foot, kick.x(), kick.y(), false, 0.25f, 35, 0, 0, [foot](Pose& q) { q.lift(foot, 0.4f, 40); }});
           steps.push_back({t + 1, t + 2, foot, land.x(), land.y(), true, 0.1f});
         }
         footwork(p, steps, 5);
         arm_swing(p, L, 40, 40, 0.2f);
       },
       {180}},
      {"circle_walk", 4, {0.4f, 0.4f, 0.5f, 0.5f, 0.6f, 0.8f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         // Four steps on a quarter circle to the left: the body turns 90° as it walks.
         std::vector<Step> steps;
         Eigen::Vector2f centre(0.8f, 0);
         for (int k = 0; k < 4; ++k) {
           const float h = 22.5f * (k + 1);
           const Side foot = k % 2 ? R : L;
           const Eigen::Vector2f root = centre + turned(h, -0.8f, 0);
           const Eigen::Vector2f at = place(foot, root, h, foot == L ? 0.03f : -0.03f, 0.05f);
           steps.push_back({float(k), k + 1.0f, foot, at.x(), at.y(), true, 0.06f, 0, 0, 22.5f});
         }
         footwork(p, steps, 4);
         p.layer(0.2f)
             .key(0, [](Pose& q) { q.arm(L, -10, 30, -20, 30).arm(R, -50, 10, 0, 20).head(0, 25, 0).torso(-3, 10, 4); })
             .key(2, [](Pose& q) { q.arm(L, 10, 20, -30, 25).head(-8, 30, 0); })
             .key(4, [](Pose& q) { q.arm(L, -10, 30, -20, 30).head(0, 25, 0); });
       }},
      {"crossover_travel", 4, {0.6f, 0.5f, 0.6f, 0, 0.7f, 0.2f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.24f, 0}, {1, 2, R, 0.3f, 0.1f, true, 0.07f, 0, 0.05f},
                      {2, 3, L, 0.5f, 0}, {3, 4, R, 0.56f, 0.1f, true, 0.07f, 0, 0.05f}},
                  6);
         p.layer(0.15f)
             .key(0)
             .key(1, [](Pose& q) { q.torso(0, 15, 0).arm(L, -10, 20, -20, 40).arm(R, -40, 50, 0, 80); })
             .key(2, [](Pose& q) { q.torso(0, -5, 0).arm(B, -60, 20, 0, 30); })
             .key(3, [](Pose& q) { q.torso(0, 15, 0).arm(L, -10, 20, -20, 40).arm(R, -40, 50, 0, 80); })
             .key(4, [](Pose& q) { q.torso(0, 0, 0).arm(B, -72, 8, 0, 12); });
       }},
      {"shuffle_travel", 2, {1, 0.4f, 0.3f, 0, 0.2f, 0}, kBig | kDouble,
       [](Phrase& p, const Params& a) {
         p.base().level(24);
         const float d = dir_of(a, 90);
         const Eigen::Vector2f a1 = turned(d, 0.02f, 0.14f), a2 = turned(d, -0.02f, 0.12f), a3 = turned(d, 0.02f, 0.3f),
                               a4 = turned(d, -0.02f, 0.26f);
         footwork(p, {{0, 0.5f, L, a1.x(), a1.y(), true, 0.06f}, {0.5f, 1, R, a2.x(), a2.y(), true, 0.06f, 20},
                      {1, 1.5f, L, a3.x(), a3.y(), true, 0.06f}, {1.5f, 2, R, a4.x(), a4.y(), true, 0.06f, 20}},
                  4);
         every_beat(p, 0, [](Pose& q) { q.head(12, 0, 0).torso(6, 0, 0); }, 0.1f);
         p.layer(0.15f)
             .key(0, [](Pose& q) { q.arm(B, -45, 35, 0, 80); })
             .key(1, [](Pose& q) { q.arm(L, -20, 20, -30, 100).arm(R, -50, 50, 0, 90).wrist(B, 20, 0, 30); })
             .close();
       },
       {0}},
      {"glide_walk", 4, {0.1f, 0, 0.2f, 0.7f, 0.2f, 1}, kBig | kHalf,
       [](Phrase& p, const Params& a) {
         footwork(p, walk(dir_of(a, 0), 0.36f, 2, 0, 2, 0.04f, L, 0.0f, 8, [](Pose& q) { q.level(20); }), 3);
         p.layer(0.4f)
             .key(0, [](Pose& q) { q.arm(L, -20, 40, -20, 20).arm(R, -40, -10, 0, 20).wrist(L, -20, 0, 40); })
             .key(2, [](Pose& q) { q.arm(R, -20, 40, -20, 20).arm(L, -40, -10, 0, 20).wrist(R, -20, 0, 40).wrist(L, 10, 0, 0).head(-8, 10, 0); })
             .key(4, [](Pose& q) { q.arm(L, -20, 40, -20, 20).arm(R, -40, -10, 0, 20).wrist(L, -20, 0, 40).wrist(R, 0, 0, 0).head(0, 0, 0); });
       },
       {135, 180}},
      {"bounce_walk", 4, {0.9f, 0.8f, 0.6f, 0, 0.4f, 0}, kBig | kHalf | kLow,
       [](Phrase& p, const Params& a) {
         footwork(p, walk(dir_of(a, 0), 0.24f, 4, 0, 1, 0.08f), 4);
         every_beat(p, 0.5f, [](Pose& q) { q.level(30).torso(6, 0, 0); });
         arm_swing(p, L, 30, 70, 0.1f);
       },
       {90, 180}},
      {"running_man_travel", 2, {1, 0.8f, 0.4f, 0, 0, 0}, kBig | kDouble,
       [](Phrase& p, const Params&) {
         p.base().level(20);
         footwork(p, {{0, 0.5f, L, 0.02f, 0.2f, false, 0.36f, 20, 0, 0, [](Pose& q) { q.lift(L, 0.3f, 20); }},
                      {0, 0.5f, R, -0.02f, -0.04f, false, 0.03f},
                      {0.5f, 1, L, 0.02f, 0.26f, true, 0.02f},
                      {0.5f, 1, R, -0.02f, 0.36f, false, 0.36f, 20, 0, 0, [](Pose& q) { q.lift(R, 0.3f, 20); }},
                      {1, 1.5f, L, 0.02f, 0.22f, false, 0.03f},
                      {1.5f, 2, R, -0.02f, 0.5f, true, 0.06f}},
                  3);
         arm_swing(p, L, 45, 90, 0.1f);
       }},
      {"side_cross_walk", 4, {0.4f, 0.3f, 0.4f, 0.3f, 0.6f, 0.6f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         footwork(p, {{0, 1, L, 0.26f, 0}, {1, 2, R, 0.24f, -0.06f, true, 0.05f, 0, -0.12f},
                      {2, 3, L, 0.5f, 0}, {3, 4, R, 0.48f, -0.06f, true, 0.05f, 0, -0.12f}},
                  5);
         p.layer(0.2f)
             .key(0, [](Pose& q) { q.arm(B, -20, 10, -20, 30); })
             .key(1, [](Pose& q) { q.arm(L, 10, 0, -30, 20).head(0, 25, 0).torso(-4, 8, 4); })
             .key(2, [](Pose& q) { q.arm(B, -20, 10, -20, 30).head(0, 0, 0).torso(0, 0, 0); })
             .key(3, [](Pose& q) { q.arm(L, 10, 0, -30, 20).head(0, 25, 0).torso(-4, 8, 4); })
             .key(4, [](Pose& q) { q.arm(B, -20, 10, -20, 30).head(0, 0, 0).torso(0, 0, 0); });
       }},
      {"step_and_point", 4, {0.6f, 0.6f, 0.8f, 0, 0.4f, 0.3f}, kBig | kHalf,
       [](Phrase& p, const Params& a) {
         const float d = dir_of(a, 0);
         const Eigen::Vector2f s1 = turned(d, 0.02f, 0.3f), s2 = turned(d, 0.22f, 0.36f), s3 = turned(d, -0.02f, 0.6f),
                               s4 = turned(d, -0.22f, 0.66f);
         footwork(p, {{0, 1, L, s1.x(), s1.y()}, {1, 2, R, s2.x() - 0.24f, s2.y(), false, 0.05f, 30},
                      {2, 3, R, s3.x(), s3.y()}, {3, 4, L, s4.x() + 0.24f, s4.y(), false, 0.05f, 30}});
         p.layer(0.12f)
             .key(0)
             .key(2, [](Pose& q) { q.arm(R, 20, 40, -10, 5).arm(L, -60, 20, 0, 60).head(0, -20, 0).torso(0, -10, 0); })
             .key(4, [](Pose& q) { q.arm(L, 20, 40, -10, 5).arm(R, -60, 20, 0, 60).head(0, 20, 0).torso(0, 10, 0); });
       }},
  };
}

}  // namespace dancenet::synth::authored
