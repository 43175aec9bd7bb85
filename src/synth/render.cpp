// Rendering a synthetic song's notes to audio. Each note is synthesised on its own into the
// mix (additive), with the style's timbres (style_music.hpp): pitch-swept sine kicks,
// filtered-noise snares, claps and hats, band-limited (polyBLEP) saw and square oscillators
// through one-pole filters for basses, pads, stabs and leads, decaying harmonics for pianos
// and plucks.
#include "dancenet/synth/music.hpp"

#include "style_music.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dancenet::synth {
namespace {

constexpr double kTwoPi = 6.283185307179586;

double midi_hz(double pitch) { return 440.0 * std::pow(2.0, (pitch - 69.0) / 12.0); }

// polyBLEP correction of a naive sawtooth's jump (removes most aliasing cheaply).
double blep(double t, double dt) {
  if (t < dt) { t /= dt; return t + t - t * t - 1.0; }
  if (t > 1.0 - dt) { t = (t - 1.0) / dt; return t * t + t + t + 1.0; }
  return 0.0;
}
double saw(double ph, double dt) { return 2.0 * ph - 1.0 - blep(ph, dt); }
double square(double ph, double dt) {
  double ph2 = ph + 0.5;
  if (ph2 >= 1.0) ph2 -= 1.0;
  return 0.5 * (saw(ph, dt) - saw(ph2, dt));
}

// A decaying exponential exp(-t / tau) advanced one sample per call (no exp per sample).
class Decay {
 public:
  Decay(double tau_s, double sr) : factor_(std::exp(-1.0 / (tau_s * sr))) {}
  double next() { const double v = value_; value_ *= factor_; return v; }
 private:
  double factor_, value_ = 1.0;
};

// One note's oscillator, owning its phase. Harmonic timbres (piano, organ, sine) keep
// the fundamental as a rotating phasor (cos x, sin x), advanced by one complex
// multiplication per sample, and sum sin(h·x) through the Chebyshev recurrence
// sin(h x) = 2 cos(x) sin((h-1) x) - sin((h-2) x): no sin or cos per sample.
class Oscillator {
 public:
  Oscillator(Osc kind, double sr) : kind_(kind) {
    for (int h = 1; h <= kHarmonics; ++h) decay_[h - 1] = std::exp(-(1.5 + 2.5 * h) / sr);
  }

  // The next sample, advancing `dt` cycles per sample.
  double next(double dt) {
    const double ph = phase_;
    phase_ += dt;
    phase_ -= std::floor(phase_);
    switch (kind_) {
      case Osc::Saw: return saw(ph, dt);
      case Osc::Square: return square(ph, dt);
      case Osc::Triangle: return 1.0 - 4.0 * std::abs(ph - 0.5);
      case Osc::Guitar: return std::tanh(3.0 * saw(ph, dt)) * 0.8;
      default: break;
    }
    if (dt != step_dt_) {  // the step only changes with vibrato
      step_dt_ = dt;
      step_c_ = std::cos(kTwoPi * dt);
      step_s_ = std::sin(kTwoPi * dt);
    }
    const double s1 = s_, c2 = 2.0 * c_;
    const double c = c_ * step_c_ - s_ * step_s_, s = s_ * step_c_ + c_ * step_s_;
    c_ = c;
    s_ = s;
    if (++count_ % 4096 == 0) {  // keep the phasor on the unit circle
      const double r = 1.0 / std::sqrt(c_ * c_ + s_ * s_);
      c_ *= r;
      s_ *= r;
    }
    double prev = 0, cur = s1, v = 0;
    for (int h = 1; h <= kHarmonics && h * dt < 0.45; ++h) {
      v += cur * weight(h);
      const double nxt = c2 * cur - prev;
      prev = cur;
      cur = nxt;
    }
    return v;
  }

 private:
  static constexpr int kHarmonics = 5;
  // Harmonic h's weight now: a struck string's upper harmonics die first.
  double weight(int h) {
    switch (kind_) {
      case Osc::Piano: { const double w = 1.6 * amp_[h - 1] / h; amp_[h - 1] *= decay_[h - 1]; return w; }
      case Osc::Organ: return (h == 1 || h == 2 || h == 4) ? 0.7 / h : 0.0;
      default: return h == 1 ? 1.0 : h == 2 ? 0.15 : 0.0;  // sine with a touch of second harmonic
    }
  }
  Osc kind_;
  double phase_ = 0, c_ = 1, s_ = 0, step_dt_ = -1, step_c_ = 1, step_s_ = 0;
  long count_ = 0;
  double amp_[kHarmonics] = {1, 1, 1, 1, 1};
  double decay_[kHarmonics];
};

double one_pole(double cutoff_hz, double sr) { return 1.0 - std::exp(-kTwoPi * cutoff_hz / sr); }

class Renderer {
 public:
  Renderer(const SongPlan& plan, int sr, uint64_t seed, std::vector<double>& mix)
      : sr_(sr), seed_(seed), tm_(style_music(plan.style).timbre), mix_(mix) {}

  void note(const Note& n, uint64_t index) {
    SynthRng noise(seed_, index);
    switch (n.voice) {
      case Voice::Kick: kick(n); break;
      case Voice::Snare: noise_hit(n, noise, 0.6, 0.14, 1800, 6000, 190, 0.55); break;
      case Voice::Clap: clap(n, noise); break;
      case Voice::HatClosed: noise_hit(n, noise, 0.16, tm_.hat_decay_s, 7000, 0, 0, 0); break;
      case Voice::HatOpen: noise_hit(n, noise, 0.14, 0.22, 6500, 0, 0, 0); break;
      case Voice::Crash: noise_hit(n, noise, 0.22, 1.1, 4500, 0, 0, 0); break;
      case Voice::Shaker: noise_hit(n, noise, 0.07, 0.035, 5000, 9000, 0, 0); break;
      case Voice::Rim: tone_hit(n, 1700, 1700, 0.012, 0.28); break;
      case Voice::Conga: tone_hit(n, midi_hz(n.pitch) * 1.3, midi_hz(n.pitch), 0.16, 0.4); break;
      case Voice::Bass: pitched(n, tm_.bass, 0.38, 0.005, 0.25, 0.6, 0.04, tm_.bass_cutoff_hz, 0, 1); break;
      case Voice::Chord:
        // Detuned pairs thicken the buzzy chord sounds; pianos and organs stay single.
        pitched(n, tm_.chords, 0.085, tm_.chord_attack_s, 0.35, 0.5, 0.12, tm_.chord_cutoff_hz, 0,
                tm_.chords == Osc::Saw || tm_.chords == Osc::Guitar ? 2 : 1);
        break;
      case Voice::Lead:
        pitched(n, tm_.lead, 0.13, 0.01, 0.2, 0.7, 0.08, 4000, tm_.lead_vibrato, 1);
        break;
    }
  }

 private:
  // Adds `len` samples starting at time t0 produced by f(sample offset).
  template <class F>
  void emit(double t0, double len_s, F&& f) {
    const long start = std::lround(t0 * sr_);
    const long n = std::lround(len_s * sr_);
    for (long i = std::max(0L, -start); i < n && start + i < long(mix_.size()); ++i) mix_[start + i] += f(i);
  }

  void kick(const Note& n) {
    const double gain = 0.9 * n.velocity, sweep = tm_.kick_sweep_hz, decay = tm_.kick_decay_s;
    double ph = 0;
    Decay sweep_env(0.035, sr_), amp(decay, sr_);
    emit(n.time_s, 5 * decay, [&](long i) {
      const double t = double(i) / sr_;
      ph += (48.0 + sweep * sweep_env.next()) / sr_;
      const double click = t < 0.004 ? (1.0 - t / 0.004) * 0.4 : 0.0;
      return gain * (std::sin(kTwoPi * ph) * amp.next() + click);
    });
  }

  // Filtered noise (high-passed at hp_hz, optionally low-passed at lp_hz) plus an optional
  // decaying tone (snare body).
  void noise_hit(const Note& n, SynthRng& rng, double gain, double decay, double hp_hz, double lp_hz,
                 double tone_hz, double tone_gain) {
    const double a_hp = one_pole(hp_hz, sr_), a_lp = lp_hz > 0 ? one_pole(lp_hz, sr_) : 1.0;
    double low = 0, lp = 0;
    gain *= n.velocity;
    Decay amp(decay, sr_), body(0.05, sr_);
    emit(n.time_s, 5 * decay, [&](long i) {
      const double x = 2.0 * rng.uniform() - 1.0;
      low += a_hp * (x - low);
      lp += a_lp * ((x - low) - lp);
      double v = lp * amp.next();
      if (tone_hz > 0 && i < 0.25 * sr_) v += tone_gain * std::sin(kTwoPi * tone_hz * i / sr_) * body.next();
      return gain * v;
    });
  }

  void clap(const Note& n, SynthRng& rng) {
    const double a = one_pole(1200, sr_);
    double low = 0;
    emit(n.time_s, 0.35, [&](long i) {
      const double t = double(i) / sr_;
      const double burst = t < 0.03 ? std::exp(-std::fmod(t, 0.01) / 0.003) : std::exp(-(t - 0.03) / 0.08);
      const double x = 2.0 * rng.uniform() - 1.0;
      low += a * (x - low);
      return 0.5 * n.velocity * (x - low) * burst;
    });
  }

  void tone_hit(const Note& n, double f0, double f1, double decay, double gain) {
    double ph = 0;
    Decay sweep(0.02, sr_), amp(decay, sr_);
    emit(n.time_s, 5 * decay, [&](long) {
      ph += (f1 + (f0 - f1) * sweep.next()) / sr_;
      return gain * n.velocity * std::sin(kTwoPi * ph) * amp.next();
    });
  }

  // Oscillator(s) through an attack/decay/sustain/release envelope and a two-pole low-pass
  // whose cutoff opens on the attack. `unison` > 1 adds detuned copies (a pad); `vibrato`
  // is the depth (frequency ratio) of a 5.5 Hz pitch wobble.
  void pitched(const Note& n, Osc kind, double gain, double a, double d, double s, double r,
               double cutoff, double vibrato, int unison) {
    const double f = midi_hz(n.pitch), held = std::max(n.length_s, 0.02);
    std::vector<Oscillator> oscs(unison, Oscillator(kind, sr_));
    Decay to_sustain(d, sr_), opening(0.08 / 16, sr_);  // `opening` advances every 16 samples
    const double release = std::exp(-1.0 / (r * sr_));
    double y1 = 0, y2 = 0, c = 0, level = 0;
    const long attack = std::max(1L, std::lround(a * sr_)), held_n = std::lround(held * sr_);
    gain *= n.velocity;
    emit(n.time_s, held + 4 * r, [&](long i) {
      if (i % 16 == 0) {  // the filter sweep and vibrato are slow: update them every 16 samples
        c = one_pole(cutoff * (1.0 + 2.0 * opening.next()), sr_);
      }
      const double wob = vibrato > 0 ? 1.0 + vibrato * std::sin(kTwoPi * 5.5 * i / sr_) *
                                                 std::min(1.0, double(i) / (0.3 * sr_))
                                     : 1.0;
      double v = 0;
      for (int u = 0; u < unison; ++u) v += oscs[u].next(f * wob * (1.0 + 0.006 * u) / sr_);
      y1 += c * (v - y1);
      y2 += c * (y1 - y2);  // two poles: a gentler, more analogue roll-off
      if (i < attack) level = double(i) / attack;
      else if (i < held_n) level = s + (1.0 - s) * to_sustain.next();
      else level *= release;
      return gain * y2 * level;
    });
  }

  const int sr_;
  const uint64_t seed_;
  const Timbre& tm_;
  std::vector<double>& mix_;
};

}  // namespace

std::vector<float> render_song(const SongPlan& plan, const std::vector<Note>& notes, int sample_rate,
                               uint64_t noise_seed) {
  if (sample_rate < 8000 || sample_rate > 96000)
    throw std::runtime_error("synth: sample rate " + std::to_string(sample_rate) + " Hz is outside 8000..96000");
  const size_t n = static_cast<size_t>(std::llround(plan.duration_s * sample_rate));
  std::vector<double> mix(n, 0.0);
  Renderer r(plan, sample_rate, noise_seed, mix);
  for (size_t i = 0; i < notes.size(); ++i) r.note(notes[i], i);

  return master(mix, sample_rate, 1.5);
}

std::vector<float> master(const std::vector<double>& mix, int sample_rate, double drive) {
  const size_t n = mix.size();
  double peak = 1e-9;
  if (drive > 0)
    for (double v : mix) peak = std::max(peak, std::abs(v));
  const size_t fade_in = sample_rate / 200, fade_out = std::min<size_t>(n / 4, sample_rate / 2);
  std::vector<float> out(n);
  double out_peak = 1e-9;
  for (size_t i = 0; i < n; ++i) {
    double v = drive > 0 ? std::tanh(drive * mix[i] / peak) : mix[i];
    if (i < fade_in) v *= double(i) / fade_in;
    if (i + fade_out > n) v *= double(n - i) / fade_out;
    out[i] = float(v);
    out_peak = std::max(out_peak, std::abs(v));
  }
  const float scale = float(0.89 / out_peak);
  for (float& v : out) v *= scale;
  return out;
}

}  // namespace dancenet::synth
