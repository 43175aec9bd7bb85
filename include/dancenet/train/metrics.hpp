// RUNDIR/metrics.jsonl: one JSON object per line, appended and flushed as training goes.
// Training lines: {"step","stage","loss_g","loss_d","loss_rec","lr","time_s"} (losses are
// means over the steps since the previous line); validation lines add "split":"test" with
// "rec_error" and "baseline_rec_error" (the mean-pose/mean-curve predictor's error).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace dancenet::train {

class MetricsLog {
 public:
  // Opens `path` for appending (created when absent).
  explicit MetricsLog(std::string path);
  ~MetricsLog();
  MetricsLog(const MetricsLog&) = delete;
  MetricsLog& operator=(const MetricsLog&) = delete;
  void append(const nlohmann::json& line);
  const std::string& path() const { return path_; }

  // Every parseable line of a metrics file (a torn last line from a kill is ignored).
  static std::vector<nlohmann::json> read(const std::string& path);
  // Rewrites `path` atomically keeping, for each stage, only lines up to the step given in
  // `done` (stages absent from it: none) — what a resume from a checkpoint with those
  // counters must see, so the log never shows a step twice.
  static void truncate_after(const std::string& path, const std::map<int, long>& done);

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
};

}  // namespace dancenet::train
