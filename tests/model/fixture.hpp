// Test helpers: reading the reference's safetensors exports (tests/fixtures/model) and
// comparing tensors with the parity tolerance.
#pragma once

#include "dancenet/core/tensor.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace dancenet::model::testing {

struct SafetensorsFile {
  std::map<std::string, core::Tensor> tensors;
  std::map<std::string, std::string> metadata;
};

// Minimal F32 safetensors reader for the fixtures (the product code uses core's).
inline SafetensorsFile read_fixture(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open");
  std::vector<char> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  uint64_t n = 0;
  std::memcpy(&n, bytes.data(), 8);
  const auto header = nlohmann::json::parse(std::string(bytes.data() + 8, n));
  SafetensorsFile out;
  for (auto& [name, info] : header.items()) {
    if (name == "__metadata__") {
      for (auto& [k, v] : info.items()) out.metadata[k] = v.get<std::string>();
      continue;
    }
    core::Shape shape = info["shape"].get<core::Shape>();
    const auto off = info["data_offsets"].get<std::vector<uint64_t>>();
    std::vector<float> v((off[1] - off[0]) / 4);
    std::memcpy(v.data(), bytes.data() + 8 + n + off[0], off[1] - off[0]);
    out.tensors[name] = core::Tensor::from_vector(std::move(v), shape);
  }
  return out;
}

struct Comparison {
  double max_abs = 0, worst_rel = 0;  // worst |a−b| / |ref| among elements over the abs floor
  int64_t bad = 0;                    // elements with |a−b| > max(rel·|ref|, abs_floor)
};

inline Comparison compare(const float* a, const float* ref, int64_t n, double rel = 1e-4, double abs_floor = 1e-6) {
  Comparison c;
  for (int64_t i = 0; i < n; ++i) {
    const double d = std::abs(double(a[i]) - ref[i]);
    c.max_abs = std::max(c.max_abs, d);
    if (d > abs_floor) c.worst_rel = std::max(c.worst_rel, d / std::max(std::abs(double(ref[i])), 1e-30));
    if (d > std::max(rel * std::abs(double(ref[i])), abs_floor)) ++c.bad;
  }
  return c;
}

}  // namespace dancenet::model::testing
