// Checkpoints: safetensors files (core's reader/writer) holding every parameter of one
// or both stages under the reference's names ("s1.encoder.in_proj.weight",
// "s2.disc.head.2.bias", ...), each stage's normalisation when it is not the identity
// ("sK.norm.output.mean/std", "s2.norm.key.mean/std"; normalisation.hpp), with __metadata__:
//   "config"        the model config JSON (text)
//   "stages"        the stages present, JSON array text, e.g. "[1,2]"
//   "stage"         the stage, when there is just one (as the reference writes it)
//   "feature_stats" JSON text {"1": {"mean": [...], "std": [...]}, "2": {...}}: the
//                   dataset statistics that standardise each stage's input features
//   "format"        "dancenet-1"
// plus any extra string entries the caller adds (training step, dataset name, ...).
// The reference's exported weights (format "dancenet-ref-1") load too.
#pragma once

#include "dancenet/model/stage_model.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace dancenet::model {

inline constexpr const char* kCheckpointFormat = "dancenet-1";

struct FeatureStats {
  std::vector<float> mean, stddev;  // per input feature of the stage (in_dim each)
};

struct Checkpoint {
  std::unique_ptr<StageModel> stage1, stage2;  // null when absent from the file
  std::map<int, FeatureStats> feature_stats;   // by stage
  std::map<std::string, std::string> metadata; // everything in __metadata__
  bool has_discriminator = false;              // every disc parameter was in the file
  const StageModel& stage(int s) const;        // throws when absent
};

// Writes atomically. All stages must share one config. Throws on an empty list, stats of
// the wrong width, or NaN/Inf statistics.
void save_checkpoint(const std::string& path, const std::vector<const StageModel*>& stages,
                     const std::map<int, FeatureStats>& feature_stats = {},
                     const std::map<std::string, std::string>& extra_metadata = {});

// Throws std::runtime_error naming the file and the problem (not a checkpoint, no config,
// missing or mis-shaped parameters, NaN weights, bad statistics).
Checkpoint load_checkpoint(const std::string& path);

}  // namespace dancenet::model
