// Authored jumps: moves with flights (hops, jumps, tucks, stars, leaps, skips, jump turns and
// ballet petit allegro). Each flight is ballistic (Phrase::flight): the root rises only while
// both feet are off the floor, and the legs plié before take-off and after landing.
#include "authored_phrase.hpp"

namespace dancenet::synth::authored {
namespace {

using Edit = std::function<void(Pose&)>;

// A jump from phase t0 to t1: a plié before, take-off with the toes pointed, `top` at the
// top of the flight, a landing `turn` degrees round and `travel` m away, its plié, and
// standing again by the end. Registers the flight.
Layer& jump(Phrase& p, float t0, float t1, const Edit& top, float turn = 0, Eigen::Vector2f travel = {0, 0},
            float depth = 38) {
  p.flight(t0, t1);
  const float knee = p.stance().level_deg();
  Layer& legs = p.layer();
  legs.key(0).key(t0 - std::min(0.5f, 0.5f * t0), [&](Pose& q) { q.level(depth).lift(B, 0, 0); });
  legs.key(t0, [&](Pose& q) { q.level(4).lift(B, 0, 35); });
  // The feet keep their places in the stance, turned and carried with the body.
  const Eigen::Vector2f sl = p.stance().foot_at(L), sr = p.stance().foot_at(R);
  legs.key(0.5f * (t0 + t1), [&](Pose& q) {
    const Eigen::Vector2f r = 0.5f * travel, l = place(L, r, 0.5f * turn, sl.x(), sl.y()), rr = place(R, r, 0.5f * turn, sr.x(), sr.y());
    q.root(r.x(), r.y()).heading(0.5f * turn).foot(L, l.x(), l.y(), 0.05f, 35).foot(R, rr.x(), rr.y(), 0.05f, 35);
    top(q);
  });
  const Eigen::Vector2f l = place(L, travel, turn, sl.x(), sl.y()), r = place(R, travel, turn, sr.x(), sr.y());
  legs.key(t1, [&](Pose& q) { q.root(travel.x(), travel.y()).heading(turn).level(8).foot(L, l.x(), l.y(), 0, 25).foot(R, r.x(), r.y(), 0, 25); });
  const float absorb = t1 + std::min(0.5f, 0.5f * (p.beats() - t1));
  legs.key(absorb, [&](Pose& q) { q.level(0.85f * depth).lift(B, 0, 0); });
  if (absorb < p.beats()) legs.key(float(p.beats()), [&](Pose& q) { q.level(knee); });
  return legs;
}

// A hop on one foot from t0 to t1, the other foot held up `hold` m (knee lifted); `top`
// changes the pose at the top of the flight.
Layer& hop(Phrase& p, Side on, float t0, float t1, float hold = 0.25f, Eigen::Vector2f travel = {0, 0},
           const Edit& top = {}) {
  p.flight(t0, t1);
  const Side up = on == L ? R : L;
  const Eigen::Vector2f home = p.stance().foot_at(on);
  Layer& legs = p.layer();
  legs.key(0);
  legs.key(t0 - std::min(0.5f, 0.5f * t0), [&](Pose& q) { q.level(30).lift(up, hold, 25).sway(on == L ? 5 : -5); });
  legs.key(t0, [&](Pose& q) { q.level(5).lift(on, 0, 35); });
  legs.key(0.5f * (t0 + t1), [&](Pose& q) {
    q.root(0.5f * travel.x(), 0.5f * travel.y()).lift(on, 0.05f, 35).lift(up, hold + 0.05f, 25);
    if (top) top(q);
  });
  legs.key(t1, [&](Pose& q) { q.root(travel.x(), travel.y()).level(8).foot(on, home.x() + travel.x(), home.y() + travel.y(), 0, 20).lift(up, hold, 25); });
  const float absorb = t1 + std::min(0.5f, 0.5f * (p.beats() - t1));
  legs.key(absorb, [&](Pose& q) { q.level(28).lift(on, 0, 0); });
  if (absorb < p.beats()) {
    const Eigen::Vector2f other = p.stance().foot_at(up) + travel;
    legs.key(float(p.beats()), [&](Pose& q) { q.level(15).foot(up, other.x(), other.y()); });
  }
  return legs;
}

// Arms that swing down in the plié and up through the flight.
void arms_up_in_flight(Phrase& p, float t0, float t1, float elev = 70) {
  Layer& arms = p.layer(0.05f);
  arms.key(0)
      .key(t0 - std::min(0.5f, 0.5f * t0), [](Pose& q) { q.arm(B, -60, -25, 0, 20).torso(15, 0, 0); })
      .key(0.5f * (t0 + t1), [&](Pose& q) { q.arm(B, elev, 20, -20, 15).torso(-5, 0, 0).head(-10, 0, 0); })
      .key(std::min(float(p.beats()), t1 + 0.5f), [](Pose& q) { q.arm(B, -40, 30, 0, 40).torso(10, 0, 0).head(0, 0, 0); });
  if (t1 + 0.5f < p.beats()) arms.key(float(p.beats()), [](Pose& q) { q.arm(B, -72, 8, 0, 12).torso(0, 0, 0); });
}

}  // namespace

std::vector<BaseMove> jump_moves() {
  return {
      {"jump", 2, {0.8f, 0.7f, 1, 0, 0.4f, 0.2f}, kBig | kLow | kSmall,
       [](Phrase& p, const Params&) {
         jump(p, 0.75f, 1.25f, [](Pose&) {});
         arms_up_in_flight(p, 0.75f, 1.25f);
       }},
      {"hop", 2, {0.7f, 0.5f, 0.8f, 0, 0.5f, 0.2f}, kBig | kLow,
       [](Phrase& p, const Params&) {
         hop(p, L, 0.75f, 1.25f);
         p.layer(0.1f).key(0).key(1, [](Pose& q) { q.arm(L, -30, -30, 0, 60).arm(R, -20, 60, 0, 80).torso(-5, 0, 5); }).close();
       }},
      {"tuck_jump", 2, {0.6f, 0.6f, 0.9f, 0, 0.2f, 0}, kBig | kLow,
       [](Phrase& p, const Params&) {
         jump(p, 0.7f, 1.3f, [](Pose& q) { q.lift(B, 0.4f, 30); });
         p.layer(0.05f)
             .key(0)
             .key(0.4f, [](Pose& q) { q.arm(B, -60, -20, 0, 20).torso(15, 0, 0); })
             .key(1, [](Pose& q) { q.arm(B, -20, 60, -20, 90).torso(10, 0, 0); })
             .key(1.6f, [](Pose& q) { q.arm(B, -40, 30, 0, 40).torso(8, 0, 0); })
             .key(2, [](Pose& q) { q.arm(B, -72, 8, 0, 12).torso(0, 0, 0); });
       }},
      {"star_jump", 2, {0.7f, 0.5f, 0.9f, 0, 0.3f, 0.2f}, kBig | kLow,
       [](Phrase& p, const Params&) {
         p.accent();
         jump(p, 0.7f, 1.3f, [](Pose& q) { q.foot(L, 0.28f, 0, 0.1f, 35).foot(R, -0.28f, 0, 0.1f, 35); });
         p.layer(0.05f)
             .key(0)
             .key(0.4f, [](Pose& q) { q.arm(B, -60, 20, 0, 30).torso(12, 0, 0); })
             .key(1, [](Pose& q) { q.arm(B, 50, 0, -20, 5).torso(-8, 0, 0).head(-15, 0, 0).wrist(B, -30, 0, 0); })
             .key(1.7f, [](Pose& q) { q.arm(B, -40, 20, 0, 30).torso(8, 0, 0).head(0, 0, 0).wrist(B, 0, 0, 0); })
             .key(2, [](Pose& q) { q.arm(B, -72, 8, 0, 12).torso(0, 0, 0); });
       }},
      {"jump_half_turn", 2, {0.7f, 0.8f, 0.7f, 0, 0.3f, 0}, kBig | kLow,
       [](Phrase& p, const Params&) {
         jump(p, 0.7f, 1.3f, [](Pose& q) { q.lift(B, 0.12f, 30); }, 180);
         p.layer(0.05f)
             .key(0)
             .key(0.4f, [](Pose& q) { q.arm(B, -40, 40, -20, 80).torso(10, -20, 0); })
             .key(1, [](Pose& q) { q.arm(B, -30, 60, -20, 110).torso(0, 0, 0); })
             .key(2, [](Pose& q) { q.arm(B, -50, 30, 0, 50).torso(6, 0, 0); });
       }},
      {"jump_full_turn", 2, {0.5f, 0.8f, 0.6f, 0, 0.2f, 0}, kBig | kLow,
       [](Phrase& p, const Params&) {
         jump(p, 0.65f, 1.35f, [](Pose& q) { q.lift(B, 0.15f, 30); }, 360);
         p.layer(0.05f)
             .key(0)
             .key(0.4f, [](Pose& q) { q.arm(B, -30, 40, -20, 80).torso(12, -25, 0); })
             .key(1, [](Pose& q) { q.arm(B, -20, 70, -20, 120).torso(0, 0, 0); })
             .key(2, [](Pose& q) { q.arm(B, -50, 30, 0, 50).torso(6, 0, 0); });
       }},
      {"skip", 2, {0.5f, 0.3f, 0.8f, 0, 0.4f, 0.3f}, kBig,
       [](Phrase& p, const Params&) {
         // Step-hop, step-hop, travelling forward: each hop on the foot just stepped on.
         p.flight(0.5f, 0.95f).flight(1.5f, 1.95f);
         Layer& legs = p.layer();
         legs.key(0)
             .key(0.5f, [](Pose& q) { q.foot(L, 0.02f, 0.2f, 0, 30).root(0, 0.18f).foot(R, -0.02f, 0.02f, 0.25f, 20).level(10); })
             .key(0.75f, [](Pose& q) { q.root(0, 0.26f).lift(L, 0.04f, 35).foot(R, -0.02f, 0.28f, 0.3f, 20); })
             .key(1, [](Pose& q) { q.foot(L, 0.02f, 0.34f, 0, 15).root(0, 0.34f).foot(R, -0.02f, 0.4f, 0.2f, 20).level(25); })
             .key(1.5f, [](Pose& q) { q.foot(R, -0.02f, 0.56f, 0, 30).root(0, 0.54f).foot(L, 0.02f, 0.4f, 0.25f, 20).level(10); })
             .key(1.75f, [](Pose& q) { q.root(0, 0.62f).lift(R, 0.04f, 35).foot(L, 0.02f, 0.64f, 0.3f, 20); })
             .key(2, [](Pose& q) { q.foot(R, -0.02f, 0.7f, 0, 15).root(0, 0.7f).foot(L, 0.02f, 0.76f, 0.2f, 20).level(25); });
         arm_swing(p, R, 50, 70, 0.1f);
       }},
      {"pogo", 2, {0.9f, 0.4f, 1, 0, 0.1f, 0}, kBig,
       [](Phrase& p, const Params&) {
         // Two springy jumps on the spot, legs nearly straight.
         p.flight(0.25f, 0.75f).flight(1.25f, 1.75f);
         Layer& legs = p.layer();
         legs.key(0, [](Pose& q) { q.level(20); })
             .key(0.25f, [](Pose& q) { q.level(5).lift(B, 0, 35); })
             .key(0.5f, [](Pose& q) { q.lift(B, 0.06f, 35); })
             .key(0.75f, [](Pose& q) { q.level(8).lift(B, 0, 25); })
             .key(1, [](Pose& q) { q.level(20).lift(B, 0, 0); })
             .key(1.25f, [](Pose& q) { q.level(5).lift(B, 0, 35); })
             .key(1.5f, [](Pose& q) { q.lift(B, 0.06f, 35); })
             .key(1.75f, [](Pose& q) { q.level(8).lift(B, 0, 25); })
             .key(2, [](Pose& q) { q.level(20).lift(B, 0, 0); });
         p.layer(0.1f).key(0, [](Pose& q) { q.arm(B, -55, 20, 0, 90).head(10, 0, 0); }).key(0.5f, [](Pose& q) { q.arm(L, 70, 20, 0, 40).head(-10, 0, 0); }).key(1, [](Pose& q) { q.arm(L, -55, 20, 0, 90).head(10, 0, 0); }).key(1.5f, [](Pose& q) { q.arm(R, 70, 20, 0, 40).head(-10, 0, 0); }).key(2, [](Pose& q) { q.arm(R, -55, 20, 0, 90).head(10, 0, 0); });
       }},
      {"scissor_jump", 2, {0.6f, 0.5f, 0.8f, 0, 0.4f, 0}, kBig | kLow,
       [](Phrase& p, const Params&) {
         jump(p, 0.7f, 1.3f, [](Pose& q) { q.foot(L, 0.02f, 0.3f, 0.15f, 30).foot(R, -0.02f, -0.25f, 0.15f, 35); });
         p.layer(0.05f).key(0).key(1, [](Pose& q) { q.arm(R, 20, 60, -20, 30).arm(L, -30, -30, 0, 30).torso(-4, 0, 0); }).key(2, [](Pose& q) { q.arm(B, -72, 8, 0, 12).torso(0, 0, 0); });
       }},
      {"split_jump", 2, {0.3f, 0.2f, 0.6f, 0, 0.2f, 0.7f}, kBig,
       [](Phrase& p, const Params&) {
         jump(p, 0.65f, 1.35f, [](Pose& q) { q.foot(L, 0.02f, 0.5f, 0.3f, 40).foot(R, -0.02f, -0.48f, 0.3f, 40); });
         p.layer(0.05f).key(0).key(0.35f, [](Pose& q) { q.arm(B, -60, 20, 0, 30).torso(10, 0, 0); }).key(1, [](Pose& q) { q.arm(L, 50, 60, -20, 10).arm(R, 40, -10, -20, 10).torso(-6, 0, 0).head(-15, 0, 0); }).key(2, [](Pose& q) { q.arm(B, -60, 15, 0, 20).torso(0, 0, 0).head(0, 0, 0); });
       }},
      {"jumping_jack", 2, {0.6f, 0.3f, 0.9f, 0, 0.2f, 0}, kBig | kLow,
       [](Phrase& p, const Params&) {
         // Jump out to a wide stance on beat 2, jump back in at the end.
         p.flight(0.3f, 0.75f).flight(1.3f, 1.75f);
         Layer& legs = p.layer();
         legs.key(0, [](Pose& q) { q.level(20); })
             .key(0.3f, [](Pose& q) { q.level(5).lift(B, 0, 30); })
             .key(0.55f, [](Pose& q) { q.foot(L, 0.16f, 0, 0.05f, 30).foot(R, -0.16f, 0, 0.05f, 30); })
             .key(0.75f, [](Pose& q) { q.foot(L, 0.24f, 0, 0, 20).foot(R, -0.24f, 0, 0, 20).level(10); })
             .key(1, [](Pose& q) { q.level(30).lift(B, 0, 0); })
             .key(1.3f, [](Pose& q) { q.level(8).lift(B, 0, 30); })
             .key(1.55f, [](Pose& q) { q.foot(L, 0.1f, 0, 0.05f, 30).foot(R, -0.1f, 0, 0.05f, 30); })
             .key(1.75f, [](Pose& q) { q.foot(L, 0.02f, 0, 0, 20).foot(R, -0.02f, 0, 0, 20).level(10); })
             .key(2, [](Pose& q) { q.level(20).lift(B, 0, 0); });
         p.layer(0.05f)
             .key(0, [](Pose& q) { q.arm(B, -72, 8, -20, 10); })
             .key(0.75f, [](Pose& q) { q.arm(B, 75, 0, -20, 10).wrist(B, -20, 0, 0); })
             .key(1.75f, [](Pose& q) { q.arm(B, -70, 8, -20, 10).wrist(B, 0, 0, 0); })
             .key(2, [](Pose& q) { q.arm(B, -72, 8, -20, 10); });
       }},
      {"side_hops", 2, {0.7f, 0.6f, 0.8f, 0, 0.5f, 0}, kBig | kLow,
       [](Phrase& p, const Params&) {
         p.flight(0.3f, 0.75f).flight(1.3f, 1.75f);
         Layer& legs = p.layer();
         legs.key(0, [](Pose& q) { q.level(22); })
             .key(0.3f, [](Pose& q) { q.level(6).lift(B, 0, 30); })
             .key(0.55f, [](Pose& q) { q.root(0.1f, 0).foot(L, 0.12f, 0, 0.07f, 30).foot(R, 0.08f, 0, 0.07f, 30); })
             .key(0.75f, [](Pose& q) { q.root(0.2f, 0).foot(L, 0.22f, 0, 0, 20).foot(R, 0.18f, 0, 0, 20).level(10); })
             .key(1, [](Pose& q) { q.level(32).lift(B, 0, 0); })
             .key(1.3f, [](Pose& q) { q.level(6).lift(B, 0, 30); })
             .key(1.55f, [](Pose& q) { q.root(0.1f, 0).foot(L, 0.12f, 0, 0.07f, 30).foot(R, 0.08f, 0, 0.07f, 30); })
             .key(1.75f, [](Pose& q) { q.root(0, 0).foot(L, 0.02f, 0, 0, 20).foot(R, -0.02f, 0, 0, 20).level(10); })
             .key(2, [](Pose& q) { q.level(22).lift(B, 0, 0); });
         p.layer(0.1f).key(0, [](Pose& q) { q.arm(B, -45, 35, 0, 80); }).key(0.75f, [](Pose& q) { q.arm(B, -40, 20, -30, 90).torso(5, 0, -8); }).key(1.75f, [](Pose& q) { q.arm(B, -40, 20, -30, 90).torso(5, 0, 8); }).key(2, [](Pose& q) { q.arm(B, -45, 35, 0, 80).torso(0, 0, 0); });
       }},
      {"leap", 2, {0.2f, 0.1f, 0.5f, 0.3f, 0.2f, 0.9f}, kBig,
       [](Phrase& p, const Params&) {
         // A run-up step onto the right foot, a leap forward in a split, landing on the left.
         p.flight(0.7f, 1.35f);
         Layer& legs = p.layer();
         legs.key(0)
             .key(0.5f, [](Pose& q) { q.foot(R, -0.02f, 0.3f, 0, 10).root(0, 0.26f).foot(L, 0.02f, 0.1f, 0.08f, 20).level(30); })
             .key(0.7f, [](Pose& q) { q.root(0, 0.4f).lift(R, 0, 35).foot(L, 0.02f, 0.55f, 0.15f, 35).level(5); })
             .key(1.0f, [](Pose& q) { q.root(0, 0.62f).foot(L, 0.02f, 1.08f, 0.3f, 40).foot(R, -0.02f, 0.16f, 0.3f, 40); })
             .key(1.35f, [](Pose& q) { q.root(0, 0.88f).foot(L, 0.02f, 0.96f, 0, 25).foot(R, -0.02f, 0.6f, 0.2f, 35).level(10); })
             .key(1.7f, [](Pose& q) { q.root(0, 0.96f).lift(L, 0, 0).level(34).foot(R, -0.02f, 0.8f, 0.06f, 25); })
             .key(2, [](Pose& q) { q.root(0, 1.0f).foot(R, -0.02f, 0.98f, 0, 0).level(15); });
         p.layer(0.05f)
             .key(0)
             .key(0.5f, [](Pose& q) { q.arm(L, -40, -30, 0, 30).arm(R, -20, 40, 0, 30); })
             .key(1, [](Pose& q) { q.arm(R, 50, 70, -20, 10).arm(L, 40, -5, -20, 10).torso(-8, 0, 0).head(-15, 0, 0); })
             .key(2, [](Pose& q) { q.arm(B, -30, 30, -10, 30).torso(5, 0, 0).head(0, 0, 0); });
       }},
      {"saute", 1, {0.1f, 0, 0.2f, 0.5f, 0.1f, 0.8f}, kBig | kSmall,
       [](Phrase& p, const Params&) {
         p.base().lift(B, 0, 0).foot(L, 0.04f, 0, 0, 0, 40).foot(R, -0.04f, 0, 0, 0, 40);
         jump(p, 0.3f, 0.75f, [](Pose& q) { q.lift(B, 0.04f, 45); }, 0, {0, 0}, 30);
         p.layer(0.05f).key(0, [](Pose& q) { q.arm(B, -60, 30, -20, 40); }).key(0.5f, [](Pose& q) { q.head(-8, 0, 0); }).key(1, [](Pose& q) { q.arm(B, -60, 30, -20, 40).head(0, 0, 0); });
       }},
      {"changement", 2, {0.1f, 0, 0.2f, 0.4f, 0.1f, 0.9f}, kBig | kSmall,
       [](Phrase& p, const Params&) {
         // Right foot in front (fifth), jump, land with the left in front.
         p.base().foot(R, 0.12f, 0.06f, 0, 0, 40).foot(L, 0.02f, 0, 0, 0, 40);
         jump(p, 0.7f, 1.25f, [](Pose& q) { q.foot(L, 0.04f, 0.04f, 0.06f, 45).foot(R, -0.04f, 0.02f, 0.06f, 45); }, 0, {0, 0}, 32);
         p.layer().key(0).key(1.25f).key(2, [](Pose& q) { q.foot(L, -0.12f, 0.06f, 0, 0, 40).foot(R, -0.02f, 0, 0, 0, 40); });
         p.layer(0.05f).key(0, [](Pose& q) { q.arm(B, -55, 30, -20, 45); }).key(1, [](Pose& q) { q.arm(B, -45, 45, -20, 60).head(-8, 0, 0); }).key(2, [](Pose& q) { q.arm(B, -55, 30, -20, 45).head(0, 0, 0); });
       }},
      {"assemble", 2, {0.1f, 0, 0.2f, 0.4f, 0.1f, 0.9f}, kBig,
       [](Phrase& p, const Params&) {
         jump(p, 0.75f, 1.3f, [](Pose& q) { q.foot(R, -0.3f, 0.04f, 0.25f, 40).foot(L, 0.02f, 0, 0.08f, 40); });
         p.layer(0.1f).key(0).key(0.5f, [](Pose& q) { q.arm(L, 10, 60, -20, 30).arm(R, 10, 0, -20, 15); }).key(1, [](Pose& q) { q.arm(B, 20, 20, -20, 20).head(-10, 20, 0); }).key(2, [](Pose& q) { q.arm(B, -60, 20, -10, 25).head(0, 0, 0); });
       }},
      {"sissonne", 2, {0.1f, 0, 0.2f, 0.4f, 0.1f, 0.9f}, kBig,
       [](Phrase& p, const Params&) {
         jump(p, 0.7f, 1.3f, [](Pose& q) { q.foot(R, -0.04f, -0.36f, 0.25f, 40).foot(L, 0.02f, 0.06f, 0.03f, 40); }, 0, {0, 0.25f});
         p.layer(0.1f).key(0).key(1, [](Pose& q) { q.arm(L, 40, 70, -20, 15).arm(R, 20, -5, -20, 15).torso(-10, 0, 0).head(-15, 0, 0); }).key(2, [](Pose& q) { q.arm(B, -55, 20, -10, 25).torso(0, 0, 0).head(0, 0, 0); });
       }},
      {"kick_jump", 2, {0.6f, 0.5f, 0.9f, 0, 0.3f, 0}, kBig | kLow,
       [](Phrase& p, const Params&) {
         p.accent();
         jump(p, 0.7f, 1.3f, [](Pose& q) { q.foot(L, 0.02f, 0.6f, 0.42f, 40).foot(R, -0.02f, -0.06f, 0.04f, 35); });
         p.layer(0.05f).key(0).key(1, [](Pose& q) { q.arm(L, -20, -20, 0, 30).arm(R, 30, 70, -20, 20).torso(-6, 0, 0); }).key(2, [](Pose& q) { q.arm(B, -60, 20, 0, 40).torso(0, 0, 0); });
       }},
      {"heel_click", 2, {0.3f, 0.2f, 0.8f, 0.1f, 0.3f, 0}, kBig,
       [](Phrase& p, const Params&) {
         jump(p, 0.65f, 1.35f, [](Pose& q) { q.foot(L, -0.06f, 0, 0.14f, 10, 30).foot(R, 0.06f, 0, 0.14f, 10, 30).hips(0, 0, -5); });
         p.layer(0.05f).key(0).key(1, [](Pose& q) { q.arm(L, 60, 0, -20, 20).arm(R, -20, 30, 0, 40).head(-10, 15, 0).torso(-4, 0, 10); }).key(2, [](Pose& q) { q.arm(B, -60, 15, 0, 30).head(0, 0, 0).torso(0, 0, 0); });
       }},
      {"jump_clap", 2, {0.7f, 0.6f, 1, 0, 0.3f, 0}, kBig | kLow,
       [](Phrase& p, const Params&) {
         jump(p, 0.7f, 1.3f, [](Pose& q) { q.lift(B, 0.1f, 30); });
         p.layer(0.05f)
             .key(0)
             .key(0.4f, [](Pose& q) { q.arm(B, -30, 20, -20, 40).torso(12, 0, 0); })
             .key(1, [](Pose& q) { q.arm(B, 75, 45, -10, 15).wrist(B, 0, 0, 60).torso(-6, 0, 0).head(-15, 0, 0); })
             .key(1.6f, [](Pose& q) { q.arm(B, -20, 40, -10, 40).wrist(B, 0, 0, 0).torso(6, 0, 0).head(0, 0, 0); })
             .key(2, [](Pose& q) { q.arm(B, -72, 8, 0, 12).torso(0, 0, 0); });
       }},
      {"cross_jump", 2, {0.8f, 0.7f, 0.7f, 0, 0.3f, 0}, kBig | kLow,
       [](Phrase& p, const Params&) {
         // Jump into crossed feet, jump back out.
         p.flight(0.3f, 0.75f).flight(1.3f, 1.75f);
         Layer& legs = p.layer();
         legs.key(0, [](Pose& q) { q.level(22).foot(L, 0.08f, 0).foot(R, -0.08f, 0); })
             .key(0.3f, [](Pose& q) { q.level(6).lift(B, 0, 30); })
             .key(0.55f, [](Pose& q) { q.foot(L, -0.04f, 0.03f, 0.06f, 30).foot(R, 0.04f, 0, 0.06f, 30); })
             .key(0.75f, [](Pose& q) { q.foot(L, -0.12f, 0.06f, 0, 20).foot(R, 0.1f, 0, 0, 20).level(12); })
             .key(1, [](Pose& q) { q.level(28).lift(B, 0, 0); })
             .key(1.3f, [](Pose& q) { q.level(6).lift(B, 0, 30); })
             .key(1.55f, [](Pose& q) { q.foot(L, 0.02f, 0.02f, 0.06f, 30).foot(R, -0.02f, 0, 0.06f, 30); })
             .key(1.75f, [](Pose& q) { q.foot(L, 0.08f, 0, 0, 20).foot(R, -0.08f, 0, 0, 20).level(12); })
             .key(2, [](Pose& q) { q.level(22).lift(B, 0, 0); });
         p.layer(0.1f).key(0, [](Pose& q) { q.arm(B, -45, 35, 0, 80); }).key(0.75f, [](Pose& q) { q.arm(B, -10, 50, -30, 110).wrist(B, 20, 0, 40); }).key(1.75f, [](Pose& q) { q.arm(B, -30, -10, 0, 40).wrist(B, 0, 0, 0); }).key(2, [](Pose& q) { q.arm(B, -45, 35, 0, 80); });
       }},
      {"bunny_hops", 4, {0.6f, 0.3f, 0.7f, 0, 0.3f, 0}, kBig,
       [](Phrase& p, const Params&) {
         // Three two-footed hops forward, then standing.
         p.flight(0.3f, 0.75f).flight(1.3f, 1.75f).flight(2.3f, 2.75f);
         Layer& legs = p.layer();
         legs.key(0, [](Pose& q) { q.level(24); });
         for (int k = 0; k < 3; ++k) {
           const float z = 0.2f * (k + 1);
           legs.key(k + 0.3f, [&](Pose& q) { q.level(6).lift(B, 0, 30); })
               .key(k + 0.55f, [&](Pose& q) { q.root(0, z - 0.1f).foot(L, 0.02f, z - 0.1f, 0.08f, 30).foot(R, -0.02f, z - 0.1f, 0.08f, 30); })
               .key(k + 0.75f, [&](Pose& q) { q.root(0, z).foot(L, 0.02f, z, 0, 20).foot(R, -0.02f, z, 0, 20).level(12); })
               .key(k + 1.0f, [&](Pose& q) { q.level(30).lift(B, 0, 0); });
         }
         legs.key(4, [](Pose& q) { q.level(15); });
         every_beat(p, 0.6f, [](Pose& q) { q.arm(B, -30, 40, -20, 90).wrist(B, 40, 0, 0); }, 0.05f);
       }},
      {"hop_kick", 2, {0.6f, 0.5f, 0.9f, 0, 0.4f, 0}, kBig,
       [](Phrase& p, const Params&) {
         hop(p, L, 0.7f, 1.25f, 0.1f, {0, 0}, [](Pose& q) { q.foot(R, -0.02f, 0.55f, 0.45f, 15); });
         p.layer(0.05f).key(0).key(1, [](Pose& q) { q.arm(R, -30, -30, 0, 40).arm(L, -10, 60, 0, 60).torso(-4, 0, 0); }).key(2, [](Pose& q) { q.arm(B, -72, 8, 0, 12).torso(0, 0, 0); });
       }},
      {"squat_jump", 2, {0.6f, 0.7f, 0.8f, 0, 0.2f, 0}, kBig | kSmall,
       [](Phrase& p, const Params&) {
         p.base().foot(L, 0.08f, 0).foot(R, -0.08f, 0);
         jump(p, 0.8f, 1.4f, [](Pose& q) { q.lift(B, 0.06f, 40); }, 0, {0, 0}, 70);
         p.layer(0.05f)
             .key(0)
             .key(0.4f, [](Pose& q) { q.arm(B, -50, 60, -20, 90).torso(30, 0, 0).head(-15, 0, 0); })
             .key(1.1f, [](Pose& q) { q.arm(B, 80, 10, -20, 10).torso(-6, 0, 0).head(-15, 0, 0); })
             .key(1.7f, [](Pose& q) { q.arm(B, -40, 40, 0, 50).torso(20, 0, 0).head(0, 0, 0); })
             .key(2, [](Pose& q) { q.arm(B, -72, 8, 0, 12).torso(0, 0, 0); });
       }},
      {"double_jump", 2, {0.8f, 0.5f, 0.9f, 0, 0.3f, 0}, kBig | kLow,
       [](Phrase& p, const Params&) {
         p.flight(0.25f, 0.75f).flight(1.25f, 1.75f);
         Layer& legs = p.layer();
         legs.key(0, [](Pose& q) { q.level(30); });
         for (int k = 0; k < 2; ++k)
           legs.key(k + 0.25f, [](Pose& q) { q.level(5).lift(B, 0, 35); })
               .key(k + 0.5f, [](Pose& q) { q.lift(B, 0.12f, 30); })
               .key(k + 0.75f, [](Pose& q) { q.level(10).lift(B, 0, 25); })
               .key(k + 1.0f, [](Pose& q) { q.level(30).lift(B, 0, 0); });
         p.layer(0.05f)
             .key(0, [](Pose& q) { q.arm(B, -55, 30, -20, 90); })
             .key(0.5f, [](Pose& q) { q.arm(B, 40, 30, -20, 40).wrist(B, -30, 0, 20); })
             .key(1, [](Pose& q) { q.arm(B, -55, 30, -20, 90).wrist(B, 0, 0, 0); })
             .key(1.5f, [](Pose& q) { q.arm(B, 40, 30, -20, 40).wrist(B, -30, 0, 20); })
             .key(2, [](Pose& q) { q.arm(B, -55, 30, -20, 90).wrist(B, 0, 0, 0); });
       }},
      {"stag_leap", 2, {0.1f, 0, 0.4f, 0.2f, 0.1f, 0.9f}, kBig,
       [](Phrase& p, const Params&) {
         jump(p, 0.65f, 1.35f, [](Pose& q) { q.foot(L, 0.02f, 0.3f, 0.45f, 40).foot(R, -0.02f, -0.36f, 0.25f, 40); }, 0, {0, 0.5f});
         p.layer(0.05f).key(0).key(1, [](Pose& q) { q.arm(L, 60, 60, -20, 20).arm(R, 30, -20, -20, 10).head(-15, 0, 0).torso(-8, 0, 0); }).key(2, [](Pose& q) { q.arm(B, -55, 20, -10, 25).head(0, 0, 0).torso(0, 0, 0); });
       }},
      {"frog_jump", 2, {0.4f, 0.6f, 0.6f, 0, 0.2f, 0}, kBig,
       [](Phrase& p, const Params&) {
         p.base().foot(L, 0.12f, 0, 0, 0, 30).foot(R, -0.12f, 0, 0, 0, 30);
         jump(p, 0.8f, 1.35f, [](Pose& q) { q.foot(L, 0.2f, 0, 0.2f, 30, 40).foot(R, -0.2f, 0, 0.2f, 30, 40); }, 0, {0, 0.2f}, 75);
         p.layer(0.05f).key(0).key(0.4f, [](Pose& q) { q.arm(B, -70, 60, 0, 30).torso(30, 0, 0).head(-20, 0, 0); }).key(1.1f, [](Pose& q) { q.arm(B, 30, 40, -20, 20).torso(0, 0, 0).head(-10, 0, 0); }).key(2, [](Pose& q) { q.arm(B, -72, 8, 0, 12).torso(5, 0, 0).head(0, 0, 0); });
       }},
      {"jump_freeze", 2, {0.9f, 0.9f, 0.8f, 0, 0.3f, 0}, kBig | kLow,
       [](Phrase& p, const Params&) {
         p.accent();
         jump(p, 0.3f, 0.8f, [](Pose& q) { q.lift(B, 0.12f, 30); }, 0, {0, 0}, 30);
         p.layer(0.05f)
             .key(0)
             .key(0.55f, [](Pose& q) { q.arm(B, 0, 60, -20, 90).torso(-4, 0, 0); })
             .key(1, [](Pose& q) { q.arm(L, 40, 30, -20, 10).arm(R, -40, -20, 0, 90).torso(8, 15, 0).head(5, 20, 0).wrist(L, -30, 0, 30); })
             .key(2, [](Pose& q) { q.arm(L, 38, 30, -20, 5).arm(R, -42, -20, 0, 90).torso(8, 15, 0).head(5, 20, 0); });
       }},
      {"pike_jump", 2, {0.2f, 0.1f, 0.5f, 0, 0.1f, 0.4f}, kBig,
       [](Phrase& p, const Params&) {
         jump(p, 0.65f, 1.35f, [](Pose& q) { q.foot(L, 0.0f, 0.5f, 0.45f, 40).foot(R, 0.0f, 0.5f, 0.45f, 40); });
         p.layer(0.05f).key(0).key(1, [](Pose& q) { q.arm(B, -20, 80, -20, 5).torso(30, 0, 0).head(10, 0, 0); }).key(2, [](Pose& q) { q.arm(B, -60, 15, 0, 20).torso(0, 0, 0).head(0, 0, 0); });
       }},
      {"reach_jump", 2, {0.6f, 0.5f, 0.9f, 0, 0.2f, 0.3f}, kBig | kLow,
       [](Phrase& p, const Params&) {
         jump(p, 0.75f, 1.3f, [](Pose&) {});
         p.layer(0.05f)
             .key(0)
             .key(0.45f, [](Pose& q) { q.arm(B, -40, -40, 0, 20).torso(25, 0, 0); })
             .key(1, [](Pose& q) { q.arm(L, 88, 20, -20, 5).arm(R, 30, 20, -20, 20).torso(-6, 0, 6).head(-20, 10, 0).wrist(L, -30, 0, 40); })
             .key(2, [](Pose& q) { q.arm(B, -65, 10, 0, 20).torso(4, 0, 0).head(0, 0, 0).wrist(L, 0, 0, 0); });
       }},
      {"hop_turn", 2, {0.6f, 0.6f, 0.6f, 0.2f, 0.4f, 0.3f}, kBig,
       [](Phrase& p, const Params&) {
         // A hop on the left turning a half circle, the right knee up.
         p.flight(0.7f, 1.3f);
         const Eigen::Vector2f c(-0.087f, 0);
         Layer& legs = p.layer();
         legs.key(0)
             .key(0.4f, [&](Pose& q) { q.level(30).foot(L, c.x(), c.y()).lift(R, 0.25f, 25); })
             .key(0.7f, [&](Pose& q) { q.level(5).lift(L, 0, 35).heading(20); })
             .key(1, [&](Pose& q) { q.heading(90).lift(L, 0.05f, 35).foot(R, place(R, {0, 0}, 90).x(), place(R, {0, 0}, 90).y(), 0.3f, 25); })
             .key(1.3f, [&](Pose& q) { q.heading(180).level(10).lift(L, 0, 20).foot(R, place(R, {0, 0}, 180).x(), place(R, {0, 0}, 180).y(), 0.25f, 25); })
             .key(1.6f, [&](Pose& q) { q.level(30).lift(L, 0, 0); })
             .key(2, [&](Pose& q) { q.level(15).foot(R, place(R, {0, 0}, 180, 0, 0).x(), place(R, {0, 0}, 180).y(), 0, 0); });
         p.layer(0.1f).key(0).key(0.4f, [](Pose& q) { q.arm(B, -40, 40, -20, 80); }).key(1, [](Pose& q) { q.arm(L, 60, 10, -20, 30).arm(R, -20, 40, -20, 90); }).key(2, [](Pose& q) { q.arm(B, -60, 20, 0, 30); });
       }},
  };
}

}  // namespace dancenet::synth::authored
