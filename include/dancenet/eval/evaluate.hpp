// The whole evaluation: scores a set of generated dances against the ground-truth dances of
// the same songs and returns a table in the layout of DanceNet3D's Table 1 (NPSS, PFD, VFD,
// PVar, BC) followed by the field's other metrics (BA, FID_k, FID_g, Div_k, Div_g, PFC), with
// the ground-truth row (ground truth scored against itself) for reference.
//
// Pairing: generated[i] is the dance made for the song of ground_truth[i]; NPSS compares each
// pair over their common first min(T_gen, T_gt) frames of the joint parameters. BC and BA of a
// dance use that dance's own `beats` (the music beats of its song). PVar compares dances
// over their common length (distribution.hpp). FID/Div features follow Bailando's
// preprocessing (features.hpp). Definitions: npss.hpp, distribution.hpp, beats.hpp,
// features.hpp, fid.hpp, pfc.hpp.
#pragma once

#include "dancenet/eval/beats.hpp"
#include "dancenet/eval/features.hpp"
#include "dancenet/eval/npss.hpp"
#include "dancenet/eval/sequence.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace dancenet::eval {

struct EvalOptions {
  NpssSpectrum npss_spectrum = NpssSpectrum::kPower;
  BeatAlignVariant beat_align = BeatAlignVariant::kFact;  // the AIST++ definition
  double beat_sigma_frames = 3.0;                        // σ of BC and BA
  FeatureOptions features;                                // FID/Div features
};

// Column order of the table: Table 1's, then the rest. "BA" is the chosen variant.
const std::vector<std::string>& metric_names();

struct EvalRow {
  std::vector<std::pair<std::string, double>> values;  // in metric_names() order
  double at(const std::string& metric) const;          // throws for an unknown name
};

struct EvalTable {
  EvalRow generated;     // generated against ground truth
  EvalRow ground_truth;  // ground truth against itself (NPSS, PFD, VFD, FID are 0 by definition)
  std::vector<std::pair<std::string, EvalRow>> baselines;  // add_baselines: "mean pose", "random key poses"
  int songs = 0;
  EvalOptions options;
};

// Scores `generated` against `ground_truth` (same count ≥ 2, 24 SMPL joints, parameters
// filled). Throws std::runtime_error naming the dance and the problem on bad input.
EvalTable evaluate(const std::vector<Sequence>& generated, const std::vector<Sequence>& ground_truth,
                   const EvalOptions& options = {});

// Scores the trivial baselines of baselines.hpp against `ground_truth` with the table's
// options and appends them as rows "mean pose" and "random key poses" (seeded).
void add_baselines(EvalTable& table, const std::vector<Sequence>& ground_truth, unsigned seed = 0);

// {"metrics": {NPSS, PFD, …}, "ground_truth": {…}, "songs": N, "options": {…}} (docs/design.md's
// eval --json), plus "baselines": {"mean pose": {…}, …} when baselines were added.
nlohmann::json to_json(const EvalTable& table);

// A fixed-width text table with the rows "generated", "ground truth" and any baselines.
std::string format_table(const EvalTable& table);

}  // namespace dancenet::eval
