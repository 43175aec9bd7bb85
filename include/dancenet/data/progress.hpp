// Progress reporting for long work (prepare, train): a redrawn one-line bar with rate and
// ETA when the stream is a terminal, and plain lines no more often than a set interval
// otherwise, so logs of unattended runs stay short.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace dancenet::data {

class Progress {
 public:
  enum class Mode { kAuto, kBar, kLines, kSilent };
  // `label` names the work ("prepare", "train stage 1"); `total` is the number of units;
  // `line_interval_s` is the minimum time between plain lines. kAuto picks kBar when
  // `stream` is a terminal and kLines otherwise.
  Progress(std::string label, long total, std::FILE* stream = stderr, Mode mode = Mode::kAuto,
           double line_interval_s = 10.0);
  // Reports that `done` units are complete; `detail` is appended (e.g. losses).
  void update(long done, const std::string& detail = "");
  // Prints the final state (always, in every mode but kSilent) and ends the bar's line.
  void finish(const std::string& detail = "");
  Mode mode() const { return mode_; }
  // Units per second since construction (or since the `done` given to rebase()).
  double rate(long done) const;
  // Counts rate and ETA from `done` on (a resumed run must not credit earlier steps).
  void rebase(long done);

 private:
  std::string render(long done, const std::string& detail, bool bar) const;
  std::string label_;
  long total_, base_ = 0;
  std::FILE* stream_;
  Mode mode_;
  double line_interval_s_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drawn_ = false;
  long last_line_done_ = -1;  // kLines: what the last line showed (finish() does not repeat it)
};

// "1:02:03" / "4:05" style duration for ETAs.
std::string format_duration(double seconds);

}  // namespace dancenet::data
