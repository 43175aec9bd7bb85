// The metrics.jsonl log (see metrics.hpp).
#include "dancenet/train/metrics.hpp"

#include "dancenet/core/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace dancenet::train {

MetricsLog::MetricsLog(std::string path) : path_(std::move(path)) {
  file_ = std::fopen(path_.c_str(), "a");
  if (!file_) throw std::runtime_error(path_ + ": cannot open metrics log: " + std::strerror(errno));
}

MetricsLog::~MetricsLog() {
  if (file_) std::fclose(file_);
}

void MetricsLog::append(const nlohmann::json& line) {
  const std::string text = line.dump() + "\n";
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() || std::fflush(file_) != 0)
    throw std::runtime_error(path_ + ": cannot write metrics log (disk full?)");
}

std::vector<nlohmann::json> MetricsLog::read(const std::string& path) {
  std::vector<nlohmann::json> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    auto j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (j.is_object()) out.push_back(std::move(j));
  }
  return out;
}

void MetricsLog::truncate_after(const std::string& path, const std::map<int, long>& done) {
  std::string kept;
  for (const auto& j : read(path)) {
    const auto it = done.find(j.value("stage", 0));
    if (it != done.end() && j.value("step", 0L) <= it->second) kept += j.dump() + "\n";
  }
  core::write_file_atomically(path, kept);
}

}  // namespace dancenet::train
