// glTF CUBICSPLINE keys from component Hermite tracks: the union of their knots, and for
// rotations the normalised curve with adaptive splitting (see hermite.hpp).
#include "dancenet/export/hermite.hpp"

#include <Eigen/Core>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace dancenet::exporter {
namespace {

// Up to 4 components; a translation leaves the last one 0.
struct Key {
  double t;
  Eigen::Vector4d in = Eigen::Vector4d::Zero(), value = Eigen::Vector4d::Zero(), out = Eigen::Vector4d::Zero();
};

class KeyBuilder {
 public:
  // Rounds each component's knots to float, then splits every component at all the others'
  // knots, so they share one knot list.
  KeyBuilder(const HermiteTrack* comps, int n, bool unit, double tolerance) : n_(n), unit_(unit), tol_(tolerance) {
    std::set<double> all;
    for (int c = 0; c < n; ++c) {
      tracks_.push_back(round_times_to_float(comps[c]));
      all.insert(tracks_.back().times.begin(), tracks_.back().times.end());
    }
    if (all.size() == 1) all.insert(double(float(*all.begin() + 1.0)));  // glTF wants 2 keys
    const std::vector<double> knots(all.begin(), all.end());
    for (auto& tr : tracks_) tr = tr.split_at(knots);
  }

  int knots() const { return tracks_[0].knots(); }

  // The key at shared knot i: its values and one-sided slopes (the first in-tangent and
  // the last out-tangent are unused by glTF; they are written as 0).
  Key knot_key(int i) const {
    Key k;
    k.t = tracks_[0].times[i];
    for (int c = 0; c < n_; ++c) {
      k.value[c] = tracks_[c].values[i];
      k.in[c] = i == 0 ? 0.0 : tracks_[c].in_slopes[i];
      k.out[c] = i == knots() - 1 ? 0.0 : tracks_[c].out_slopes[i];
    }
    return unit_ ? normalised(k) : k;
  }

  // The curve the motion uses at t: Q, or Q/|Q| for rotations.
  Eigen::Vector4d target(double t) const {
    Eigen::Vector4d q = Eigen::Vector4d::Zero();
    for (int c = 0; c < n_; ++c) q[c] = tracks_[c].value(t);
    return unit_ ? Eigen::Vector4d(q / norm_of(q, t)) : q;
  }

  // A key at time t inside a shared segment (for splitting while refining): each
  // component's cubic there gives the value and the (two-sided) slope.
  Key key(double t) const {
    Key k;
    k.t = t;
    for (int c = 0; c < n_; ++c) {
      k.value[c] = tracks_[c].value(t);
      k.in[c] = k.out[c] = tracks_[c].slope(t, +1);
    }
    return unit_ ? normalised(k) : k;
  }

  // Appends the keys after `a` up to and including `b`, splitting [a, b] while the cubic
  // strays from the target by more than the tolerance.
  void refine(const Key& a, const Key& b, std::vector<Key>& keys, int depth) {
    const double err = unit_ ? segment_error(a, b) : 0.0;
    const double mid = static_cast<float>(0.5 * (a.t + b.t));
    if (err <= tol_ || depth >= 24 || mid <= a.t || mid >= b.t) {
      max_error_ = std::max(max_error_, err);
      keys.push_back(b);
      return;
    }
    const Key m = key(mid);
    refine(a, m, keys, depth + 1);
    refine(m, b, keys, depth + 1);
  }

  double max_error() const { return max_error_; }

 private:
  // Q, Q'± → q̂ = Q/|Q| and its derivatives: the part of Q' orthogonal to q̂, over |Q|.
  Key normalised(Key k) const {
    const double norm = norm_of(k.value, k.t);
    k.value /= norm;
    k.in = (k.in - k.value * k.value.dot(k.in)) / norm;
    k.out = (k.out - k.value * k.value.dot(k.out)) / norm;
    return k;
  }

  double norm_of(const Eigen::Vector4d& q, double t) const {
    const double norm = q.norm();
    if (!(norm > 1e-6))
      throw std::runtime_error("rotation curve passes through zero at t = " + std::to_string(t) + " s");
    return norm;
  }

  // The spec's evaluation of one CUBICSPLINE segment (normalised for rotations).
  static Eigen::Vector4d cubic(const Key& a, const Key& b, double t, bool unit) {
    const double h = b.t - a.t, s = (t - a.t) / h, s2 = s * s, s3 = s2 * s;
    Eigen::Vector4d v = (2 * s3 - 3 * s2 + 1) * a.value + h * (s3 - 2 * s2 + s) * a.out +
                        (-2 * s3 + 3 * s2) * b.value + h * (s3 - s2) * b.in;
    return unit ? Eigen::Vector4d(v.normalized()) : v;
  }

  double segment_error(const Key& a, const Key& b) const {
    double err = 0;
    for (int i = 1; i < 8; ++i) {
      const double t = a.t + (b.t - a.t) * i / 8.0;
      err = std::max(err, (cubic(a, b, t, true) - target(t)).cwiseAbs().maxCoeff());
    }
    return err;
  }

  int n_;
  bool unit_;
  double tol_;
  std::vector<HermiteTrack> tracks_;
  double max_error_ = 0;
};

}  // namespace

CubicKeys cubic_spline_keys(const HermiteTrack* components, int n, bool unit_quaternion, double tolerance) {
  KeyBuilder builder(components, n, unit_quaternion, tolerance);
  std::vector<Key> keys = {builder.knot_key(0)};
  for (int i = 1; i < builder.knots(); ++i) {
    const Key previous = keys.back();  // refine() appends to `keys`
    builder.refine(previous, builder.knot_key(i), keys, 0);
  }
  CubicKeys out;
  out.max_error = builder.max_error();
  out.output.reserve(keys.size() * 3 * n);
  for (const Key& k : keys) {
    out.times.push_back(static_cast<float>(k.t));
    for (const Eigen::Vector4d* v : {&k.in, &k.value, &k.out})
      for (int c = 0; c < n; ++c) out.output.push_back(static_cast<float>((*v)[c]));
  }
  return out;
}

}  // namespace dancenet::exporter
