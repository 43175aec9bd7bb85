// Foot contacts and two-bone leg IK (see foot_plant.hpp).
#include "dancenet/motion/foot_plant.hpp"

#include "dancenet/motion/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dancenet::motion {
namespace {

struct Leg { int hip, knee, ankle, foot; };
constexpr Leg kLegs[2] = {{1, 4, 7, 10}, {2, 5, 8, 11}};  // SMPL: left, right
constexpr float kReachPastOwn = 0.01f;  // m: how much further than the motion's own leg `reach` allows

void check_smpl(const Motion& m) {
  if (m.skeleton.joints() != 24 || m.skeleton.parents[10] != 7 || m.skeleton.parents[11] != 8)
    throw std::runtime_error("plant_feet: the motion is not on the SMPL skeleton");
}

// The lowest sole point of one leg in frame t.
float sole_height(const WorldPose& w, int J, int t, const Leg& leg) {
  const Eigen::Vector3f h = w.positions[size_t(t) * J + leg.ankle] + w.rotations[size_t(t) * J + leg.ankle] * kHeelBelowAnkle;
  const Eigen::Vector3f o = w.positions[size_t(t) * J + leg.foot] + w.rotations[size_t(t) * J + leg.foot] * kToeBelowFoot;
  return std::min(h.y(), o.y());
}

// Moves the ankle of `leg` towards `target` (world) in frame t of `w`, changing the local
// rotations of its hip and knee (and the ankle's, so the foot keeps its world orientation).
void reach(Motion& m, const WorldPose& w, int t, const Leg& leg, const Eigen::Vector3f& target) {
  const int J = m.skeleton.joints();
  auto P = [&](int j) { return w.positions[size_t(t) * J + j]; };
  auto R = [&](int j) { return w.rotations[size_t(t) * J + j]; };
  const LimbIk ik = solve_limb_ik(P(leg.hip), P(leg.knee), P(leg.ankle), target, R(leg.hip) * Eigen::Vector3f::UnitX());
  const Eigen::Quaternionf hip_w = (ik.swing * R(leg.hip)).normalized();
  const Eigen::Quaternionf knee_w = (ik.swing * ik.bend * R(leg.knee)).normalized();
  const int parent = m.skeleton.parents[leg.hip];
  m.rotation(t, leg.hip) = (R(parent).conjugate() * hip_w).normalized();
  m.rotation(t, leg.knee) = (hip_w.conjugate() * knee_w).normalized();
  m.rotation(t, leg.ankle) = (knee_w.conjugate() * R(leg.ankle)).normalized();
}

// The leg's length in frame t (hip to knee to ankle).
float leg_length(const WorldPose& w, int J, int t, const Leg& leg) {
  auto P = [&](int j) { return w.positions[size_t(t) * J + j]; };
  return (P(leg.knee) - P(leg.hip)).norm() + (P(leg.ankle) - P(leg.knee)).norm();
}

// How far (0..1) a held ankle at `at` (x, z; at height y) must move towards `now` to come
// within `radius` of the hip: the smaller root s of |at + s·(now − at) − hip| = radius, 0 when
// it is within already, 1 when even `now` is not.
float within_reach(const Eigen::Vector3f& hip, float radius, const Eigen::Vector2f& at, const Eigen::Vector2f& now, float y) {
  const Eigen::Vector3f e = Eigen::Vector3f(at.x(), y, at.y()) - hip, d(now.x() - at.x(), 0, now.y() - at.y());
  const float c = e.squaredNorm() - radius * radius;
  if (c <= 0) return 0.0f;
  const float a = d.squaredNorm(), b = e.dot(d), disc = b * b - a * c;
  if (a <= 0 || disc < 0) return 1.0f;
  const float s = (-b - std::sqrt(disc)) / a;
  return s >= 0 && s <= 1 ? s : 1.0f;
}

}  // namespace

LimbIk solve_limb_ik(const Eigen::Vector3f& H, const Eigen::Vector3f& K, const Eigen::Vector3f& A,
                     const Eigen::Vector3f& target, const Eigen::Vector3f& fallback_axis) {
  const float l1 = (K - H).norm(), l2 = (A - K).norm();
  const float d = std::clamp((target - H).norm(), std::abs(l1 - l2) + 1e-4f, l1 + l2 - 1e-4f);
  // The middle joint's interior angle that puts the end at distance d from the root.
  const float want = std::acos(std::clamp((l1 * l1 + l2 * l2 - d * d) / (2 * l1 * l2), -1.0f, 1.0f));
  const float now = std::acos(std::clamp((H - K).normalized().dot((A - K).normalized()), -1.0f, 1.0f));
  Eigen::Vector3f axis = (K - H).cross(A - K);
  axis = axis.norm() > 1e-6f ? Eigen::Vector3f(axis.normalized()) : Eigen::Vector3f(fallback_axis.normalized());
  // Opening the joint about the bend axis: try both senses, keep the one that reaches `want`.
  LimbIk ik{Eigen::Quaternionf::Identity(), Eigen::Quaternionf::Identity()};
  float best = 1e9f;
  for (float sign : {1.0f, -1.0f}) {
    const Eigen::Quaternionf q(Eigen::AngleAxisf(sign * (now - want), axis));
    const Eigen::Vector3f a2 = K + q * (A - K);
    const float got = std::acos(std::clamp((H - K).normalized().dot((a2 - K).normalized()), -1.0f, 1.0f));
    if (std::abs(got - want) < best) best = std::abs(got - want), ik.bend = q;
  }
  const Eigen::Vector3f A2 = K + ik.bend * (A - K);
  ik.swing = Eigen::Quaternionf::FromTwoVectors(A2 - H, target - H);
  return ik;
}

std::vector<float> sole_heights(const Motion& m) {
  check_smpl(m);
  const WorldPose w = forward_kinematics(m);
  std::vector<float> out(m.frames());
  for (int t = 0; t < m.frames(); ++t) out[t] = std::min(sole_height(w, 24, t, kLegs[0]), sole_height(w, 24, t, kLegs[1]));
  return out;
}

FootTargets foot_targets(const Motion& m, const FootPlantOptions& o) {
  check_smpl(m);
  const int T = m.frames(), J = m.skeleton.joints();
  FootTargets ft;
  for (int side = 0; side < 2; ++side) {
    ft.target[side].assign(T, Eigen::Vector3f::Zero());
    ft.weight[side].assign(T, 0.0f);
  }
  if (T < o.min_run) return ft;
  const WorldPose w = forward_kinematics(m);
  for (int side = 0; side < 2; ++side) {
    const Leg& leg = kLegs[side];
    auto P = [&](int t, int j) { return w.positions[size_t(t) * J + j]; };
    std::vector<bool> contact(T, false);
    for (int t = 0; t < T; ++t) {
      const int a = std::max(0, t - 1), b = std::min(T - 1, t + 1);
      const Eigen::Vector3f v = (P(b, leg.ankle) - P(a, leg.ankle)) * m.fps / float(b - a);
      contact[t] = sole_height(w, J, t, leg) < o.floor + o.contact_height && std::hypot(v.x(), v.z()) < o.contact_speed;
    }
    std::vector<Eigen::Vector3f>& target = ft.target[side];
    std::vector<float>& weight = ft.weight[side];
    for (int t0 = 0; t0 < T;) {
      if (!contact[t0]) { ++t0; continue; }
      int t1 = t0;
      while (t1 + 1 < T && contact[t1 + 1]) ++t1;
      if (t1 - t0 + 1 >= o.min_run) {
        // The foot stays where it landed until the body pulls the unplanted ankle more than
        // the leash away (or, with `reach`, takes the hip too far from it); then it is dragged
        // along at that distance (a pivot or a slide).
        std::vector<Eigen::Vector3f> hold(t1 - t0 + 1);
        Eigen::Vector2f at(P(t0, leg.ankle).x(), P(t0, leg.ankle).z());
        for (int t = t0; t <= t1; ++t) {
          const Eigen::Vector2f now(P(t, leg.ankle).x(), P(t, leg.ankle).z());
          const float d = (now - at).norm();
          if (d > o.leash) at += (d - o.leash) / d * (now - at);
          if (o.reach > 0) {
            // A leg the motion holds that straight already may stay so (and a little more).
            const float own = (P(t, leg.ankle) - P(t, leg.hip)).norm(), length = leg_length(w, J, t, leg);
            const float radius = std::max(o.reach * length, std::min(length, own + kReachPastOwn));
            at += within_reach(P(t, leg.hip), radius, at, now, P(t, leg.ankle).y()) * (now - at);
          }
          hold[t - t0] = Eigen::Vector3f(at.x(), 0, at.y());
        }
        auto gap = [&](int t) {  // between the held ankle at the release and the motion's
          const Eigen::Vector3f d = hold.back() - P(t, leg.ankle);
          return std::hypot(d.x(), d.z());
        };
        int ramp_out = o.ramp;
        if (o.release_speed > 0)
          while (ramp_out < int(m.fps) && t1 + ramp_out < T - 1 && gap(t1 + ramp_out) * m.fps > o.release_speed * ramp_out)
            ++ramp_out;
        for (int t = std::max(0, t0 - o.ramp); t <= std::min(T - 1, t1 + ramp_out); ++t) {
          const int outside = t < t0 ? t0 - t : t > t1 ? t - t1 : 0;
          float wt = 1.0f - float(outside) / ((t < t0 ? o.ramp : ramp_out) + 1);
          if (o.release_speed > 0) wt = wt * wt * (3 - 2 * wt);  // smoothstep: no kink in the ankle's path
          const Eigen::Vector3f& h = hold[std::clamp(t, t0, t1) - t0];
          weight[t] += wt;
          target[t] += wt * Eigen::Vector3f(h.x(), P(t, leg.ankle).y(), h.z());
        }
      }
      t0 = t1 + 1;
    }
    // Where one contact's blend out overlaps the next one's blend in, the ankle is pulled to
    // the weighted mean of the two holds: the target moves on continuously from one to the
    // other (taking either alone would make it jump).
    for (int t = 0; t < T; ++t)
      if (weight[t] > 0) target[t] /= weight[t], weight[t] = std::min(1.0f, weight[t]);
  }
  return ft;
}

void plant_feet(Motion& m, const FootPlantOptions& o) {
  const FootTargets ft = foot_targets(m, o);
  const int T = m.frames(), J = m.skeleton.joints();
  if (T < o.min_run) return;
  const WorldPose w = forward_kinematics(m);
  for (int t = 0; t < T; ++t)
    for (int side = 0; side < 2; ++side) {
      const float wt = ft.weight[side][t];
      if (wt <= 0) continue;
      const Eigen::Vector3f now = w.positions[size_t(t) * J + kLegs[side].ankle];
      reach(m, w, t, kLegs[side], now + wt * (ft.target[side][t] - now));
    }
}

}  // namespace dancenet::motion
