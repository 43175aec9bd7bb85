// Beats on the notes' attacks (attacks.hpp): the latency of a known offset, and tracked beats
// of the synthetic corpus's soft-attack instruments moved onto the written beats.
#include "dancenet/audio/attacks.hpp"

#include "common/synth_corpus.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>

#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/features.hpp"

namespace dancenet::audio {
namespace {

TEST(Attacks, LatencyOfBeatsPlacedAfterTheNotes) {
  // A note every 0.5 s whose energy jumps at its start and decays; the "beats" are 20 ms late.
  const double block_s = double(kEnergyBlock) / kSampleRate;
  std::vector<float> energy(size_t(20.0 / block_s), 1e-6f);
  std::vector<double> beats;
  for (double t = 1.0; t < 19.0; t += 0.5) {
    for (size_t j = size_t(t / block_s), k = 0; j < energy.size() && k < 100; ++j, ++k)
      energy[j] += float(std::exp(-double(k) / 30.0));
    beats.push_back(t + 0.02);
  }
  EXPECT_NEAR(attack_latency(energy, beats), -0.02, block_s);
  EXPECT_EQ(attack_latency(energy, {beats.begin(), beats.begin() + 5}), 0.0);  // too few beats
  EXPECT_EQ(attack_latency({}, beats), 0.0);
}

// Median signed error (s) of the estimates matched within 70 ms to the true beats.
double median_error(const std::vector<double>& truth, const std::vector<double>& est) {
  std::vector<double> err;
  for (double t : truth) {
    const auto it = std::min_element(est.begin(), est.end(), [&](double a, double b) { return std::abs(a - t) < std::abs(b - t); });
    if (it != est.end() && std::abs(*it - t) < 0.07) err.push_back(*it - t);
  }
  std::nth_element(err.begin(), err.begin() + err.size() / 2, err.end());
  return err.empty() ? 1.0 : err[err.size() / 2];
}

TEST(Attacks, TrackedBeatsLandOnTheWrittenBeats) {
  const test::SynthCorpus& corpus = test::synth_corpus({8, 30, 11});
  const nlohmann::json index = nlohmann::json::parse(std::ifstream(corpus.root + "/index.json"));
  std::vector<double> aligned, raw;
  BeatOptions off;
  off.align_attacks = false;
  for (const auto& item : index["items"]) {
    const auto truth = nlohmann::json::parse(std::ifstream(corpus.root + "/" + item["beats"].get<std::string>()))["beats"]
                           .get<std::vector<double>>();
    const Analysis a = analyze_file(corpus.root + "/" + item["music"].get<std::string>());
    aligned.push_back(median_error(truth, track_beats(a).beats));
    raw.push_back(median_error(truth, track_beats(a, off).beats));
  }
  std::sort(aligned.begin(), aligned.end());
  std::sort(raw.begin(), raw.end());
  std::printf("  median beat error: %+.1f ms aligned, %+.1f ms at the onset peaks\n", 1000 * aligned[4], 1000 * raw[4]);
  EXPECT_LT(std::abs(aligned[aligned.size() / 2]), 0.006);
  EXPECT_GT(raw[raw.size() / 2], 0.008);  // without the alignment the beats are late
}

}  // namespace
}  // namespace dancenet::audio
