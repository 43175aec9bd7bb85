// The synthetic song's ground truth: its beat grid (constant and ramping tempo), grooves
// that differ in sound but share the grid, a hall's reverberation, and refused specs.
#include "dancenet/synth/groove_song.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace dancenet::synth {
namespace {

TEST(GrooveSong, BeatGridFollowsTheTempoAndItsRamp) {
  SongSpec s{.bpm = 100, .seconds = 12, .leading_silence = 1.5};
  GrooveSong constant = make_song(s);
  ASSERT_EQ(constant.beats.size(), 20u);  // 12 s at 0.6 s per beat
  EXPECT_DOUBLE_EQ(constant.beats[0], 1.5);
  EXPECT_DOUBLE_EQ(constant.beats[19], 1.5 + 19 * 0.6);
  EXPECT_EQ(constant.samples.size(), size_t(std::ceil(13.5 * 22050)));

  s.end_bpm = 150;
  GrooveSong ramp = make_song(s);
  const auto& b = ramp.beats;
  ASSERT_GT(b.size(), 20u);
  EXPECT_NEAR(b[1] - b[0], 0.6, 1e-12);
  // The tempo at the last beat is the ramp's value there (linear in time).
  const double last_bpm = 100 + 50 * (b.back() - 1.5) / 12;
  EXPECT_NEAR(60.0 / (b.back() - b[b.size() - 2]), 100 + 50 * (b[b.size() - 2] - 1.5) / 12, 1e-9);
  EXPECT_GT(last_bpm, 140);
  for (size_t i = 2; i < b.size(); ++i) EXPECT_LT(b[i] - b[i - 1], b[i - 1] - b[i - 2]);
}

TEST(GrooveSong, GroovesShareTheGridButNotTheSound) {
  SongSpec s;
  s.seconds = 4;
  const GrooveSong backbeat = make_song(s);
  for (Groove g : {Groove::kFourOnFloor, Groove::kDembow, Groove::kDrivingEighths}) {
    s.groove = g;
    const GrooveSong other = make_song(s);
    EXPECT_EQ(other.beats, backbeat.beats);
    double diff = 0;
    for (size_t i = 0; i < other.samples.size(); ++i) diff += std::abs(other.samples[i] - backbeat.samples[i]);
    EXPECT_GT(diff / other.samples.size(), 1e-3) << int(g);
  }
}

// A hall (SongSpec::reverb_seconds) changes the sound, not the beats.
TEST(GrooveSong, AHallChangesTheSoundNotTheBeats) {
  SongSpec s{.bpm = 90, .seconds = 4};
  const GrooveSong dry = make_song(s);
  s.reverb_seconds = 0.8;
  const GrooveSong wet = make_song(s);
  EXPECT_EQ(wet.beats, dry.beats);
  ASSERT_EQ(wet.samples.size(), dry.samples.size());
  EXPECT_NE(wet.samples, dry.samples);
}

TEST(GrooveSong, RefusesImpossibleSpecs) {
  auto with = [](auto change) {
    SongSpec s;
    change(s);
    return s;
  };
  EXPECT_THROW(make_song(with([](SongSpec& s) { s.bpm = 10; })), std::invalid_argument);
  EXPECT_THROW(make_song(with([](SongSpec& s) { s.end_bpm = 1000; })), std::invalid_argument);
  EXPECT_THROW(make_song(with([](SongSpec& s) { s.end_bpm = NAN; })), std::invalid_argument);
  EXPECT_THROW(make_song(with([](SongSpec& s) { s.beats_per_bar = 5; })), std::invalid_argument);
  EXPECT_THROW(make_song(with([](SongSpec& s) { s.seconds = 0; })), std::invalid_argument);
  for (double rt60 : {-0.1, 11.0, double(NAN)})
    EXPECT_THROW(make_song(with([&](SongSpec& s) { s.reverb_seconds = rt60; })), std::invalid_argument) << rt60;
}

}  // namespace
}  // namespace dancenet::synth
