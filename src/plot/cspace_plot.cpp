#include "plot/cspace_plot.hpp"

#include <algorithm>
#include <cmath>

#include "plot/figure_common.hpp"
#include "plot/svg_writer.hpp"

namespace scara_planner {
namespace plot {
namespace {

struct Frame {
  double left = 78, top = 58, pw = 0, ph = 0;
  double lo1 = 0, lo2 = 0, range1 = 1, range2 = 1;  // degrees
  double x(double q1_rad) const { return left + (radToDeg(q1_rad) - lo1) / range1 * pw; }
  double y(double q2_rad) const { return top + ph - (radToDeg(q2_rad) - lo2) / range2 * ph; }
};

std::string cellTitle(const PlotData& d, int col, int row, const std::vector<unsigned char>& hits) {
  const GridGeometry& g = d.grid;
  const CellId id = g.id(Cell{col, row});
  std::string s = "cell " + std::to_string(id) + " (col " + std::to_string(col) + ", row " + std::to_string(row) +
                  "): q1 " + num(radToDeg(g.centre(0, col)), 3) + " deg, q2 " + num(radToDeg(g.centre(1, row)), 3) +
                  " deg";
  std::string who;
  const std::size_t n = d.attribution.size();
  const std::size_t base = (static_cast<std::size_t>(col) * g.rows() + row) * n;
  for (std::size_t k = 0; k < n; ++k) {
    const unsigned h = hits.empty() ? 0u : hits[base + k];
    if (!h) continue;
    if (!who.empty()) who += ", ";
    who += obstacleLabel(d, k) + (h == 3 ? " (both links)" : h == kUpperArm ? " (upper arm)" : " (forearm)");
  }
  if (!who.empty()) s += "; blocked by " + who;
  return s;
}

Frame frameOf(const PlotData& d) {
  Frame f;
  f.lo1 = radToDeg(d.robot.limits[0].lower);
  f.lo2 = radToDeg(d.robot.limits[1].lower);
  f.range1 = radToDeg(d.robot.limits[0].width());
  f.range2 = radToDeg(d.robot.limits[1].width());
  const double scale = 600.0 / std::max(f.range1, f.range2);
  f.pw = f.range1 * scale;
  f.ph = f.range2 * scale;
  return f;
}

}  // namespace

std::pair<double, double> cspaceSize(const PlotData& d) {
  const Frame f = frameOf(d);
  return {f.left + f.pw + 24 + 300, f.top + f.ph + 62};
}

std::string cspaceSvg(const PlotData& d) {
  const Frame f = frameOf(d);
  const double legend_x = f.left + f.pw + 24;
  const double width = cspaceSize(d).first, height = cspaceSize(d).second;
  const GridGeometry& g = d.grid;
  const int cols = d.has_grid ? g.cols() : 0, rows = d.has_grid ? g.rows() : 0;
  const double cw = cols ? f.pw / cols : 0, ch = rows ? f.ph / rows : 0;

  SvgWriter w(width, height);
  w.attr("data-figure", "cspace").attr("data-cols", cols).attr("data-rows", rows);
  w.attr("data-blocked-cells", d.blocked_cells).attr("data-blocked-runs", d.blocked_runs.size());
  w.attr("data-path-points", d.path.size()).attr("data-path-cells", d.path_cells.size());
  w.attr("data-smoothed-points", d.smoothed.size()).attr("data-status", d.status_key);
  w.textElement("title", "C-space of " + d.name);
  w.begin("rect").attr("width", width).attr("height", height).attr("fill", "#ffffff").end();
  std::string title = "Joint space: " + d.name;
  if (d.has_grid)
    title += " \u2014 " + std::to_string(cols) + " x " + std::to_string(rows) + " cells, " +
             std::to_string(d.blocked_cells) + " blocked";
  writeHeading(w, d, title, f.left, 24);

  // Plot area (tests map drawn points back to joint angles through it).
  w.begin("rect").attr("id", "plot-area").attr("x", f.left).attr("y", f.top).attr("width", f.pw).attr("height", f.ph)
      .attr("fill", "#ffffff").attr("stroke", "none").end();

  const std::string to_grid = "translate(" + num(f.left) + "," + num(f.top + f.ph) + ") scale(" + num(cw, 6) + "," +
                              num(-ch, 6) + ")";
  // Cell lines for grids coarse enough to see them (pixel coordinates: a stroke in grid units
  // would scale with the cells).
  if (d.has_grid && cols <= 80 && rows <= 80) {
    std::string p;
    for (int c = 0; c <= cols; ++c) p += "M" + num(f.left + c * cw, 2) + " " + num(f.top, 2) + "V" + num(f.top + f.ph, 2);
    for (int r = 0; r <= rows; ++r) p += "M" + num(f.left, 2) + " " + num(f.top + r * ch, 2) + "H" + num(f.left + f.pw, 2);
    w.begin("path").attr("class", "cell-lines").attr("d", p).attr("stroke", "#e6e6e6").attr("stroke-width", 1)
        .attr("fill", "none").end();
  }

  // The planner's blocked cells (grey, under the attribution: any grey left visible is a cell
  // the attribution does not explain).
  w.begin("g").attr("id", "blocked").attr("transform", to_grid).attr("fill", "#9a9a9a")
      .attr("shape-rendering", "crispEdges").attr("data-blocked-cells", d.blocked_cells)
      .attr("data-runs", d.blocked_runs.size());
  if (d.blocked_runs.size() <= kMaxRunRects) {
    w.attr("data-encoding", "rect");
    const bool hover_runs = d.grid.cellCount() > kMaxHoverCells;  // small grids hover per cell instead
    for (const CellRun& r : d.blocked_runs) {
      w.begin("rect").attr("class", "blocked-run").attr("x", r.col).attr("y", r.row).attr("width", 1)
          .attr("height", r.rows).attr("data-col", r.col).attr("data-row", r.row).attr("data-rows", r.rows);
      if (hover_runs)
        w.textElement("title", "column " + std::to_string(r.col) + ", rows " + std::to_string(r.row) + "-" +
                                   std::to_string(r.row + r.rows - 1) + " blocked (cells " +
                                   std::to_string(g.id(Cell{r.col, r.row})) + " to " +
                                   std::to_string(g.id(Cell{r.col, r.row + r.rows - 1})) + ")");
      w.end();
    }
  } else {
    w.attr("data-encoding", "path");
    w.begin("path").attr("class", "blocked-runs").attr("d", runPath(d.blocked_runs)).end();
  }
  w.end();

  // Attribution, opaque so that the grey stays visible only where it is unexplained: every
  // obstacle's forearm hits (light), then every upper-arm hit (dark) on top.
  w.begin("g").attr("id", "attribution").attr("transform", to_grid).attr("shape-rendering", "crispEdges")
      .attr("data-complete", d.attribution_complete ? "true" : "false");
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t k = 0; k < d.attribution.size(); ++k) {
      const ObstacleCells& oc = d.attribution[k];
      const std::vector<CellRun>& runs = pass == 0 ? oc.forearm : oc.upper_arm;
      if (runs.empty()) continue;
      w.begin("path").attr("class", pass == 0 ? "forearm-cells" : "upper-arm-cells").attr("data-obstacle", obstacleLabel(d, k))
          .attr("data-cells", pass == 0 ? oc.forearm_cells : oc.upper_arm_cells)
          .attr("fill", obstacleFill(d, k, pass == 0)).attr("d", runPath(runs)).end();
    }
  }
  w.end();

  // Frame, handedness line and labels.
  w.begin("rect").attr("x", f.left).attr("y", f.top).attr("width", f.pw).attr("height", f.ph).attr("fill", "none")
      .attr("stroke", "#000000").attr("stroke-width", 1).end();
  if (d.robot.limits[1].lower < 0.0 && d.robot.limits[1].upper > 0.0) {
    const double y0 = f.y(0.0);
    w.begin("line").attr("x1", f.left).attr("y1", y0).attr("x2", f.left + f.pw).attr("y2", y0).attr("stroke", "#555555")
        .attr("stroke-width", 1).attr("stroke-dasharray", "6 4").end();
    for (int side = 0; side < 2; ++side)
      w.begin("text").attr("x", f.left + f.pw - 6).attr("y", side == 0 ? y0 - 6 : y0 + 15).attr("font-size", 11)
          .attr("text-anchor", "end").attr("fill", "#333333").attr("stroke", "#ffffff").attr("stroke-width", 3)
          .attr("paint-order", "stroke").text(side == 0 ? "right-handed arm (q2 > 0)" : "left-handed arm (q2 < 0)").end();
  }

  // Axes.
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = axis == 0 ? f.lo1 : f.lo2, range = axis == 0 ? f.range1 : f.range2;
    const double step = tickSpacing(range, 9);
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= lo + range + 1e-9; v += step) {
      if (axis == 0) {
        const double x = f.x(degToRad(v));
        w.begin("line").attr("x1", x).attr("y1", f.top + f.ph).attr("x2", x).attr("y2", f.top + f.ph + 5)
            .attr("stroke", "#000000").end();
        w.begin("text").attr("x", x).attr("y", f.top + f.ph + 18).attr("font-size", 11).attr("text-anchor", "middle")
            .text(num(v, 3)).end();
      } else {
        const double y = f.y(degToRad(v));
        w.begin("line").attr("x1", f.left - 5).attr("y1", y).attr("x2", f.left).attr("y2", y).attr("stroke", "#000000").end();
        w.begin("text").attr("x", f.left - 8).attr("y", y + 4).attr("font-size", 11).attr("text-anchor", "end")
            .text(num(v, 3)).end();
      }
    }
  }
  w.begin("text").attr("x", f.left + f.pw / 2).attr("y", f.top + f.ph + 38).attr("font-size", 13)
      .attr("text-anchor", "middle").text("q1 (deg)").end();
  w.begin("text").attr("x", 20).attr("y", f.top + f.ph / 2).attr("font-size", 13).attr("text-anchor", "middle")
      .attr("transform", "rotate(-90 20 " + num(f.top + f.ph / 2) + ")").text("q2 (deg)").end();

  // Cell ids in the cells of small grids.
  if (d.has_grid && cols <= kMaxLabelledAxisCells && rows <= kMaxLabelledAxisCells) {
    w.begin("g").attr("class", "cell-ids").attr("font-size", std::max(6.0, std::min(cw, ch) / 3.2))
        .attr("fill", "#666666").attr("text-anchor", "middle");
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c)
        w.begin("text").attr("x", f.left + (c + 0.5) * cw).attr("y", f.top + f.ph - (r + 0.5) * ch + 3)
            .text(std::to_string(g.id(Cell{c, r}))).end();
    w.end();
  }

  // Smoothed path (dashed), then the grid path with its waypoints.
  if (d.smoothed.size() >= 2) {
    std::string pts;
    for (const JointVector& q : d.smoothed) pts += num(f.x(q.x()), 2) + "," + num(f.y(q.y()), 2) + " ";
    w.begin("polyline").attr("id", "smoothed-path").attr("data-points", d.smoothed.size()).attr("points", pts)
        .attr("fill", "none").attr("stroke", "#000000").attr("stroke-width", 1.8).attr("stroke-dasharray", "7 4").end();
  }
  w.begin("g").attr("id", "grid-path").attr("data-path-points", d.path.size()).attr("data-path-cells", d.path_cells.size());
  if (d.path.size() >= 2) {
    std::string pts;
    for (const JointVector& q : d.path) pts += num(f.x(q.x()), 2) + "," + num(f.y(q.y()), 2) + " ";
    w.begin("polyline").attr("points", pts).attr("fill", "none").attr("stroke", "#1a9a1a").attr("stroke-width", 2)
        .attr("stroke-linejoin", "round").end();
  }
  const double dot = std::clamp(std::min(cw, ch) * 0.22, 1.2, 3.5);
  for (std::size_t i = 0; i < d.path.size(); ++i) {
    const JointVector& q = d.path[i];
    w.begin("circle").attr("class", "path-point").attr("cx", f.x(q.x()), 2).attr("cy", f.y(q.y()), 2).attr("r", dot, 2)
        .attr("fill", "#1a9a1a");
    if (i > 0 && i <= d.path_cells.size() && d.path.size() == d.path_cells.size() + 2)
      w.attr("data-cell", d.path_cells[i - 1]);
    w.end();
  }
  w.end();

  // Start and goal.
  w.begin("polygon").attr("id", "start").attr("points", starPoints(f.x(d.start.x()), f.y(d.start.y()), 11))
      .attr("fill", "#22bb22").attr("stroke", "#0b5e0b").attr("stroke-width", 1).end();
  if (d.has_goal)
    w.begin("polygon").attr("id", "goal").attr("points", starPoints(f.x(d.goal.x()), f.y(d.goal.y()), 11))
        .attr("fill", "#e01b1b").attr("stroke", "#7a0000").attr("stroke-width", 1).end();

  // Hover layer: one transparent rect per cell with its id, for small grids.
  if (d.has_grid && g.cellCount() <= kMaxHoverCells) {
    std::vector<unsigned char> hits;
    const std::size_t n = d.attribution.size();
    if (n > 0 && g.cellCount() * n <= 4000000) {
      hits.assign(g.cellCount() * n, 0);
      for (std::size_t k = 0; k < n; ++k) {
        auto mark = [&](const std::vector<CellRun>& runs, unsigned char bit) {
          for (const CellRun& r : runs)
            for (int c = r.col; c < r.col + r.cols; ++c)
              for (int row = r.row; row < r.row + r.rows; ++row)
                hits[(static_cast<std::size_t>(c) * rows + row) * n + k] |= bit;
        };
        mark(d.attribution[k].upper_arm, kUpperArm);
        mark(d.attribution[k].forearm, kForearm);
      }
    }
    w.begin("g").attr("id", "hover").attr("transform", to_grid).attr("fill", "#000000").attr("fill-opacity", 0);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        w.begin("rect").attr("x", c).attr("y", r).attr("width", 1).attr("height", 1);
        w.textElement("title", cellTitle(d, c, r, hits));
        w.end();
      }
    w.end();
  }

  // Legend.
  double ly = f.top + 6;
  auto legendText = [&](const std::string& s, double x) {
    w.begin("text").attr("x", x).attr("y", ly + 10).attr("font-size", 12).text(s).end();
  };
  w.begin("g").attr("id", "legend");
  legendText("blocked cells by obstacle:", legend_x);
  ly += 18;
  // The fence (last in the list) is always shown; of the obstacles, the first 12.
  const std::size_t shown = std::min<std::size_t>(d.obstacles.size(), 12);
  for (std::size_t j = 0; j < shown; ++j) {
    const std::size_t k = j + 1 == shown && isFence(d, d.obstacles.size() - 1) ? d.obstacles.size() - 1 : j;
    w.begin("rect").attr("x", legend_x).attr("y", ly).attr("width", 14).attr("height", 12).attr("fill", obstacleFill(d, k))
        .end();
    w.begin("rect").attr("x", legend_x + 16).attr("y", ly).attr("width", 14).attr("height", 12)
        .attr("fill", obstacleFill(d, k, true)).end();
    w.begin("text").attr("class", "legend-obstacle").attr("data-obstacle", obstacleLabel(d, k)).attr("x", legend_x + 36)
        .attr("y", ly + 10).attr("font-size", 11).text(obstacleLabel(d, k) + ": " + obstacleDescription(d, k)).end();
    ly += 16;
  }
  if (d.obstacles.size() > shown) {
    legendText("... " + std::to_string(d.obstacles.size() - shown) + " more", legend_x + 36);
    ly += 16;
  }
  if (!d.obstacles.empty()) {
    legendText("dark: upper arm hits", legend_x);
    ly += 15;
    legendText("light: forearm hits", legend_x);
    ly += 15;
  }
  if (!d.attribution_complete && d.has_grid && !d.obstacles.empty()) {
    legendText("(too many obstacles to attribute:", legend_x);
    ly += 15;
    legendText(" planner's cells in grey only)", legend_x);
    ly += 15;
  }
  w.begin("rect").attr("x", legend_x).attr("y", ly).attr("width", 14).attr("height", 12).attr("fill", "#9a9a9a").end();
  legendText("blocked, no attribution", legend_x + 20);
  ly += 26;
  w.begin("line").attr("x1", legend_x).attr("y1", ly + 6).attr("x2", legend_x + 28).attr("y2", ly + 6).attr("stroke", "#1a9a1a")
      .attr("stroke-width", 2).end();
  w.begin("circle").attr("cx", legend_x + 14).attr("cy", ly + 6).attr("r", 3).attr("fill", "#1a9a1a").end();
  legendText("grid path (" + std::to_string(d.path.size()) + " points)", legend_x + 36);
  ly += 18;
  if (d.smoothed.size() >= 2) {
    w.begin("line").attr("x1", legend_x).attr("y1", ly + 6).attr("x2", legend_x + 28).attr("y2", ly + 6)
        .attr("stroke", "#000000").attr("stroke-width", 1.8).attr("stroke-dasharray", "7 4").end();
    legendText("smoothed path", legend_x + 36);
    ly += 18;
  }
  w.begin("polygon").attr("points", starPoints(legend_x + 14, ly + 6, 7)).attr("fill", "#22bb22").end();
  legendText("start" + (d.start_cell ? " (cell " + std::to_string(d.start_cell) + ")" : std::string()), legend_x + 36);
  ly += 18;
  if (d.has_goal) {
    w.begin("polygon").attr("points", starPoints(legend_x + 14, ly + 6, 7)).attr("fill", "#e01b1b").end();
    legendText("goal" + (d.goal_cell ? " (cell " + std::to_string(d.goal_cell) + ")" : std::string()), legend_x + 36);
    ly += 18;
  }
  if (d.has_grid && g.cellCount() <= kMaxHoverCells) {
    ly += 8;
    legendText("hover a cell for its id", legend_x);
  }
  w.end();
  return w.finish();
}

}  // namespace plot
}  // namespace scara_planner
