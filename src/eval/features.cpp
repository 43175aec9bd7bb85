// The AIST++ kinetic and geometric motion features (see features.hpp).
#include "dancenet/eval/features.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dancenet::eval {
namespace {

using Vec = Eigen::Vector3d;

// SMPL joint indices under manual.py's names.
enum Joint : int {
  kRoot = 0, kLHip = 1, kRHip = 2, kBelly = 3, kLKnee = 4, kRKnee = 5, kSpine = 6, kLAnkle = 7,
  kRAnkle = 8, kChest = 9, kLToes = 10, kRToes = 11, kNeck = 12, kLInShoulder = 13, kRInShoulder = 14,
  kHead = 15, kLShoulder = 16, kRShoulder = 17, kLElbow = 18, kRElbow = 19, kLWrist = 20, kRWrist = 21,
  // Pseudo-joints of manual.py: the origin, ±Y, and the lowest joint's height on the Y axis.
  kZero = 100, kYUnit, kMinusYUnit, kYMin,
};

// Body scales of the SMPL rest pose (AIST++'s constants), metres.
const double kHumerus = (Vec(1.99113488e-01, 2.36807942e-01, -1.80702247e-02) -
                         Vec(4.54445392e-01, 2.21158922e-01, -4.10167128e-02)).norm();
const double kShoulderWidth = (Vec(1.99113488e-01, 2.36807942e-01, -1.80702247e-02) -
                               Vec(-1.91692337e-01, 2.36928746e-01, -1.23055102e-02)).norm();
const double kHipWidth = (Vec(5.64076714e-02, -3.23069185e-01, 1.09197125e-02) -
                          Vec(-6.24834076e-02, -3.31302464e-01, 1.50412619e-02)).norm();
constexpr double kRelationalRate = 120.0;  // manual features' velocities use 1/120 s per frame

enum class Kind { kMove, kNormalMove, kPlane, kNormalPlane, kAngle, kFast };

struct Relation {
  Kind kind;
  int a, b, c, d;
  double threshold;        // or the angle range's lower bound (degrees)
  double upper = 0;        // angle range's upper bound (degrees)
};

double hl(double k) { return k * kHumerus; }

// manual.py's 32 features, in order.
const Relation kRelations[32] = {
    {Kind::kNormalMove, kNeck, kRHip, kLHip, kRWrist, hl(1.8)},
    {Kind::kNormalMove, kNeck, kLHip, kRHip, kLWrist, hl(1.8)},
    {Kind::kNormalPlane, kChest, kNeck, kNeck, kRWrist, hl(0.2)},
    {Kind::kNormalPlane, kChest, kNeck, kNeck, kLWrist, hl(0.2)},
    {Kind::kMove, kBelly, kChest, kChest, kRWrist, hl(1.8)},
    {Kind::kMove, kBelly, kChest, kChest, kLWrist, hl(1.8)},
    {Kind::kAngle, kRElbow, kRShoulder, kRElbow, kRWrist, 0, 110},
    {Kind::kAngle, kLElbow, kLShoulder, kLElbow, kLWrist, 0, 110},
    {Kind::kNormalPlane, kLShoulder, kRShoulder, kLWrist, kRWrist, 2.5 * kShoulderWidth},
    {Kind::kMove, kLWrist, kRWrist, kRWrist, kLWrist, hl(1.4)},
    {Kind::kMove, kRWrist, kRoot, kLWrist, kRoot, hl(1.4)},
    {Kind::kMove, kLWrist, kRoot, kRWrist, kRoot, hl(1.4)},
    {Kind::kFast, kRWrist, 0, 0, 0, hl(2.5)},
    {Kind::kFast, kLWrist, 0, 0, 0, hl(2.5)},
    {Kind::kPlane, kRoot, kLHip, kLToes, kRAnkle, hl(0.38)},
    {Kind::kPlane, kRoot, kRHip, kRToes, kLAnkle, hl(0.38)},
    {Kind::kNormalPlane, kZero, kYUnit, kYMin, kRAnkle, hl(1.2)},
    {Kind::kNormalPlane, kZero, kYUnit, kYMin, kLAnkle, hl(1.2)},
    {Kind::kNormalPlane, kLHip, kRHip, kLAnkle, kRAnkle, 2.1 * kHipWidth},
    {Kind::kAngle, kRKnee, kRHip, kRKnee, kRAnkle, 0, 110},
    {Kind::kAngle, kLKnee, kLHip, kLKnee, kLAnkle, 0, 110},
    {Kind::kFast, kRAnkle, 0, 0, 0, hl(2.5)},
    {Kind::kFast, kLAnkle, 0, 0, 0, hl(2.5)},
    {Kind::kAngle, kNeck, kRoot, kRShoulder, kRElbow, 25, 180},
    {Kind::kAngle, kNeck, kRoot, kLShoulder, kLElbow, 25, 180},
    {Kind::kAngle, kNeck, kRoot, kRHip, kRKnee, 50, 180},
    {Kind::kAngle, kNeck, kRoot, kLHip, kLKnee, 50, 180},
    {Kind::kPlane, kRAnkle, kNeck, kLAnkle, kRoot, hl(0.5)},
    {Kind::kAngle, kNeck, kRoot, kZero, kYUnit, 70, 110},
    {Kind::kNormalPlane, kZero, kMinusYUnit, kYMin, kRWrist, hl(-1.2)},
    {Kind::kNormalPlane, kZero, kMinusYUnit, kYMin, kLWrist, hl(-1.2)},
    {Kind::kFast, kRoot, 0, 0, 0, hl(2.3)},
};

Vec fetch(const Sequence& s, int t, int joint) {
  switch (joint) {
    case kZero: return Vec::Zero();
    case kYUnit: return Vec::UnitY();
    case kMinusYUnit: return -Vec::UnitY();
    case kYMin: {
      double y = s.positions(t, 1);
      for (int j = 1; j < s.joints; ++j) y = std::min(y, s.positions(t, 3 * j + 1));
      return Vec(0, y, 0);
    }
    default: return s.position(t, joint);
  }
}

// One relational feature at frame t (t ≥ 1). Degenerate directions give NaN and so false,
// as in the numpy original.
bool relation(const Sequence& s, int t, const Relation& r) {
  const Vec a = fetch(s, t, r.a), b = fetch(s, t, r.b), c = fetch(s, t, r.c), d = fetch(s, t, r.d);
  switch (r.kind) {
    case Kind::kMove: {  // velocity of c relative to a, along a→b
      const Vec v = (c - a) - (fetch(s, t - 1, r.c) - fetch(s, t - 1, r.a));
      const Vec dir = b - a;
      return v.dot(dir) / dir.norm() * kRelationalRate > r.threshold;
    }
    case Kind::kNormalMove: {  // velocity of d relative to a, along the normal of plane (a, b, c)
      const Vec v = (d - a) - (fetch(s, t - 1, r.d) - fetch(s, t - 1, r.a));
      const Vec dir = (c - a).cross(b - a);
      return v.dot(dir) / dir.norm() * kRelationalRate > r.threshold;
    }
    case Kind::kPlane: {  // signed distance of d from the plane through a, b, c
      const Vec n = (c - a).cross(b - a);
      return n.dot(d - a) / n.norm() > r.threshold;
    }
    case Kind::kNormalPlane: {  // signed distance of d from the plane through c with normal a→b
      const Vec n = b - a;
      return n.dot(d - c) / n.norm() > r.threshold;
    }
    case Kind::kAngle: {  // angle between a→b and c→d, strictly inside the range
      const Vec u = b - a, w = d - c;
      const double deg = std::acos(u.dot(w) / (u.norm() * w.norm())) * 180.0 / M_PI;
      return deg > r.threshold && deg < r.upper;
    }
    case Kind::kFast:
      return (a - fetch(s, t - 1, r.a)).norm() * kRelationalRate > r.threshold;
  }
  return false;
}

}  // namespace

Sequence prepare_for_features(const Sequence& s, const FeatureOptions& options) {
  Sequence out = options.max_frames > 0 ? crop(s, options.max_frames) : s;
  if (options.zero_start_root && out.frames() > 0) {
    const Eigen::RowVector3d root = out.positions.block<1, 3>(0, 0);
    for (int j = 0; j < out.joints; ++j) out.positions.middleCols<3>(3 * j).rowwise() -= root;
  }
  return out;
}

Eigen::VectorXd kinetic_features(const Sequence& s, const KineticOptions& o) {
  check_positions(s, 3, "kinetic features");
  check_smpl(s, "kinetic features");
  if (!(o.frame_time > 0) || o.window < 0) throw std::runtime_error("kinetic features: frame_time must be > 0 and window >= 0");
  const int T = s.frames();
  const double h = o.frame_time;
  Eigen::VectorXd out(3 * s.joints);
  for (int j = 0; j < s.joints; ++j) {
    double horizontal = 0, vertical = 0, energy = 0;
    for (int i = 1; i < T; ++i) {
      Vec vel = Vec::Zero(), acc = Vec::Zero();
      int nv = 0, na = 0;
      for (int off = -o.window; off <= o.window; ++off) {
        const int k = i + off;
        if (k - 1 < 0 || k >= T) continue;
        vel += s.position(k, j) - s.position(k - 1, j);
        ++nv;
        if (k + 1 >= T) continue;
        const Vec v2 = (s.position(k + 1, j) - s.position(k, j)) / h;
        const Vec v1 = o.acceleration_slip ? Vec(s.position(k, j) - s.position(k - 1, j) / h)
                                           : Vec((s.position(k, j) - s.position(k - 1, j)) / h);
        acc += (v2 - v1) / h;
        ++na;
      }
      vel /= nv * h;
      horizontal += vel.x() * vel.x() + vel.z() * vel.z();
      vertical += vel.y() * vel.y();
      energy += (acc / na).norm();
    }
    out.segment<3>(3 * j) = Vec(horizontal, vertical, energy) / double(T - 1);
  }
  return out;
}

Eigen::VectorXd geometric_features(const Sequence& s) {
  check_positions(s, 2, "geometric features");
  check_smpl(s, "geometric features");
  Eigen::VectorXd out = Eigen::VectorXd::Zero(32);
  for (int t = 1; t < s.frames(); ++t)
    for (int f = 0; f < 32; ++f) out[f] += relation(s, t, kRelations[f]) ? 1.0 : 0.0;
  return out / double(s.frames() - 1);
}

}  // namespace dancenet::eval
