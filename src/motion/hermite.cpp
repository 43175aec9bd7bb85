// Evaluation of the 4-knot Hermite curves, their segment decomposition, key frames, and
// curves → motion.
#include "dancenet/motion/hermite.hpp"

#include "dancenet/motion/pose.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dancenet::motion {

namespace {

inline float segment(float ua, float pa, float sa, float ub, float pb, float sb, float u) {
  const float h = ub - ua;
  const float t = h > 0 ? (u - ua) / h : 0.0f;
  const float t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * pa + (t3 - 2 * t2 + t) * h * sa + (-2 * t3 + 3 * t2) * pb + (t3 - t2) * h * sb;
}

}  // namespace

float HermiteCurve::operator()(float u) const {
  u = std::clamp(u, 0.0f, 1.0f);
  if (u <= u2) return segment(0, p1, s1, u2, p2, s2, u);
  if (u <= u3) return segment(u2, p2, s2, u3, p3, s3, u);
  return segment(u3, p3, s3, 1, p4, s4, u);
}

void evaluate_interval(const CurveInterval& in, const float* u, int n, float* out) {
  const size_t C = in.curves.size();
  for (int i = 0; i < n; ++i)
    for (size_t c = 0; c < C; ++c) out[i * C + c] = in.curves[c](u[i]);
}

std::array<HermiteSegment, 3> hermite_segments(const HermiteCurve& c, double b, double e) {
  const double d = e - b;
  const float k = static_cast<float>(1.0 / d);  // dp/du → dp/dt
  const double t2 = b + c.u2 * d, t3 = b + c.u3 * d;
  return {HermiteSegment{b, t2, c.p1, c.p2, c.s1 * k, c.s2 * k}, HermiteSegment{t2, t3, c.p2, c.p3, c.s2 * k, c.s3 * k},
          HermiteSegment{t3, e, c.p3, c.p4, c.s3 * k, c.s4 * k}};
}

const char* fit_method_name(FitMethod m) {
  switch (m) {
    case FitMethod::kPaper: return "paper";
    case FitMethod::kLeastSquares: return "lsq";
    case FitMethod::kContinuous: return "continuous";
    case FitMethod::kThirds: return "thirds";
    case FitMethod::kJoint: return "joint";
  }
  return "?";
}

FitMethod parse_fit_method(const std::string& name) {
  for (FitMethod m : kAllFitMethods)
    if (name == fit_method_name(m)) return m;
  throw std::invalid_argument("unknown curve fit '" + name + "' (paper, lsq, continuous, joint or thirds)");
}

std::vector<int> key_frames(const std::vector<double>& times, float fps, int frames, int min_gap) {
  std::vector<int> keys;
  for (double t : times) {
    if (!std::isfinite(t)) continue;
    const long f = std::lround(t * fps);
    if (f < 0 || f >= frames) continue;
    if (!keys.empty() && f < keys.back() + min_gap) continue;
    keys.push_back(static_cast<int>(f));
  }
  return keys;
}

Eigen::MatrixXf evaluate_curves(const CurveFit& fit, float fps) {
  if (fit.intervals.empty()) return Eigen::MatrixXf();
  const int C = fit.parameters();
  const double begin = fit.intervals.front().begin_s, end = fit.intervals.back().end_s;
  const int T = static_cast<int>(std::floor((end - begin) * fps + 1e-4)) + 1;
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> out(T, C);
  size_t iv = 0;
  for (int k = 0; k < T; ++k) {
    const double t = begin + k / double(fps);
    while (iv + 1 < fit.intervals.size() && t > fit.intervals[iv].end_s + 1e-9) ++iv;
    const CurveInterval& in = fit.intervals[iv];
    const float u = static_cast<float>((t - in.begin_s) / (in.end_s - in.begin_s));
    evaluate_interval(in, &u, 1, out.row(k).data());
  }
  return out;
}

void knot_slopes(CurveFit& fit, int first, int count) {
  const int C = count < 0 ? fit.parameters() : std::min(fit.parameters(), first + count);
  const size_t n = fit.intervals.size();
  if (n == 0) return;
  // Per parameter (each curve has its own inner knots): every interval's first three knots,
  // then the last key; times in seconds.
  std::vector<double> t(3 * n + 1);
  std::vector<float> v(3 * n + 1), m(3 * n + 1);
  for (int c = first; c < C; ++c) {
    for (size_t i = 0; i < n; ++i) {
      const CurveInterval& in = fit.intervals[i];
      const HermiteCurve& k = in.curves[c];
      const double d = in.end_s - in.begin_s;
      t[3 * i] = in.begin_s, t[3 * i + 1] = in.begin_s + k.u2 * d, t[3 * i + 2] = in.begin_s + k.u3 * d;
      v[3 * i] = k.p1, v[3 * i + 1] = k.p2, v[3 * i + 2] = k.p3;
    }
    t.back() = fit.intervals.back().end_s;
    v.back() = fit.intervals.back().curves[c].p4;
    for (size_t k = 0; k < t.size(); ++k) {
      const size_t a = k == 0 ? 0 : k - 1, b = k + 1 == t.size() ? k : k + 1;
      m[k] = t[b] > t[a] ? float((v[b] - v[a]) / (t[b] - t[a])) : 0.0f;
    }
    for (size_t i = 0; i < n; ++i) {
      HermiteCurve& k = fit.intervals[i].curves[c];
      const float d = float(fit.intervals[i].end_s - fit.intervals[i].begin_s);
      k.s1 = m[3 * i] * d, k.s2 = m[3 * i + 1] * d, k.s3 = m[3 * i + 2] * d, k.s4 = m[3 * i + 3] * d;
    }
  }
}

Motion curves_to_motion(const CurveFit& fit, const Skeleton& skeleton, float fps) {
  return from_pose_vectors(evaluate_curves(fit, fps), skeleton, fps);
}

}  // namespace dancenet::motion
