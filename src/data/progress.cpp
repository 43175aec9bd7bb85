// Terminal bar / plain-line progress (see progress.hpp).
#include "dancenet/data/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace dancenet::data {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

Progress::Progress(std::string label, long total, std::FILE* stream, Mode mode, double line_interval_s)
    : label_(std::move(label)), total_(std::max(0L, total)), stream_(stream), mode_(mode),
      line_interval_s_(line_interval_s), start_(std::chrono::steady_clock::now()), last_draw_(start_) {
  if (mode_ == Mode::kAuto) mode_ = ::isatty(::fileno(stream_)) ? Mode::kBar : Mode::kLines;
}

void Progress::rebase(long done) {
  base_ = done;
  start_ = std::chrono::steady_clock::now();
}

double Progress::rate(long done) const {
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return s > 0 ? (done - base_) / s : 0.0;
}

std::string Progress::render(long done, const std::string& detail, bool bar) const {
  std::string out = label_ + " ";
  if (bar) {
    constexpr int kWidth = 24;
    const int filled = total_ ? static_cast<int>(kWidth * std::min(done, total_) / total_) : kWidth;
    out += "[" + std::string(filled, '#') + std::string(kWidth - filled, '.') + "] ";
  }
  char buf[96];
  const double r = rate(done);
  std::snprintf(buf, sizeof buf, "%ld/%ld  %.2f/s  ETA %s", done, total_, r,
                r > 0 ? format_duration((total_ - done) / r).c_str() : "?");
  out += buf;
  if (!detail.empty()) out += "  " + detail;
  return out;
}

void Progress::update(long done, const std::string& detail) {
  if (mode_ == Mode::kSilent) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (mode_ == Mode::kBar) {
    if (drawn_ && since < 0.1) return;  // redraw at most 10 times a second
    std::fprintf(stream_, "\r\033[K%s", render(done, detail, true).c_str());
  } else {
    if (since < line_interval_s_) return;
    std::fprintf(stream_, "%s\n", render(done, detail, false).c_str());
    last_line_done_ = done;
  }
  std::fflush(stream_);
  last_draw_ = now;
  drawn_ = true;
}

void Progress::finish(const std::string& detail) {
  if (mode_ == Mode::kSilent) return;
  if (mode_ == Mode::kBar)
    std::fprintf(stream_, "\r\033[K%s\n", render(total_, detail, true).c_str());
  else if (last_line_done_ != total_)
    std::fprintf(stream_, "%s\n", render(total_, detail, false).c_str());
  std::fflush(stream_);
}

}  // namespace dancenet::data
