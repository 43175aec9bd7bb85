// Renders a synthetic song: a drum kit, a bass line and a chord pad over a fixed grid,
// with small timing and loudness variations so it is not a metronome.
#include "dancenet/synth/groove_song.hpp"

#include "dancenet/synth/reverb.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace dancenet::synth {
namespace {

class Renderer {
 public:
  Renderer(size_t n, int rate, uint64_t seed) : out(n, 0.0f), rate_(rate), rng_(seed) {}

  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  double noise() { return std::normal_distribution<double>(0.0, 1.0)(rng_); }

  // Kick: a sine sweeping 150 → 50 Hz with a fast decay.
  void kick(double t, double gain) {
    double phase = 0;
    render(t, 0.35, [&](double u) {
      double f = 50.0 + 100.0 * std::exp(-u / 0.03);
      phase += 2 * M_PI * f / rate_;
      return gain * std::exp(-u / 0.12) * std::sin(phase);
    });
  }

  // Snare: a 190 Hz body and a high-passed noise burst.
  void snare(double t, double gain) {
    double prev = 0;
    render(t, 0.25, [&](double u) {
      double n = noise(), hp = n - prev;
      prev = n;
      return gain * (0.5 * std::exp(-u / 0.04) * std::sin(2 * M_PI * 190 * u) + 0.35 * std::exp(-u / 0.07) * hp);
    });
  }

  // Closed hi-hat: differentiated noise, very short.
  void hihat(double t, double gain) {
    double p1 = 0, p2 = 0;
    render(t, 0.06, [&](double u) {
      double n = noise(), hp = n - 2 * p1 + p2;
      p2 = p1, p1 = n;
      return gain * 0.15 * std::exp(-u / 0.015) * hp;
    });
  }

  // A plucked bass note (fundamental and two harmonics).
  void bass(double t, double length, double freq, double gain) {
    render(t, length, [&](double u) {
      double env = std::min(1.0, u / 0.005) * std::exp(-u / 0.25);
      double w = 2 * M_PI * freq * u;
      return gain * env * (std::sin(w) + 0.4 * std::sin(2 * w) + 0.15 * std::sin(3 * w));
    });
  }

  // A chord: a few harmonics per note, soft attack, slow decay.
  void chord(double t, double length, const std::vector<double>& freqs, double gain) {
    render(t, length, [&](double u) {
      double env = std::min(1.0, u / 0.02) * std::exp(-u / 1.2) * std::min(1.0, (length - u) / 0.05);
      double s = 0;
      for (double f : freqs)
        for (int h = 1; h <= 3; ++h) s += std::sin(2 * M_PI * f * h * u) / (h * h);
      return gain * env * s / freqs.size();
    });
  }

  std::vector<float> out;

 private:
  template <class F>
  void render(double t, double length, F&& f) {
    long start = std::lround(t * rate_);
    long n = std::lround(length * rate_);
    for (long i = 0; i < n; ++i) {
      long k = start + i;
      if (k < 0) continue;
      if (k >= long(out.size())) break;
      out[k] += float(f(double(i) / rate_));
    }
  }
  int rate_;
  std::mt19937_64 rng_;
};

double midi_hz(double note) { return 440.0 * std::pow(2.0, (note - 69) / 12.0); }

}  // namespace

GrooveSong make_song(const SongSpec& spec) {
  if (!(spec.bpm >= 20 && spec.bpm <= 400)) throw std::invalid_argument("make_song: bpm must be in 20..400");
  if (spec.end_bpm != 0 && !(spec.end_bpm >= 20 && spec.end_bpm <= 400))
    throw std::invalid_argument("make_song: end_bpm must be 0 (constant tempo) or in 20..400");
  if (spec.beats_per_bar != 3 && spec.beats_per_bar != 4)
    throw std::invalid_argument("make_song: beats_per_bar must be 3 or 4");
  if (!(spec.seconds > 0) || spec.leading_silence < 0 || spec.seconds + spec.leading_silence > 4 * 3600)
    throw std::invalid_argument("make_song: bad length");
  if (!(spec.reverb_seconds >= 0 && spec.reverb_seconds <= 10))
    throw std::invalid_argument("make_song: reverb_seconds must be in 0..10");
  const int rate = spec.sample_rate;
  const size_t n = size_t(std::ceil((spec.leading_silence + spec.seconds) * rate));
  Renderer r(n, rate, spec.seed);
  const int bar = spec.beats_per_bar;
  // I–V–vi–IV in a random key (MIDI root of the chord, major/minor).
  const int key = 48 + int(r.uniform(0, 12));
  const int roots[4] = {0, 7, 9, 5};
  const bool minor[4] = {false, false, true, false};

  GrooveSong song;
  song.sample_rate = rate;
  const double end = spec.leading_silence + spec.seconds;
  // The tempo at time t: constant, or ramping linearly from bpm to end_bpm over the music.
  auto bpm_at = [&](double t) {
    return spec.end_bpm > 0 ? spec.bpm + (spec.end_bpm - spec.bpm) * (t - spec.leading_silence) / spec.seconds
                            : spec.bpm;
  };
  double ramp_t = spec.leading_silence;
  for (int i = 0;; ++i) {
    // A constant tempo's grid is computed directly, not summed, so it carries no rounding.
    const double t0 = spec.end_bpm > 0 ? ramp_t : spec.leading_silence + i * 60.0 / spec.bpm;
    const double beat = 60.0 / bpm_at(t0);
    ramp_t += beat;
    if (t0 >= end - 0.05) break;
    song.beats.push_back(t0);
    const int pos = i % bar, chord_index = (i / bar) % 4;
    auto jitter = [&] { return r.uniform(-0.004, 0.004); };
    auto vel = [&] { return r.uniform(0.85, 1.0); };
    const double root = key + roots[chord_index];
    const double bass_hz = midi_hz(root - 12 + (pos % 2 ? 7 : 0));  // root, fifth on weak beats
    auto eighth = [&] { return t0 + spec.swing * beat + jitter(); };
    const Groove groove = bar == 3 ? Groove::kBackbeat : spec.groove;  // 3/4: a waltz's bass
    if (bar == 3) {
      if (pos == 0) r.kick(t0 + jitter(), 0.9 * vel());
      else r.snare(t0 + jitter(), 0.55 * vel());
    } else if (groove == Groove::kBackbeat || groove == Groove::kDrivingEighths) {
      if (pos == 0 || pos == 2) r.kick(t0 + jitter(), 0.9 * vel());
      if (pos == 1 || pos == 3) r.snare(t0 + jitter(), 0.8 * vel());
      if (pos == 2 && (i / bar) % 2 == 1) r.kick(eighth(), 0.6 * vel());
    } else {
      r.kick(t0 + jitter(), 0.9 * vel());
      if (groove == Groove::kFourOnFloor && pos % 2 == 1) r.snare(t0 + jitter(), 0.6 * vel());
      if (groove == Groove::kDembow)
        r.snare(t0 + (pos % 2 == 0 ? 0.75 : 0.5) * beat + jitter(), 0.7 * vel());
    }
    r.hihat(t0 + jitter(), 0.6 * vel());
    r.hihat(eighth(), 0.35 * vel());
    const double note = groove == Groove::kDrivingEighths ? 0.45 * beat : 0.9 * beat;
    if (groove != Groove::kFourOnFloor) r.bass(t0 + jitter(), note, bass_hz, 0.35 * vel());
    if (groove == Groove::kFourOnFloor || groove == Groove::kDrivingEighths) r.bass(eighth(), note, bass_hz, 0.35 * vel());
    // Chords at each bar start.
    if (pos == 0) {
      std::vector<double> f = {midi_hz(root + 12), midi_hz(root + 12 + (minor[chord_index] ? 3 : 4)),
                               midi_hz(root + 19)};
      r.chord(t0, bar * beat, f, 0.3);
    }
  }
  if (spec.reverb_seconds > 0) add_reverberation(r.out, rate, spec.reverb_seconds, spec.seed);
  if (std::isfinite(spec.noise_db)) {
    const double sigma = std::pow(10.0, spec.noise_db / 20.0);
    const size_t from = size_t(spec.leading_silence * rate);
    for (size_t k = from; k < n; ++k) r.out[k] += float(sigma * r.noise());
  }
  float peak = 0;
  for (float v : r.out) peak = std::max(peak, std::abs(v));
  if (peak > 0.95f)
    for (float& v : r.out) v *= 0.95f / peak;
  song.samples = std::move(r.out);
  return song;
}

}  // namespace dancenet::synth
