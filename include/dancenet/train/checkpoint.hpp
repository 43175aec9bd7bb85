// Training checkpoints: the State of every stage trained so far plus JSON metadata (the
// model config, feature statistics, loop counters, format version), in one safetensors
// file (8-byte little-endian header length, JSON header with "__metadata__", raw F32
// data), so Python tools can read it. Written atomically: a kill during a save leaves the
// previous checkpoint intact.
#pragma once

#include "dancenet/train/trainee.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace dancenet::train {

inline constexpr int kCheckpointVersion = 1;

struct Checkpoint {
  State state;
  nlohmann::json meta = nlohmann::json::object();  // stored as strings in __metadata__
};

void save_checkpoint(const std::string& path, const Checkpoint& ckpt);
// Throws std::runtime_error naming `path` on a missing, truncated or corrupt file.
Checkpoint load_checkpoint(const std::string& path);

}  // namespace dancenet::train
