// Authored turns: the body's heading turns through the phrase (left, positive; the mirror
// image turns right): quarter and half pivots, full and multiple spins, chaînés, waltz and
// salsa turns, pirouettes. The heading is a channel of its own, unbounded, so a 540° turn
// interpolates continuously; stepped turns place each foot where the turned body stands.
#include "authored_phrase.hpp"

#include "dancenet/motion/skeleton.hpp"

namespace dancenet::synth::authored {
namespace {

const Eigen::Vector2f kOrigin(0, 0);

// foot() coordinates of the point under the pelvis for `foot` (its rest place is beside it).
Eigen::Vector2f centre(Side foot) {
  const auto& off = motion::smpl_skeleton().offsets;
  const int hip = foot == R ? kRHip : kLHip;
  return {-(off[hip] + off[hip + 3] + off[hip + 6]).x(), 0};
}

// A spin on one foot by `degrees` from phase t0 to t1: the standing foot moves under the
// pelvis and rises (`toe` degrees) while the other is drawn up `passe` m beside its knee
// and turned out (`free_z` m ahead of its rest place: negative, behind, an attitude); before
// t0 a plié, after t1 the free foot comes down beside the other.
Layer& spin(Phrase& p, Side stand, float degrees, float t0, float t1, float passe = 0.3f, float toe = 25,
            float turnout = 35, float free_z = 0.04f) {
  const Side free = stand == L ? R : L;
  const Eigen::Vector2f c = centre(stand);
  // Tension: the spin slows into its last key instead of overshooting it.
  Layer& legs = p.layer().tension(0.5f);
  legs.key(0);
  const float prep = std::max(0.0f, t0 - 0.5f);
  if (prep > 0) legs.key(prep);
  legs.key(t0, [&](Pose& q) { q.level(32).foot(stand, c.x(), c.y()).foot(free, 0, 0, 0.0f).sway(stand == L ? 5 : -5); });
  const int quarters = std::max(2, int(std::abs(degrees) / 90 + 0.5f));
  for (int k = 1; k <= quarters; ++k) {
    const float u = float(k) / quarters, h = degrees * u, t = t0 + u * (t1 - t0);
    const Eigen::Vector2f f = place(free, kOrigin, h, 0, k == quarters ? 0 : free_z);
    legs.key(t, [&](Pose& q) {
      const bool down = k == quarters;
      q.heading(h).level(down ? 25 : 3).foot(stand, c.x(), c.y(), 0, down ? 0 : toe).foot(free, f.x(), f.y(), down ? 0 : passe, down ? 0 : 30, down ? 8 : turnout).sway(0);
    });
  }
  if (t1 < p.beats()) {
    const Eigen::Vector2f s = place(stand, kOrigin, degrees), f = place(free, kOrigin, degrees);
    legs.key(p.beats(), [&](Pose& q) { q.level(15).foot(stand, s.x(), s.y()).foot(free, f.x(), f.y()); });
  }
  return legs;
}

// Steps that turn: each foot lands where it stands in the body turned by then, the body
// travelling `travel` m in direction `dir` in all; `turns[k]` degrees during step k.
std::vector<Step> turning_steps(const std::vector<float>& turns, float t0, float dt, float dir = 90, float travel = 0,
                                Side first = L, float lift = 0.05f) {
  std::vector<Step> steps;
  float h = 0;
  for (size_t k = 0; k < turns.size(); ++k) {
    h += turns[k];
    const Side foot = (k % 2 == 0) == (first == L) ? L : R;
    const Eigen::Vector2f root = travel * float(k + 1) / turns.size() * direction(dir);
    const Eigen::Vector2f at = place(foot, root, h);
    steps.push_back({t0 + k * dt, t0 + (k + 1) * dt, foot, at.x(), at.y(), true, lift, 0, 0, turns[k]});
  }
  return steps;
}

// Arms drawn in during a turn (first position, forearms in front), opened at the ends.
void turn_arms(Phrase& p, float t0, float t1, float lag = 0.1f) {
  Layer& arms = p.layer(lag);
  arms.key(0);
  if (t0 > 0.25f) arms.key(t0 - 0.25f, [](Pose& q) { q.arm(L, 0, 30, -20, 30).arm(R, -20, 20, -20, 40); });
  arms.key(0.5f * (t0 + t1), [](Pose& q) { q.arm(B, -30, 60, -20, 100).wrist(B, 0, 0, 0).head(-5, 0, 0); });
  if (t1 + 0.25f <= p.beats()) arms.key(std::min(float(p.beats()), t1 + 0.25f), [](Pose& q) { q.arm(B, -10, 10, -20, 20).head(0, 0, 0); });
}

void salsa_arms(Pose& q) { q.arm(B, -35, 30, -10, 95).wrist(B, 10, 0, 30); }

}  // namespace

std::vector<BaseMove> turn_moves() {
  return {
      {"quarter_turn", 2, {0.6f, 0.6f, 0.7f, 0.4f, 0.6f, 0.5f}, kBig | kHalf | kLow,
       [](Phrase& p, const Params&) {
         footwork(p, turning_steps({45, 45}, 0, 1), 5);
         arm_swing(p, L, 25, 40);
       }},
      {"half_turn", 2, {0.6f, 0.6f, 0.7f, 0.3f, 0.6f, 0.5f}, kBig | kHalf | kLow,
       [](Phrase& p, const Params&) {
         footwork(p, turning_steps({60, 120}, 0, 1), 5);
         turn_arms(p, 1, 2);
       }},
      {"pivot_turn", 2, {0.7f, 0.6f, 0.8f, 0, 0.6f, 0.3f}, kBig | kDouble | kLow,
       [](Phrase& p, const Params&) {
         const Eigen::Vector2f fwd(0.02f, 0.28f);
         footwork(p, {{0, 1, L, fwd.x(), fwd.y()},
                      {1, 2, R, place(R, {0.0f, 0.32f}, 180).x(), place(R, {0.0f, 0.32f}, 180).y(), true, 0.04f, 0, 0, 180}},
                  4);
         p.layer(0.1f).key(0).key(1, [](Pose& q) { q.arm(B, -40, 40, -10, 80).torso(4, -15, 0); }).key(2, [](Pose& q) { q.arm(B, -20, 0, -20, 30).torso(0, 0, 0); });
       }},
      {"double_pivot", 4, {0.7f, 0.5f, 0.8f, 0, 0.6f, 0.3f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         const Eigen::Vector2f r1(0.0f, 0.3f), r2(0.0f, 0.0f);
         footwork(p, {{0, 1, L, 0.02f, 0.28f},
                      {1, 2, R, place(R, r1, 180).x(), place(R, r1, 180).y(), true, 0.04f, 0, 0, 180},
                      {2, 3, L, place(L, r2, 180, 0, 0).x(), place(L, r2, 180).y()},
                      {3, 4, R, place(R, r2, 360).x(), place(R, r2, 360).y(), true, 0.04f, 0, 0, 180}},
                  4);
         p.layer(0.1f).key(0).key(1, [](Pose& q) { q.arm(B, -40, 40, -10, 80); }).key(2, [](Pose& q) { q.arm(B, -20, 0, -20, 30); }).key(3, [](Pose& q) { q.arm(B, -40, 40, -10, 80); }).close();
       }},
      {"three_step_turn", 4, {0.7f, 0.6f, 0.8f, 0.3f, 0.7f, 0.6f}, kBig | kHalf | kLow,
       [](Phrase& p, const Params& a) {
         const float d = a.dir < 0 ? 90 : a.dir;
         std::vector<Step> s = turning_steps({180, 180, 0}, 0, 1, d, 0.6f);
         const Eigen::Vector2f touch = place(R, 0.6f * direction(d), 360, 0.04f, 0);
         s.push_back({3, 4, R, touch.x(), touch.y(), false, 0.04f, 25});
         footwork(p, s, 4);
         turn_arms(p, 0.3f, 2);
       },
       {0}},
      {"chaine_turns", 4, {0.4f, 0.3f, 0.5f, 0.5f, 0.6f, 0.8f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         p.base().lift(B, 0, 20).level(5);
         footwork(p, turning_steps({180, 180, 180, 180}, 0, 1, 90, 0.8f, L, 0.03f), 0);
         p.layer(0.1f)
             .key(0, [](Pose& q) { q.arm(B, -25, 60, -20, 70).head(0, 20, 0); })
             .key(2, [](Pose& q) { q.arm(B, -15, 65, -20, 60).head(-5, 10, 0); })
             .key(4, [](Pose& q) { q.arm(B, 0, 20, -20, 20).head(-10, 0, 0); });
       }},
      {"spin", 2, {0.8f, 0.8f, 0.6f, 0, 0.5f, 0.3f}, kBig | kHalf | kLow,
       [](Phrase& p, const Params&) {
         spin(p, L, 360, 0.5f, 1.5f, 0.2f, 20, 15);
         turn_arms(p, 0.5f, 1.5f);
       }},
      {"pirouette", 4, {0.1f, 0.1f, 0.2f, 0.5f, 0.4f, 1}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         spin(p, L, 360, 1.5f, 2.5f, 0.34f, 30, 45);
         p.layer(0.05f)
             .key(0)
             .key(1, [](Pose& q) { q.arm(L, 0, 60, -20, 40).arm(R, 0, -5, -20, 15).head(0, 0, 0); })
             .key(2, [](Pose& q) { q.arm(B, -20, 70, -20, 90).head(-5, 0, 0); })
             .key(3, [](Pose& q) { q.arm(B, 10, 10, -20, 20).head(-10, 0, 0); })
             .key(4, [](Pose& q) { q.arm(B, -60, 15, -10, 20).head(0, 0, 0); });
       }},
      {"double_pirouette", 4, {0.1f, 0.1f, 0.2f, 0.3f, 0.3f, 0.9f}, kBig,
       [](Phrase& p, const Params&) {
         p.max_bpm(140);
         spin(p, L, 720, 1, 2.75f, 0.34f, 30, 45);
         p.layer(0.05f)
             .key(0)
             .key(0.75f, [](Pose& q) { q.arm(L, 0, 60, -20, 40).arm(R, 0, -5, -20, 15); })
             .key(1.75f, [](Pose& q) { q.arm(B, -20, 70, -20, 90).head(-5, 0, 0); })
             .key(3, [](Pose& q) { q.arm(B, 20, 10, -20, 20).head(-10, 0, 0); })
             .key(4, [](Pose& q) { q.arm(B, -60, 15, -10, 20).head(0, 0, 0); });
       }},
      {"turn_540", 4, {0.6f, 0.7f, 0.5f, 0, 0.4f, 0.4f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         spin(p, L, 540, 1, 2.5f, 0.22f, 25, 20);
         turn_arms(p, 1, 2.5f);
       }},
      {"soutenu", 2, {0.3f, 0.2f, 0.4f, 0.6f, 0.4f, 0.9f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         // Cross the right foot over in front, rise on both feet and unwind a full turn.
         const Eigen::Vector2f cross(0.12f, 0.1f), uncross(-0.02f, 0.02f);
         Layer& legs = p.layer();
         legs.key(0)
             .key(0.5f, [&](Pose& q) { q.foot(R, cross.x(), cross.y(), 0, 20).foot(L, 0.02f, 0, 0, 20).level(4).heading(0); })
             .key(1, [&](Pose& q) {
               const Eigen::Vector2f r = place(R, kOrigin, 180, 0.16f, 0.1f), l = place(L, kOrigin, 180, -0.1f, 0);
               q.heading(180).foot(R, r.x(), r.y(), 0, 25).foot(L, l.x(), l.y(), 0, 25);
             })
             .key(1.5f, [&](Pose& q) {
               const Eigen::Vector2f r = place(R, kOrigin, 360, uncross.x(), uncross.y()), l = place(L, kOrigin, 360);
               q.heading(360).foot(R, r.x(), r.y(), 0, 20).foot(L, l.x(), l.y(), 0, 20);
             })
             .key(2, [&](Pose& q) { q.level(15).lift(B, 0, 0); });
         p.layer(0.1f)
             .key(0)
             .key(0.5f, [](Pose& q) { q.arm(B, 40, 30, -20, 30).head(-10, 0, 0); })
             .key(1.5f, [](Pose& q) { q.arm(B, 60, 20, -20, 20).head(-15, 0, 0); })
             .key(2, [](Pose& q) { q.arm(B, 0, 0, -20, 10).head(0, 0, 0); });
       }},
      {"waltz_turn", 6, {0, 0, 0, 1, 0.2f, 0.6f}, kBig,
       [](Phrase& p, const Params&) {
         std::vector<Step> s = turning_steps({60, 60, 60, 60, 60, 60}, 0, 1, 30, 0.5f, L, 0.04f);
         for (size_t k = 0; k < s.size(); ++k)
           s[k].edit = k % 3 == 0 ? std::function<void(Pose&)>([](Pose& q) { q.level(24).lift(B, 0, 0); })
                                  : std::function<void(Pose&)>([](Pose& q) { q.level(6).lift(B, 0, 15); });
         footwork(p, s, 3);
         p.layer(0.2f)
             .key(0, [](Pose& q) { q.arm(L, 20, 45, -20, 70).arm(R, 0, 40, -10, 60).head(-5, 25, 0); })
             .key(3, [](Pose& q) { q.torso(-5, 0, 8).head(-10, 35, 6); })
             .key(6, [](Pose& q) { q.torso(-2, 0, 0).head(-5, 25, 0); });
       }},
      {"waltz_spin_turn", 3, {0, 0, 0, 1, 0, 0.5f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         footwork(p, turning_steps({90, 90, 0}, 0, 1, 0, 0.3f, L, 0.04f), 3);
         p.layer(0.2f)
             .key(0, [](Pose& q) { q.arm(L, 20, 45, -20, 70).arm(R, 0, 40, -10, 60).head(-5, 25, 0); })
             .key(1.5f, [](Pose& q) { q.torso(-6, 0, 8).head(-10, 35, 8); })
             .key(3, [](Pose& q) { q.torso(-2, 0, 0).head(-5, 25, 0); });
       }},
      {"salsa_spot_turn", 4, {0, 0.1f, 0.1f, 0, 1, 0.2f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         std::vector<Step> s = {{0, 1, L, -0.1f, 0.14f, true, 0.05f, 0, 0.05f}};
         for (const Step& t : turning_steps({180, 180}, 1, 1, 0, 0, R, 0.04f)) s.push_back(t);
         footwork(p, s, 8);
         p.layer(0.1f)
             .key(0, salsa_arms)
             .key(1, [](Pose& q) { q.arm(R, 60, 20, -30, 60).wrist(R, -20, 0, 50).arm(L, -30, 40, -10, 95); })
             .key(2.5f, [](Pose& q) { q.arm(R, 75, 10, -30, 50).head(0, 0, 0); })
             .key(4, salsa_arms);
       }},
      {"salsa_inside_turn", 4, {0, 0, 0, 0, 1, 0.1f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         std::vector<Step> s = {{0, 1, L, 0.02f, 0.2f}};
         for (const Step& t : turning_steps({200, 160}, 1, 1, 0, 0.1f, R, 0.04f)) s.push_back(t);
         footwork(p, s, 8);
         p.layer(0.1f)
             .key(0, salsa_arms)
             .key(1, [](Pose& q) { q.arm(L, 70, 10, -30, 60).wrist(L, -30, 0, 50); })
             .key(3, [](Pose& q) { q.arm(L, 60, 20, -30, 70); })
             .key(4, salsa_arms);
       }},
      {"paddle_turn", 4, {0.5f, 0.5f, 0.6f, 0, 0.8f, 0.3f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         // The right foot pivots on the spot while the left pushes round: four quarter turns.
         std::vector<Step> s;
         for (int k = 0; k < 4; ++k) {
           const float h = 90.0f * (k + 1);
           const Eigen::Vector2f l = place(L, kOrigin, h, 0.12f, 0.04f), r = place(R, kOrigin, h);
           s.push_back({float(k), k + 0.5f, L, l.x(), l.y(), true, 0.05f, 20, 0, 90});
           s.push_back({k + 0.5f, k + 1.0f, R, r.x(), r.y(), true, 0.02f});
         }
         footwork(p, s, 4);
         p.layer(0.15f).key(0).key(1, [](Pose& q) { q.arm(L, -10, 20, -30, 60).arm(R, -40, 40, 0, 90).torso(4, 0, 6).head(0, 15, 0); }).key(4, [](Pose& q) { q.arm(B, -60, 15, 0, 30).torso(0, 0, 0).head(0, 0, 0); });
       }},
      {"low_spin", 2, {0.6f, 1, 0.3f, 0, 0.2f, 0}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         p.base().level(40).foot(L, 0.1f, 0).foot(R, -0.1f, 0);
         spin(p, L, 360, 0.5f, 1.5f, 0.15f, 10, 10);
         p.layer(0.1f).key(0, [](Pose& q) { q.torso(20, 0, 0); }).key(1, [](Pose& q) { q.arm(B, -30, 60, -30, 110).torso(25, 0, 0).head(10, 0, 0); }).key(2, [](Pose& q) { q.torso(10, 0, 0).arm(B, -50, 10, -10, 40); });
       }},
      {"pencil_turn", 2, {0.4f, 0.4f, 0.6f, 0.3f, 0.5f, 0.7f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         spin(p, L, 360, 0.5f, 1.5f, 0.06f, 30, 0);
         p.layer(0.05f).tension(0.5f).key(0).key(0.5f, [](Pose& q) { q.arm(B, 75, 10, -20, 10).head(-10, 0, 0); }).key(1.5f, [](Pose& q) { q.arm(B, 78, 10, -20, 8); }).key(2, [](Pose& q) { q.arm(B, -60, 10, 0, 20).head(0, 0, 0); });
       }},
      {"pique_turn", 2, {0.2f, 0.2f, 0.3f, 0.4f, 0.3f, 0.9f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         // Step out onto a straight leg on the toes and turn over it in passé.
         Layer& legs = p.layer();
         const Eigen::Vector2f out(0.2f, 0.04f);
         legs.key(0)
             .key(0.5f, [&](Pose& q) { q.level(30).foot(L, out.x(), out.y(), 0.05f, 20).root(0.05f, 0); })
             .key(1, [&](Pose& q) {
               const Eigen::Vector2f r = place(R, {0.2f, 0}, 180, 0, 0.04f);
               q.level(2).foot(L, out.x() - 0.087f, out.y(), 0, 30).root(0.2f, 0).heading(180).foot(R, r.x(), r.y(), 0.34f, 30, 45);
             })
             .key(1.5f, [&](Pose& q) {
               const Eigen::Vector2f r = place(R, {0.2f, 0}, 360, 0, 0.04f);
               q.heading(360).foot(R, r.x(), r.y(), 0.3f, 30, 45);
             })
             .key(2, [&](Pose& q) {
               const Eigen::Vector2f r = place(R, {0.2f, 0}, 360), l = place(L, {0.2f, 0}, 360);
               q.level(18).foot(R, r.x(), r.y()).foot(L, l.x(), l.y());
             });
         turn_arms(p, 0.75f, 1.5f);
       }},
      {"fouette", 4, {0.1f, 0.1f, 0.2f, 0.3f, 0.2f, 0.8f}, kBig,
       [](Phrase& p, const Params&) {
         spin(p, L, 360, 2, 3, 0.34f, 30, 45);
         // The free leg whips out to the side before the turn (on its own layer, over the spin's).
         p.layer().key(0).key(1).key(1.5f, [](Pose& q) { q.leg(R, 30, 30, 0, 5, 15); }).key(2, [&p](Pose& q) { q = p.stance(); });
         p.layer(0.05f)
             .key(0)
             .key(1.5f, [](Pose& q) { q.arm(B, 0, 0, -20, 15).head(-5, 0, 0); })
             .key(2.5f, [](Pose& q) { q.arm(B, -20, 70, -20, 90); })
             .key(4, [](Pose& q) { q.arm(B, -60, 15, -10, 20).head(0, 0, 0); });
       }},
      {"unwind", 2, {0.6f, 0.9f, 0.4f, 0, 0.3f, 0.2f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         // Feet crossed, the right behind the left, unwinding a full turn to the left.
         Layer& legs = p.layer();
         legs.key(0)
             .key(0.5f, [](Pose& q) { q.foot(L, -0.12f, 0.04f, 0, 10).level(20).sway(-3); })
             .key(1, [](Pose& q) {
               const Eigen::Vector2f l = place(L, kOrigin, 180, -0.1f, 0.02f), r = place(R, kOrigin, 180, 0.1f, 0.02f);
               q.heading(180).foot(L, l.x(), l.y(), 0, 20).foot(R, r.x(), r.y(), 0, 20).level(10);
             })
             .key(1.5f, [](Pose& q) {
               const Eigen::Vector2f l = place(L, kOrigin, 360), r = place(R, kOrigin, 360);
               q.heading(360).foot(L, l.x(), l.y(), 0, 5).foot(R, r.x(), r.y(), 0, 5).level(18).sway(0);
             })
             .key(2, [](Pose& q) { q.level(25).lift(B, 0, 0); });
         p.layer(0.15f)
             .key(0)
             .key(0.5f, [](Pose& q) { q.arm(B, -40, 50, -20, 100).torso(5, -20, 0).head(0, -30, 0); })
             .key(1.5f, [](Pose& q) { q.arm(B, -20, 0, -20, 40).torso(0, 5, 0).head(0, 10, 0); })
             .key(2, [](Pose& q) { q.arm(B, -50, 30, 0, 70).torso(8, 0, 0).head(5, 0, 0); });
       }},
      {"barrel_turn", 4, {0.3f, 0.2f, 0.4f, 0.4f, 0.4f, 0.8f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         footwork(p, turning_steps({120, 120, 120}, 0.5f, 1, 90, 0.3f, L, 0.05f), 4);
         p.layer(0.1f)
             .key(0)
             .key(1, [](Pose& q) { q.arm(L, 60, -10, -20, 20).arm(R, -20, 30, -10, 30).torso(-5, 0, 10); })
             .key(2, [](Pose& q) { q.arm(L, 20, 30, -20, 20).arm(R, 40, -10, -20, 20).torso(-5, 0, -5); })
             .key(3, [](Pose& q) { q.arm(B, 70, 10, -20, 20).torso(-10, 0, 0).head(-15, 0, 0); })
             .key(4, [](Pose& q) { q.arm(B, -60, 15, 0, 20).torso(0, 0, 0).head(0, 0, 0); });
       }},
      {"walk_around", 4, {0.4f, 0.4f, 0.5f, 0.4f, 0.6f, 0.8f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         footwork(p, turning_steps({90, 90, 90, 90}, 0, 1, 0, 0, L, 0.06f), 4);
         p.layer(0.2f)
             .key(0)
             .key(1, [](Pose& q) { q.arm(L, 10, -10, -30, 30).arm(R, -40, 30, 0, 60).head(0, 30, 0); })
             .key(3, [](Pose& q) { q.arm(L, 20, -10, -30, 20).head(-5, 35, 0); })
             .key(4, [](Pose& q) { q.arm(B, -72, 8, 0, 12).head(0, 0, 0); });
       }},
      {"half_spin", 2, {0.8f, 0.7f, 0.7f, 0, 0.5f, 0.2f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         spin(p, L, 180, 0.25f, 1.25f, 0.12f, 15, 10);
         turn_arms(p, 0.5f, 1.5f);
       }},
      {"corkscrew", 4, {0.5f, 0.8f, 0.4f, 0, 0.3f, 0.6f}, kBig,
       [](Phrase& p, const Params&) {
         // Spiral down a half turn, then up the other half.
         Layer& legs = p.layer();
         legs.key(0)
             .key(1, [](Pose& q) {
               const Eigen::Vector2f l = place(L, kOrigin, 90, -0.06f, 0), r = place(R, kOrigin, 90, 0.06f, 0);
               q.heading(90).level(55).foot(L, l.x(), l.y(), 0, 15).foot(R, r.x(), r.y(), 0, 15);
             })
             .key(2, [](Pose& q) {
               const Eigen::Vector2f l = place(L, kOrigin, 200, -0.04f, 0), r = place(R, kOrigin, 200, 0.04f, 0);
               q.heading(200).level(60).foot(L, l.x(), l.y(), 0, 20).foot(R, r.x(), r.y(), 0, 20);
             })
             .key(3, [](Pose& q) {
               const Eigen::Vector2f l = place(L, kOrigin, 300), r = place(R, kOrigin, 300);
               q.heading(300).level(25).foot(L, l.x(), l.y(), 0, 10).foot(R, r.x(), r.y(), 0, 10);
             })
             .key(4, [](Pose& q) {
               const Eigen::Vector2f l = place(L, kOrigin, 360), r = place(R, kOrigin, 360);
               q.heading(360).level(8).foot(L, l.x(), l.y(), 0, 0).foot(R, r.x(), r.y(), 0, 0);
             });
         p.layer(0.2f)
             .key(0)
             .key(1.5f, [](Pose& q) { q.torso(25, 10, 0).arm(B, -30, 60, -30, 90).head(10, 0, 0); })
             .key(3, [](Pose& q) { q.torso(0, 0, 0).arm(L, 40, 20, -20, 30).arm(R, 10, 10, -20, 30).head(-10, 10, 0); })
             .key(4, [](Pose& q) { q.arm(L, 75, 10, -20, 10).arm(R, -40, 10, 0, 20).head(-15, 10, 0); });
       }},
      {"attitude_turn", 2, {0.1f, 0.1f, 0.2f, 0.4f, 0.2f, 0.9f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         spin(p, L, 360, 0.5f, 1.5f, 0.3f, 30, 40, -0.3f);
         p.layer(0.05f)
             .key(0)
             .key(0.5f, [](Pose& q) { q.arm(L, 70, 10, -20, 20).arm(R, 10, 30, -20, 20); })
             .key(1.5f, [](Pose& q) { q.arm(L, 68, 10, -20, 15).arm(R, 0, 20, -20, 20).head(-10, 0, 0); })
             .key(2, [](Pose& q) { q.arm(B, -60, 10, 0, 20).head(0, 0, 0); });
       }},
      {"spiral_turn", 4, {0.1f, 0.1f, 0.3f, 0.5f, 0.3f, 1}, kBig,
       [](Phrase& p, const Params&) {
         footwork(p, turning_steps({90, 90, 90, 90}, 0, 1, 0, 0, L, 0.04f), 3);
         p.layer(0.25f)
             .key(0, [](Pose& q) { q.arm(B, -60, 20, -10, 30).torso(10, 0, 0); })
             .key(1, [](Pose& q) { q.arm(B, -20, 40, -20, 30).torso(5, 0, 0).wrist(B, 20, 0, 40); })
             .key(2, [](Pose& q) { q.arm(B, 20, 30, -20, 25).torso(0, 0, 0).wrist(B, -20, 0, 60); })
             .key(3, [](Pose& q) { q.arm(B, 60, 20, -20, 20).torso(-8, 0, 0).head(-15, 0, 0).wrist(B, 10, 0, 20); })
             .key(4, [](Pose& q) { q.arm(B, 80, 10, -20, 10).torso(-10, 0, 0).head(-20, 0, 0).wrist(B, 0, 0, 0); });
       }},
      {"tornado", 4, {0.6f, 0.9f, 0.4f, 0, 0.2f, 0}, kBig,
       [](Phrase& p, const Params&) {
         p.max_bpm(140);
         p.base().level(30);
         spin(p, L, 720, 0.75f, 3, 0.18f, 15, 15);
         p.layer(0.1f)
             .key(0, [](Pose& q) { q.torso(15, 0, 0); })
             .key(0.75f, [](Pose& q) { q.arm(B, -40, 50, -30, 110).torso(15, 20, 0); })
             .key(2, [](Pose& q) { q.arm(B, 40, 20, -20, 30).torso(-5, 0, 0).head(-10, 0, 0); })
             .key(3, [](Pose& q) { q.arm(B, 70, 10, -20, 20).torso(-8, 0, 0); })
             .key(4, [](Pose& q) { q.arm(B, -50, 20, 0, 40).torso(5, 0, 0).head(0, 0, 0); });
       }},
      {"turn_and_hit", 2, {0.9f, 0.9f, 0.8f, 0, 0.4f, 0.2f}, kBig | kLow,
       [](Phrase& p, const Params&) {
         p.accent();
         spin(p, L, 360, 0.25f, 1.25f, 0.2f, 20, 15);
         p.layer(0.05f)
             .key(0)
             .key(0.75f, [](Pose& q) { q.arm(B, -30, 60, -20, 100); })
             .key(1.5f, [](Pose& q) { q.arm(L, 45, 30, -20, 0).arm(R, -30, -10, 0, 90).torso(-5, 0, 8).head(-10, 25, 0); })
             .key(2, [](Pose& q) { q.arm(L, 40, 30, -20, 5).arm(R, -35, -10, 0, 90); });
       }},
      {"heel_turn", 2, {0.5f, 0.6f, 0.5f, 0, 0.5f, 0.3f}, kBig | kHalf | kLow,
       [](Phrase& p, const Params&) {
         // A half turn on both heels, toes up, feet together.
         Layer& legs = p.layer();
         legs.key(0)
             .key(0.5f, [](Pose& q) { q.foot(L, -0.04f, 0, 0, -20).foot(R, 0.04f, 0, 0, -20).level(10); })
             .key(1.5f, [](Pose& q) {
               const Eigen::Vector2f l = place(L, kOrigin, 180, -0.04f), r = place(R, kOrigin, 180, 0.04f);
               q.heading(180).foot(L, l.x(), l.y(), 0, -20).foot(R, r.x(), r.y(), 0, -20);
             })
             .key(2, [](Pose& q) {
               const Eigen::Vector2f l = place(L, kOrigin, 180), r = place(R, kOrigin, 180);
               q.foot(L, l.x(), l.y()).foot(R, r.x(), r.y()).level(20);
             });
         p.layer(0.1f).key(0).key(1, [](Pose& q) { q.arm(B, -20, 0, -30, 40).wrist(B, -30, 0, 50).head(-5, 0, 0); }).key(2, [](Pose& q) { q.arm(B, -55, 30, 0, 80).head(0, 0, 0); });
       }},
      {"lindy_turn", 2, {0.3f, 0.2f, 0.8f, 0.2f, 0.5f, 0.2f}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         spin(p, R, 360, 0.75f, 1.75f, 0.16f, 15, 10);
         p.layer(0.1f)
             .key(0, [](Pose& q) { q.arm(B, -40, 40, -20, 80); })
             .key(1, [](Pose& q) { q.arm(L, 70, 10, -30, 40).arm(R, -40, 20, 0, 80); })
             .key(2, [](Pose& q) { q.arm(L, -10, 20, -20, 30).arm(R, -40, 40, -20, 80); });
       }},
      {"hip_hop_pivot_turn", 4, {0.5f, 1, 0.4f, 0, 0.3f, 0}, kBig | kHalf,
       [](Phrase& p, const Params&) {
         p.base().level(28);
         footwork(p, turning_steps({90, 90, 90, 90}, 0, 1, 0, 0, R, 0.08f), 6);
         every_beat(p, 0, [](Pose& q) { q.head(15, 0, 0).torso(10, 0, 0).collar(B, 8, 0); }, 0.1f);
         p.layer(0.15f).key(0, [](Pose& q) { q.arm(B, -55, 30, -20, 90); }).key(2, [](Pose& q) { q.arm(L, -20, 60, -20, 100).arm(R, -60, -20, 0, 50); }).key(4, [](Pose& q) { q.arm(B, -55, 30, -20, 90); });
       }},
  };
}

}  // namespace dancenet::synth::authored
