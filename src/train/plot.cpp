// Loss curves as SVG (see plot.hpp). Hand-written because no Debian library renders a
// line chart from C++ without pulling in a GUI toolkit; the picture needs only polylines.
#include "dancenet/train/plot.hpp"

#include "dancenet/core/atomic_file.hpp"
#include "dancenet/train/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace dancenet::train {
namespace {

struct Series {
  std::string key, label, colour;
  bool test;  // from validation lines, drawn as points
};

const Series kSeries[] = {
    {"loss_g", "generator", "#1f77b4", false},
    {"loss_d", "discriminator", "#d62728", false},
    {"loss_rec", "reconstruction (train)", "#2ca02c", false},
    {"rec_error", "reconstruction (test)", "#000000", true},
    {"baseline_rec_error", "mean-pose baseline (test)", "#999999", true},
    // Validation on free-running dances (generate/validation.hpp): variance / ground truth's.
    {"free.kp_var_ratio", "key-pose var / gt (free)", "#9467bd", true},
    {"free.pose_var_ratio", "pose var / gt (free)", "#ff7f0e", true},
    {"e2e.pose_var_ratio", "pose var / gt (e2e)", "#8c564b", true},
};

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

std::string loss_curve_svg(const std::vector<nlohmann::json>& metrics) {
  // Points per stage and series; the y axis is log10 so that adversarial losses near 1,
  // reconstruction errors near 1e-3 and variance ratios near 0.1–1 are all readable.
  std::map<int, std::map<std::string, std::vector<std::pair<double, double>>>> pts;
  for (const auto& m : metrics) {
    const bool test = m.value("split", "") == "test";
    const int stage = m.value("stage", 0);
    const double step = m.value("step", 0.0);
    for (const Series& s : kSeries) {
      if (s.test != test || !m.contains(s.key) || !m[s.key].is_number()) continue;
      const double v = m[s.key].get<double>();
      if (std::isfinite(v) && v > 0) pts[stage][s.key].push_back({step, std::log10(v)});
    }
  }
  const int W = 760, panel_h = 300, left = 70, right = 200, top = 30, bottom = 40;
  const int panels = std::max<size_t>(1, pts.size());
  const int H = panels * (panel_h + top + bottom);
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(W) + "\" height=\"" +
                    std::to_string(H) + "\" font-family=\"sans-serif\" font-size=\"12\">\n" +
                    "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (pts.empty()) return svg + "<text x=\"20\" y=\"40\">no metrics logged</text>\n</svg>\n";
  int p = 0;
  for (const auto& [stage, series] : pts) {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& [k, v] : series)
      for (auto [x, y] : v) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    if (x1 <= x0) x1 = x0 + 1;
    y0 = std::floor(y0), y1 = std::ceil(y1);
    if (y1 <= y0) y1 = y0 + 1;
    const int oy = p * (panel_h + top + bottom) + top, pw = W - left - right;
    auto X = [&](double x) { return left + (x - x0) / (x1 - x0) * pw; };
    auto Y = [&](double y) { return oy + panel_h - (y - y0) / (y1 - y0) * panel_h; };
    svg += "<text x=\"" + std::to_string(left) + "\" y=\"" + std::to_string(oy - 10) + "\" font-weight=\"bold\">stage " +
           std::to_string(stage) + " losses and validation (log scale)</text>\n";
    svg += "<rect x=\"" + std::to_string(left) + "\" y=\"" + std::to_string(oy) + "\" width=\"" + std::to_string(pw) +
           "\" height=\"" + std::to_string(panel_h) + "\" fill=\"none\" stroke=\"#444\"/>\n";
    for (double d = y0; d <= y1 + 1e-9; d += 1) {
      svg += "<line x1=\"" + fmt(left) + "\" x2=\"" + fmt(left + pw) + "\" y1=\"" + fmt(Y(d)) + "\" y2=\"" + fmt(Y(d)) +
             "\" stroke=\"#ddd\"/>\n<text x=\"" + fmt(left - 6) + "\" y=\"" + fmt(Y(d) + 4) +
             "\" text-anchor=\"end\">1e" + fmt(d) + "</text>\n";
    }
    for (int i = 0; i <= 4; ++i) {
      const double x = x0 + (x1 - x0) * i / 4;
      svg += "<text x=\"" + fmt(X(x)) + "\" y=\"" + fmt(oy + panel_h + 16) + "\" text-anchor=\"middle\">" +
             fmt(std::round(x)) + "</text>\n";
    }
    svg += "<text x=\"" + fmt(left + pw / 2.0) + "\" y=\"" + fmt(oy + panel_h + 32) +
           "\" text-anchor=\"middle\">step</text>\n";
    int legend = 0;
    for (const Series& s : kSeries) {
      auto it = series.find(s.key);
      if (it == series.end()) continue;
      if (s.test) {
        for (auto [x, y] : it->second)
          svg += "<circle cx=\"" + fmt(X(x)) + "\" cy=\"" + fmt(Y(y)) + "\" r=\"3\" fill=\"" + s.colour + "\"/>\n";
      } else {
        svg += "<polyline fill=\"none\" stroke-width=\"1.5\" stroke=\"" + s.colour + "\" points=\"";
        for (auto [x, y] : it->second) svg += fmt(X(x)) + "," + fmt(Y(y)) + " ";
        svg += "\"/>\n";
      }
      const double ly = oy + 14 + 18 * legend++;
      svg += "<rect x=\"" + fmt(left + pw + 12) + "\" y=\"" + fmt(ly - 9) + "\" width=\"12\" height=\"10\" fill=\"" +
             s.colour + "\"/>\n<text x=\"" + fmt(left + pw + 30) + "\" y=\"" + fmt(ly) + "\">" + s.label + "</text>\n";
    }
    ++p;
  }
  return svg + "</svg>\n";
}

void write_loss_curve(const std::string& metrics_path, const std::string& svg_path) {
  core::write_file_atomically(svg_path, loss_curve_svg(MetricsLog::read(metrics_path)));
}

}  // namespace dancenet::train
