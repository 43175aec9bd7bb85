// The loss-curve picture written into RUNDIR at the end of training: one SVG panel per
// stage with the generator, discriminator and reconstruction losses over steps, and the
// test split's reconstruction error (with its mean-pose baseline) and the free-running
// dances' variance ratios (generate/validation.hpp) as points.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace dancenet::train {

// Renders metrics.jsonl lines (MetricsLog::read) as a standalone SVG document.
std::string loss_curve_svg(const std::vector<nlohmann::json>& metrics);

// Reads `metrics_path` and writes the SVG to `svg_path` atomically.
void write_loss_curve(const std::string& metrics_path, const std::string& svg_path);

}  // namespace dancenet::train
