#include "plot/figure_common.hpp"

#include <cmath>
#include <cstdio>

namespace scara_planner {
namespace plot {

const char* obstacleColour(std::size_t k) {
  static const char* const kPalette[] = {"#1f77b4", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2",
                                         "#17becf", "#bcbd22", "#7f7f7f", "#393b79", "#ad494a"};
  return kPalette[k % (sizeof kPalette / sizeof kPalette[0])];
}

std::string lightColour(std::size_t k) {
  const std::string c = obstacleColour(k);
  char out[8];
  unsigned v[3];
  for (int i = 0; i < 3; ++i) {
    const unsigned x = static_cast<unsigned>(std::stoul(c.substr(1 + 2 * i, 2), nullptr, 16));
    v[i] = x + (255u - x) * 11u / 20u;
  }
  std::snprintf(out, sizeof out, "#%02x%02x%02x", v[0], v[1], v[2]);
  return out;
}

std::string obstacleLabel(std::size_t k) { return "K" + std::to_string(k + 1); }

std::string obstacleFill(const PlotData& d, std::size_t k, bool light) {
  if (isFence(d, k)) return light ? "#8cc5bd" : "#00695c";
  return light ? lightColour(k) : std::string(obstacleColour(k));
}

double tickSpacing(double range, int max_ticks) {
  static const double kSteps[] = {0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.25, 0.5, 1, 2, 5,
                                  10, 15, 30, 45, 60, 90, 180, 360};
  for (double s : kSteps)
    if (range / s <= max_ticks) return s;
  return range;
}

std::string starPoints(double x, double y, double r) {
  std::string s;
  for (int i = 0; i < 10; ++i) {
    const double a = kPi / 2.0 + i * kPi / 5.0;
    const double rr = (i % 2 == 0) ? r : 0.4 * r;
    if (i) s += ' ';
    s += num(x + rr * std::cos(a), 2) + "," + num(y - rr * std::sin(a), 2);
  }
  return s;
}

std::string runPath(const std::vector<CellRun>& runs) {
  std::string d;
  d.reserve(runs.size() * 20);
  for (const CellRun& r : runs) {
    d += 'M';
    d += std::to_string(r.col);
    d += ' ';
    d += std::to_string(r.row);
    d += 'h';
    d += std::to_string(r.cols);
    d += 'v';
    d += std::to_string(r.rows);
    d += "h-";
    d += std::to_string(r.cols);
    d += 'z';
  }
  return d;
}

void writeHeading(SvgWriter& w, const PlotData& d, const std::string& title, double x, double y) {
  w.begin("text").attr("x", x).attr("y", y).attr("font-size", 16).attr("font-weight", "bold");
  w.text(title).end();
  if (!d.path_found) {
    w.begin("text").attr("class", "status").attr("x", x).attr("y", y + 18).attr("font-size", 12).attr("fill", "#c00000");
    w.text(d.status_key + ": " + d.message).end();
  }
}

}  // namespace plot
}  // namespace scara_planner
