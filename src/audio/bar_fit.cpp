// The bar model's fit: a conditional logit over each song's bar grids, by Newton's method
// (bar_fit.hpp).
#include "dancenet/audio/bar_fit.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bar_grid.hpp"
#include "dancenet/audio/beats.hpp"

namespace dancenet::audio {
namespace {

// The biases' share of the penalty: small, so a meter's prior follows the data, yet enough to
// keep it finite when every song is of one meter (the loss would then fall without end as
// the other meter's bias went to −∞).
constexpr double kBiasShare = 0.01;

// Where each meter's weights start in the parameter vector, and where the biases start.
struct Layout {
  std::vector<int> meters, offset;
  int biases = 0, size = 0;
  explicit Layout(const std::vector<int>& m) : meters(m) {
    for (int b : meters) offset.push_back(biases), biases += (b + 1) * kNumBarCues;
    size = biases + std::max(0, int(meters.size()) - 1);
  }
  int index(int beats_per_bar) const {
    return int(std::find(meters.begin(), meters.end(), beats_per_bar) - meters.begin());
  }
};

// One example's grids as rows of a matrix in parameter space, and which row is the truth.
struct Candidates {
  Eigen::MatrixXd x;
  int truth = -1;
};

Candidates candidates(const Layout& layout, const BarExample& e) {
  const std::vector<BarGrid> grids = bar_grids(layout.meters, int(e.cues.rows()));
  Candidates c;
  c.x = Eigen::MatrixXd::Zero(int(grids.size()), layout.size);
  for (int r = 0; r < int(grids.size()); ++r) {
    const BarGrid& g = grids[r];
    const int j = layout.index(g.beats_per_bar);
    const Eigen::VectorXd f = grid_features(e.cues, g);
    c.x.row(r).segment(layout.offset[j], f.size()) = f.transpose();
    if (j > 0) c.x(r, layout.biases + j - 1) = 1.0;
    if (g.beats_per_bar == e.truth.beats_per_bar && g.phase == e.truth.phase) c.truth = r;
  }
  return c;
}

Eigen::VectorXd pack(const Layout& layout, const BarModel& model) {
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(layout.size);
  for (const MeterTemplate& t : model.meters) {
    const int j = layout.index(t.beats_per_bar);
    if (j == int(layout.meters.size())) continue;
    theta.segment(layout.offset[j], (t.beats_per_bar + 1) * kNumBarCues) = template_vector(t);
    if (j > 0) theta(layout.biases + j - 1) = t.bias - model.meters.front().bias;
  }
  return theta;
}

BarModel unpack(const Layout& layout, const Eigen::VectorXd& theta) {
  BarModel model;
  for (int j = 0; j < int(layout.meters.size()); ++j) {
    MeterTemplate t;
    const int m = t.beats_per_bar = layout.meters[j];
    t.position_weights.resize(m, kNumBarCues);
    for (int k = 0; k < m; ++k)
      t.position_weights.row(k) = theta.segment(layout.offset[j] + k * kNumBarCues, kNumBarCues).transpose();
    t.repeat_weights = theta.segment(layout.offset[j] + m * kNumBarCues, kNumBarCues).transpose();
    t.bias = j > 0 ? theta(layout.biases + j - 1) : 0.0;
    model.meters.push_back(t);
  }
  return model;
}

// The penalised loss at theta; with `gradient` and `hessian`, those too.
// The penalty on each parameter: l2 on the weights, l2 · kBiasShare on the biases.
Eigen::VectorXd penalties(const Layout& layout, double l2) {
  Eigen::VectorXd pen = Eigen::VectorXd::Constant(layout.size, l2);
  pen.tail(layout.size - layout.biases).setConstant(l2 * kBiasShare);
  return pen;
}

double loss_at(const Layout& layout, const std::vector<Candidates>& data, double l2, const Eigen::VectorXd& theta,
               Eigen::VectorXd* gradient, Eigen::MatrixXd* hessian) {
  const Eigen::VectorXd pen = penalties(layout, l2);
  double loss = (pen.array() * theta.array().square()).sum();
  if (gradient) *gradient = 2 * pen.cwiseProduct(theta);
  if (hessian) {
    hessian->setZero(layout.size, layout.size);
    hessian->diagonal() = 2 * pen;
  }
  for (const Candidates& c : data) {
    const Eigen::VectorXd s = c.x * theta;
    const double top = s.maxCoeff();
    const Eigen::VectorXd e = (s.array() - top).exp();
    const double z = e.sum();
    loss += top + std::log(z) - s(c.truth);
    if (!gradient && !hessian) continue;
    const Eigen::VectorXd p = e / z;
    const Eigen::VectorXd mean = c.x.transpose() * p;
    if (gradient) *gradient += mean - c.x.row(c.truth).transpose();
    if (hessian) *hessian += c.x.transpose() * p.asDiagonal() * c.x - mean * mean.transpose();
  }
  return loss;
}

std::vector<Candidates> usable(const Layout& layout, const std::vector<BarExample>& examples) {
  std::vector<Candidates> data;
  for (const BarExample& e : examples) {
    Candidates c = candidates(layout, e);
    if (c.truth >= 0) data.push_back(std::move(c));
  }
  return data;
}

}  // namespace

BarGrid true_bar_grid(const std::vector<double>& beats, const std::vector<double>& downbeats,
                      const std::vector<int>& meters, double min_f) {
  BarGrid best{0, 0};
  double best_f = min_f;
  for (const BarGrid& g : bar_grids(meters, int(beats.size()))) {
    const double f = beat_f_measure(downbeats, grid_downbeats(beats, g));
    if (f > best_f || (best.beats_per_bar == 0 && f >= min_f)) best_f = f, best = g;
  }
  return best;
}

double bar_fit_loss(const BarModel& model, const std::vector<BarExample>& examples, double l2,
                    std::vector<double>* gradient) {
  std::vector<int> meters;
  for (const MeterTemplate& t : model.meters) meters.push_back(t.beats_per_bar);
  const Layout layout(meters);
  const std::vector<Candidates> data = usable(layout, examples);
  Eigen::VectorXd g;
  const double loss = loss_at(layout, data, l2, pack(layout, model), gradient ? &g : nullptr, nullptr);
  if (gradient) gradient->assign(g.data(), g.data() + g.size());
  return loss;
}

BarFit fit_bar_model(const std::vector<BarExample>& examples, const BarFitOptions& opt) {
  const Layout layout(opt.meters);
  const std::vector<Candidates> data = usable(layout, examples);
  if (data.empty()) throw std::invalid_argument("fit_bar_model: no song's bars are of the candidate meters");
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(layout.size), g;
  Eigen::MatrixXd h;
  BarFit fit;
  double loss = loss_at(layout, data, opt.l2, theta, &g, &h);
  while (fit.steps < opt.max_steps) {
    // A little ridge keeps the biases' block solvable when one meter has no example.
    h.diagonal().array() += 1e-9;
    const Eigen::VectorXd step = h.ldlt().solve(g);
    // Backtracking: the full Newton step is taken whenever it lowers the loss.
    double t = 1, next = loss;
    Eigen::VectorXd tried;
    for (int halvings = 0; halvings < 30; ++halvings, t /= 2) {
      tried = theta - t * step;
      next = loss_at(layout, data, opt.l2, tried, nullptr, nullptr);
      if (next < loss) break;
    }
    if (!(next < loss)) break;
    const double decrease = loss - next;
    theta = tried;
    ++fit.steps;
    loss = loss_at(layout, data, opt.l2, theta, &g, &h);
    if (decrease < opt.tolerance) break;
  }
  fit.model = unpack(layout, theta);
  fit.loss = loss;
  return fit;
}

}  // namespace dancenet::audio
