// Fitting the bar model (bars.hpp) to songs whose bars are known.
//
// Each song is one example: its beats' cues and the grid its true downbeats lie on. The fit
// maximises the softmax probability of the true grid among all grids, summed over the songs
// (a conditional logit), with an L2 penalty on the weights and a hundredth of it on the meters'
// biases. The loss is strictly convex, so Newton's method reaches its one minimum from the zero
// model in a few steps.
#pragma once

#include <vector>

#include "dancenet/audio/bars.hpp"

namespace dancenet::audio {

struct BarExample {
  BarCues cues;
  BarGrid truth;
};

// The grid (among `meters`' grids) whose downbeats match `downbeats` best by beat_f_measure
// (downbeats before 5 s not counted), or beats_per_bar 0 when none matches at least `min_f`
// (a bar of another meter, beats at another metrical level, fewer than two bars of beats).
BarGrid true_bar_grid(const std::vector<double>& beats, const std::vector<double>& downbeats,
                      const std::vector<int>& meters, double min_f = 0.7);

struct BarFitOptions {
  std::vector<int> meters = {3, 4};
  double l2 = 3.0;          // penalty on the squared weights (a hundredth of it on the biases)
  int max_steps = 50;       // Newton steps; each solves one small linear system
  double tolerance = 1e-9;  // stop when the step's loss decrease is below this
};

struct BarFit {
  BarModel model;
  double loss = 0;  // the penalised loss at the fitted model
  int steps = 0;
};

// Examples whose truth is not a grid of opt.meters that their beats are enough for are
// skipped. Throws std::invalid_argument when none is left.
BarFit fit_bar_model(const std::vector<BarExample>& examples, const BarFitOptions& opt = {});

// The penalised loss and its gradient at `model` (parameters in the order fit_bar_model
// packs them: each meter's position weights row by row, its repeat weights, then the biases
// of all meters but the first, relative to the first's), for the fit's tests.
double bar_fit_loss(const BarModel& model, const std::vector<BarExample>& examples, double l2,
                    std::vector<double>* gradient = nullptr);

}  // namespace dancenet::audio
