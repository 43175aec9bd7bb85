// The song-to-file pipeline behind `dancenet generate`, shared with `dancenet bench song`:
// decode → features → beats → stage 1 (key poses) → stage 2 (curves) → motion → export.
#pragma once

#include "dancenet/data/dance.hpp"

#include <cstdint>
#include <string>

namespace dancenet::cli {

struct GenerateArgs {
  std::string music, model, out, start_pose, sampling = "linear";
  uint64_t seed = 0;
  int fps = 30;
  float variation = data::DanceOptions{}.variation;
};

struct GenerateSummary {
  size_t beats = 0;
  double tempo_bpm = 0;
  int frames = 0;
};

// The default model ships in data/ of the source tree the binary was built from.
std::string default_model_path();

// Writes a.out (atomically; nothing on failure). Throws std::runtime_error naming the input
// and the problem: unreadable music, no beats, a wrong or missing model, a missing folder.
GenerateSummary generate_file(const GenerateArgs& a);

}  // namespace dancenet::cli
