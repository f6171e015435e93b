#include "plot/side_plot.hpp"

#include <algorithm>
#include <cmath>

#include "plot/figure_common.hpp"
#include "plot/svg_writer.hpp"

namespace scara_planner {
namespace plot {
namespace {

constexpr double kLeft = 70, kTop = 56, kWidth = 720, kHeight = 360;

}  // namespace

std::pair<double, double> sideSize(const PlotData&) { return {kLeft + kWidth + 150, kTop + kHeight + 64}; }

std::string sideSvg(const PlotData& d) {
  const double width = sideSize(d).first, height = sideSize(d).second;
  const SideView& sv = d.side;
  SvgWriter w(width, height);
  w.attr("data-figure", "side").attr("data-status", d.status_key);
  if (sv.present)
    w.attr("data-peak-m", sv.peak, 6).attr("data-duration-s", sv.duration, 4).attr("data-bands", sv.bands.size());
  w.textElement("title", "Side view of " + d.name);
  w.begin("rect").attr("width", width).attr("height", height).attr("fill", "#ffffff").end();
  writeHeading(w, d, "Side view: " + d.name, kLeft, 24);
  if (!sv.present) {
    w.begin("text").attr("x", kLeft).attr("y", kTop + 20).attr("font-size", 13).text("no third axis in this run").end();
    return w.finish();
  }
  // The tip's path length in the plane from 0 to the end (mm on the axis); height from the base
  // plane to a little above the links' underside. Z moving while XY waits draws vertically.
  const double s_max = !sv.path_m.empty() && sv.path_m.back() > 0.0 ? sv.path_m.back() : 1.0;
  const double z_top = 1.08 * std::max({sv.arm_bottom_z, sv.z_max, sv.peak, 1e-3});
  auto X = [&](double t) { return kLeft + kWidth * sv.pathAt(t) / s_max; };  // t: seconds
  auto XS = [&](double s) { return kLeft + kWidth * s / s_max; };            // s: metres
  auto Y = [&](double z) { return kTop + kHeight * (1.0 - z / z_top); };

  w.begin("rect").attr("x", kLeft).attr("y", kTop).attr("width", kWidth).attr("height", kHeight).attr("fill", "#ffffff")
      .attr("stroke", "#000000").end();
  w.begin("g").attr("id", "axes").attr("font-size", 11);
  const double ss = tickSpacing(s_max, 10), zs = tickSpacing(z_top, 8);
  for (double s = 0.0; s <= s_max + 1e-12; s += ss) {
    w.begin("line").attr("x1", XS(s)).attr("y1", kTop).attr("x2", XS(s)).attr("y2", kTop + kHeight).attr("stroke", "#efefef").end();
    w.begin("text").attr("x", XS(s)).attr("y", kTop + kHeight + 16).attr("text-anchor", "middle").text(num(1000.0 * s, 1)).end();
  }
  for (double z = 0.0; z <= z_top + 1e-12; z += zs) {
    w.begin("line").attr("x1", kLeft).attr("y1", Y(z)).attr("x2", kLeft + kWidth).attr("y2", Y(z)).attr("stroke", "#efefef").end();
    w.begin("text").attr("x", kLeft - 6).attr("y", Y(z) + 4).attr("text-anchor", "end").text(num(1000.0 * z, 1)).end();
  }
  w.begin("text").attr("x", kLeft + kWidth / 2).attr("y", kTop + kHeight + 36).attr("font-size", 13)
      .attr("text-anchor", "middle").text("path length of the tip in the plane (mm)").end();
  w.begin("text").attr("x", 18).attr("y", kTop + kHeight / 2).attr("font-size", 13).attr("text-anchor", "middle")
      .attr("transform", "rotate(-90 18 " + num(kTop + kHeight / 2) + ")").text("z of the tool's lowest point (mm)").end();
  w.end();

  // The obstacles under the route, each over the stretch of path where the tool may be above it.
  w.begin("g").attr("id", "obstacles-under-route");
  for (const HeightBand& b : sv.bands) {
    const double h = std::min(b.height, z_top);
    w.begin("rect").attr("class", "band").attr("data-obstacle", obstacleLabel(d, b.obstacle)).attr("data-height-m", b.height, 6)
        .attr("data-t-begin-s", b.t_begin, 6).attr("data-t-end-s", b.t_end, 6).attr("x", X(b.t_begin)).attr("y", Y(h))
        .attr("width", std::max(1.0, X(b.t_end) - X(b.t_begin))).attr("height", Y(0.0) - Y(h))
        .attr("fill", obstacleFill(d, b.obstacle)).attr("fill-opacity", 0.55).attr("stroke", obstacleFill(d, b.obstacle));
    w.textElement("title", obstacleLabel(d, b.obstacle) + ": top " + num(1000.0 * b.height, 1) + " mm, " +
                               num(b.t_begin, 4) + " - " + num(b.t_end, 4) + " s");
    w.end();
    w.begin("text").attr("x", 0.5 * (X(b.t_begin) + X(b.t_end))).attr("y", Y(h) - 4).attr("font-size", 11)
        .attr("text-anchor", "middle").text(obstacleLabel(d, b.obstacle)).end();
  }
  w.end();

  // Stroke and links' underside.
  auto level = [&](double z, const char* cls, const char* colour, const char* dash, const std::string& label) {
    w.begin("line").attr("class", cls).attr("x1", kLeft).attr("y1", Y(z)).attr("x2", kLeft + kWidth).attr("y2", Y(z))
        .attr("stroke", colour).attr("stroke-width", 1.5);
    if (dash[0]) w.attr("stroke-dasharray", dash);
    w.end();
    w.begin("text").attr("x", kLeft + kWidth + 6).attr("y", Y(z) + 4).attr("font-size", 11).attr("fill", colour).text(label).end();
  };
  level(sv.arm_bottom_z, "arm-bottom", "#333333", "", "links' underside " + num(1000.0 * sv.arm_bottom_z, 1) + " mm");
  level(sv.z_max, "stroke", "#7a5cc0", "6 4", "stroke top " + num(1000.0 * sv.z_max, 1) + " mm");
  if (sv.z_min > 0.0) level(sv.z_min, "stroke", "#7a5cc0", "6 4", "stroke bottom " + num(1000.0 * sv.z_min, 1) + " mm");

  // XY start and end.
  for (double t : {sv.xy_start, sv.xy_end}) {
    w.begin("line").attr("class", "xy-phase").attr("x1", X(t)).attr("y1", kTop).attr("x2", X(t)).attr("y2", kTop + kHeight)
        .attr("stroke", "#1f4fd8").attr("stroke-dasharray", "2 3").end();
  }
  w.begin("text").attr("x", X(sv.xy_start) + 3).attr("y", kTop + 12).attr("font-size", 11).attr("fill", "#1f4fd8")
      .text("XY starts").end();
  w.begin("text").attr("x", X(sv.xy_end) - 3).attr("y", kTop + 12).attr("font-size", 11).attr("fill", "#1f4fd8")
      .attr("text-anchor", "end").text("XY ends").end();

  // The tool's height.
  std::string pts;
  const std::size_t n = sv.z.size(), stride = std::max<std::size_t>(1, n / 2000);
  for (std::size_t i = 0; i < n; i += stride) pts += num(X(sv.z[i].first), 2) + "," + num(Y(sv.z[i].second), 2) + " ";
  if (n > 0) pts += num(X(sv.z.back().first), 2) + "," + num(Y(sv.z.back().second), 2);
  w.begin("polyline").attr("id", "tool-z").attr("points", pts).attr("fill", "none").attr("stroke", "#12a012")
      .attr("stroke-width", 2).end();
  w.begin("text").attr("x", kLeft).attr("y", kTop + kHeight + 56).attr("font-size", 12)
      .text("tool (radius " + num(1000.0 * sv.tool_radius, 1) + " mm) in green, peak " + num(1000.0 * sv.peak, 1) +
            " mm; bars: obstacles under the route, where the tool may be above them")
      .end();
  return w.finish();
}

}  // namespace plot
}  // namespace scara_planner
