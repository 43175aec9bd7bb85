// The probabilistic choreography grammar (see choreography.hpp).
#include "dancenet/synth/choreography.hpp"

#include "dancenet/synth/authored_moves.hpp"
#include "dancenet/synth/real_moves.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>

namespace dancenet::synth {
namespace {

// Joints weighted by how much of the body they carry, for the pose distance of a join.
constexpr float kJoinWeight[kMoveJoints] = {2, 2, 2, 1.5, 1, 1, 1.5, 0.5, 0.5, 1.5, 0.2, 0.2,
                                            0.5, 0.5, 0.5, 0.5, 1, 1, 0.7, 0.7, 0.3, 0.3, 0.1, 0.1};

float join_distance(const JointRotations& end, const JointRotations& start) {
  float d = kJoinWeight[0] * unturned(end[0]).angularDistance(unturned(start[0]));
  for (int j = 1; j < kMoveJoints; ++j) d += kJoinWeight[j] * end[j].angularDistance(start[j]);
  return d;
}

// Where the dancer is: for the homing cost.
struct Place {
  float heading = 0;
  Eigen::Vector2f position{0, 0};
};

class Choreographer {
 public:
  Choreographer(const SongPlan& plan, const MoveLibrary& lib, SynthRng& rng) : plan_(plan), lib_(lib), rng_(rng) {
    const int style = static_cast<int>(plan.style);
    // The style's moves and its energy scale (10th and 90th percentile of their energies).
    std::vector<float> energies;
    for (int i = 0; i < int(lib.moves.size()); ++i)
      if (lib.moves[i].style_weight[style] > 0) pool_.push_back(i), energies.push_back(lib.moves[i].energy);
    if (pool_.empty()) throw std::runtime_error(std::string("no move suits the style ") + style_name(plan.style));
    // Real and authored moves share the draws equally, however many of each the library has.
    int real = 0;
    for (int i : pool_) real += lib.moves[i].family == MoveFamily::Real;
    share_.assign(lib.moves.size(), 0.0f);
    for (int i : pool_)
      share_[i] = lib.moves[i].family == MoveFamily::Real ? 1.0f / real : 1.0f / float(pool_.size() - real);
    std::sort(energies.begin(), energies.end());
    energy_lo_ = energies[energies.size() / 10];
    energy_hi_ = energies[energies.size() * 9 / 10];
    // Habits: favourite moves (about 1 in 12 of the style's), danced three times as often.
    favourite_.assign(lib.moves.size(), 1.0f);
    for (int i : pool_)
      if (rng_.chance(1.0 / 12)) favourite_[i] = 3.0f;
    size_ = float(rng_.uniform(0.85, 1.15));
  }

  Choreography run() {
    Choreography c;
    c.habits.lag_s = rng_.uniform(-0.03, 0.03);
    c.habits.lean_deg = float(rng_.uniform(-5, 8));
    c.habits.shoulder_deg = float(rng_.uniform(-6, 6));
    c.habits.elbow_deg = float(rng_.uniform(0, 15));
    c.habits.knee_deg = float(rng_.uniform(0, 18));
    c.habits.head_tilt_deg = float(rng_.uniform(-6, 6));
    c.habits.noise_deg = float(rng_.uniform(0.3, 0.9));
    const int nb = int(plan_.beats.size());
    if (nb == 0) throw std::runtime_error("choreograph: the song plan has no beats");
    const int phrase_beats = 2 * plan_.meter;
    std::map<std::string, std::vector<std::vector<Step>>> remembered;  // section name → its phrases A, B
    int beat = 0;
    for (const Section& sec : plan_.sections) {
      const int first = sec.first_bar * plan_.meter, end = std::min(nb, (sec.first_bar + sec.bars) * plan_.meter);
      auto& phrases = remembered[sec.name];
      const bool again = !phrases.empty();
      for (int k = 0; beat < end; ++k) {
        const int length = std::min(phrase_beats, end - beat);
        const int pattern = k % 4;  // A A' B A
        const int which = pattern == 2 ? 1 : 0;
        std::vector<Step> phrase;
        if (length == phrase_beats && int(phrases.size()) > which && (again || pattern != 0 || k > 0)) {
          phrase = vary(phrases[which], beat, pattern == 1 || again);
        } else {
          phrase = compose(beat, length, sec.energy, beat == first);
          if (length == phrase_beats && int(phrases.size()) == which) phrases.push_back(phrase);
        }
        for (Step& s : phrase) advance(s), c.steps.push_back(s);
        beat += length;
      }
    }
    // Beats after the last section (the plan's sections normally cover every beat).
    if (beat < nb) {
      for (Step& s : compose(beat, nb - beat, 0.5, false)) advance(s), c.steps.push_back(s);
    }
    return c;
  }

 private:
  double tempo_cost(const Move& m) const {
    const double r = std::log(plan_.tempo_bpm / m.natural_bpm);
    const double out = plan_.tempo_bpm < m.min_bpm || plan_.tempo_bpm > m.max_bpm ? 2.0 : 0.0;
    return r * r / (0.25 * 0.25) + out;
  }
  double energy_cost(const Move& m, double energy) const {
    const double target = energy_lo_ + (0.15 + 0.85 * energy) * (energy_hi_ - energy_lo_) * size_;
    const double d = (m.energy - target) / (0.35 * (energy_hi_ - energy_lo_) + 1e-6);
    return d * d;
  }
  double home_cost(const Move& m) const {
    const Eigen::Vector3f r = m.root.back();
    const Eigen::Rotation2Df turn(-place_.heading);
    const Eigen::Vector2f end = place_.position + turn * Eigen::Vector2f(r.x(), r.z());
    const double far = std::max(0.0f, end.norm() - 1.0f);
    return 20.0 * far * far;
  }

  // Draws the next move of at most `max_beats` beats after `prev` (or any start).
  int draw(const JointRotations* prev, int max_beats, double energy, bool accent) {
    const int style = static_cast<int>(plan_.style);
    std::vector<int> ids;
    std::vector<double> costs;
    for (int i : pool_) {
      const Move& m = lib_.moves[i];
      if (m.beats > max_beats) continue;
      double cost = tempo_cost(m) + energy_cost(m, energy) + home_cost(m);
      if (prev) cost += 0.8 * join_distance(*prev, m.rotations.front());
      if (accent && m.accent) cost -= 1.0;
      ids.push_back(i);
      costs.push_back(cost);
    }
    if (ids.empty()) throw std::runtime_error("choreograph: no move fits the phrase");
    const double best = *std::min_element(costs.begin(), costs.end());
    std::vector<double> w(ids.size());
    for (size_t k = 0; k < ids.size(); ++k)
      // Squared style weight: a style's own moves dominate it, so styles look apart.
      w[k] = std::pow(lib_.moves[ids[k]].style_weight[style], 2.0f) * favourite_[ids[k]] * share_[ids[k]] *
             std::exp(-(costs[k] - best));
    return ids[rng_.weighted(w)];
  }

  // A new phrase of `length` beats from `beat`.
  std::vector<Step> compose(int beat, int length, double energy, bool accent) {
    std::vector<Step> out;
    const JointRotations* prev = last_ ? &lib_.moves[last_->move].rotations.back() : nullptr;
    for (int b = beat; b < beat + length;) {
      const int m = draw(prev, beat + length - b, energy, accent && b == beat);
      out.push_back({m, b, size_ * float(rng_.uniform(0.9, 1.1))});
      prev = &lib_.moves[m].rotations.back();
      b += lib_.moves[m].beats;
    }
    return out;
  }

  // A remembered phrase danced again from `beat`: one move redrawn, or (sometimes) mirrored.
  std::vector<Step> vary(const std::vector<Step>& phrase, int beat, bool change) {
    std::vector<Step> out = phrase;
    const int shift = beat - phrase.front().first_beat;
    for (Step& s : out) s.first_beat += shift, s.amplitude = size_ * float(rng_.uniform(0.9, 1.1));
    if (!change) return out;
    if (rng_.chance(0.3)) {
      for (Step& s : out) s.move = mirror_of(s.move);
      return out;
    }
    const int k = rng_.below(int(out.size()));
    const JointRotations* prev = k > 0 ? &lib_.moves[out[k - 1].move].rotations.back() : nullptr;
    const int m = draw(prev, lib_.moves[out[k].move].beats, 0.7, false);
    if (lib_.moves[m].beats == lib_.moves[out[k].move].beats) out[k].move = m;
    return out;
  }

  // The library keeps each move next to its mirror image (even index: as made, odd: mirrored).
  static int mirror_of(int move) { return move ^ 1; }

  // Moves the dancer through a placed step (for the homing cost of later draws).
  void advance(const Step& s) {
    const Move& m = lib_.moves[s.move];
    const Eigen::Vector3f r = m.root.back();
    place_.position += Eigen::Rotation2Df(-place_.heading) * Eigen::Vector2f(r.x(), r.z());
    place_.heading += heading_of(m.rotations.back()[0]);
    last_ = s;
  }

  const SongPlan& plan_;
  const MoveLibrary& lib_;
  SynthRng& rng_;
  std::vector<int> pool_;
  std::vector<float> favourite_, share_;
  float energy_lo_ = 0, energy_hi_ = 1, size_ = 1;
  Place place_;
  std::optional<Step> last_;  // the step placed last, none before the first
};

}  // namespace

MoveSource parse_move_source(const std::string& name) {
  if (name == "all") return MoveSource::All;
  if (name == "real") return MoveSource::Real;
  if (name == "authored") return MoveSource::Authored;
  throw std::runtime_error("unknown move source '" + name + "' (all, real or authored)");
}

const char* move_source_name(MoveSource source) {
  return source == MoveSource::All ? "all" : source == MoveSource::Real ? "real" : "authored";
}

const MoveLibrary& move_library(MoveSource source) {
  auto build = [](MoveSource src) {
    MoveLibrary l;
    std::vector<const std::vector<Move>*> parts;
    if (src != MoveSource::Authored) parts.push_back(&shipped_real_moves());
    if (src != MoveSource::Real) parts.push_back(&authored_moves());
    for (const std::vector<Move>* part : parts)
      for (const Move& m : *part) {
        l.moves.push_back(m);
        l.moves.push_back(mirror_move(m));
      }
    return l;
  };
  static const MoveLibrary all = build(MoveSource::All), real = build(MoveSource::Real),
                           authored = build(MoveSource::Authored);
  return source == MoveSource::All ? all : source == MoveSource::Real ? real : authored;
}

Choreography choreograph(const SongPlan& plan, const MoveLibrary& library, SynthRng& rng) {
  return Choreographer(plan, library, rng).run();
}

}  // namespace dancenet::synth
