// Pieces shared by the figures: the obstacle palette, tick spacing, a star marker, polyline
// points and the compact run path ("M col row h cols v rows h -cols z" per run).
#pragma once

#include <string>
#include <vector>

#include "plot/plot_data.hpp"
#include "plot/svg_writer.hpp"

namespace scara_planner {
namespace plot {

/// Colour of obstacle k (K1 = index 0); avoids the path green and the goal red.
const char* obstacleColour(std::size_t k);

/// The obstacle's colour mixed halfway with white (forearm hits).
std::string lightColour(std::size_t k);

/// "K1", "K2", ...
std::string obstacleLabel(std::size_t k);

/// Fill of obstacle k of d in the figures: its palette colour (light: mixed with white), or
/// teal for the keep-in fence.
std::string obstacleFill(const PlotData& d, std::size_t k, bool light = false);

/// SVG points "x,y x,y ..." of a polygon's vertices, through a metres -> pixels map.
template <typename Map>
std::string polygonPoints(const Shape& s, const Map& to_px) {
  std::string p;
  for (std::size_t i = 0; i < s.size(); ++i)
    p += (i ? " " : "") + num(to_px.x(s.vertices[i].x()), 2) + "," + num(to_px.y(s.vertices[i].y()), 2);
  return p;
}

/// A "nice" tick spacing giving at most max_ticks ticks over `range`.
double tickSpacing(double range, int max_ticks);

/// Points of a five-pointed star centred at (x, y) with outer radius r, for <polygon points>.
std::string starPoints(double x, double y, double r);

/// SVG path data of runs in grid units (x = column, y = row).
std::string runPath(const std::vector<CellRun>& runs);

/// Writes the figure title and, when the run failed, the status line below it.
void writeHeading(SvgWriter& w, const PlotData& d, const std::string& title, double x, double y);

}  // namespace plot
}  // namespace scara_planner
