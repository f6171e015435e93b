#include "plot/html_index.hpp"

#include <iterator>
#include <vector>

#include "plot/cspace_plot.hpp"
#include "plot/figure_common.hpp"
#include "plot/motion_plot.hpp"
#include "plot/side_plot.hpp"
#include "plot/workspace_plot.hpp"
#include "plot/svg_writer.hpp"

namespace scara_planner {
namespace plot {

std::string indexHtml(const PlotData& d) {
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<title>scara_plan: " + xmlEscape(d.name) + "</title>\n";
  h += "<style>\n"
       "body{font-family:'DejaVu Sans',Arial,sans-serif;margin:16px;color:#222;background:#fafafa}\n"
       "h1{font-size:20px;margin:0 0 4px 0} .status{font-size:14px;margin:0 0 12px 0}\n"
       ".ok{color:#117711} .fail{color:#b00000}\n"
       ".figs{display:flex;flex-wrap:wrap;gap:12px} figure{margin:0;background:#fff;border:1px solid #ddd;padding:6px}\n"
       "figcaption{font-size:13px;color:#444} object{display:block}\n"
       "table{border-collapse:collapse;font-size:13px;margin-top:12px;background:#fff}\n"
       "td,th{border:1px solid #ddd;padding:3px 8px;text-align:left;vertical-align:top} th{background:#f0f0f0}\n"
       ".tables{display:flex;flex-wrap:wrap;gap:16px;align-items:flex-start}\n"
       "</style>\n</head>\n<body>\n";
  h += "<h1>" + xmlEscape(d.name) + "</h1>\n";
  h += std::string("<p class=\"status ") + (d.path_found ? "ok" : "fail") + "\">" + xmlEscape(d.status_key) + ": " +
       xmlEscape(d.message) + "</p>\n";
  h += "<div class=\"figs\">\n";
  struct Fig {
    const char* file;
    std::pair<double, double> size;
    const char* caption;
  };
  // At 0.6 of the SVGs' own size the three figures fit side by side on a 1700 px wide screen.
  constexpr double kScale = 0.6;
  const Fig figs[] = {
      {"cspace.svg", cspaceSize(d),
       "Joint space: blocked cells coloured by obstacle (the fence teal; dark: upper arm hits, light: forearm "
       "hits), grid path in "
       "green, start green star, goal red star. Hover a cell for its id (small grids)."},
      {"workspace.svg", workspaceSize(d),
       "Workspace: obstacles filled (circles, polygons, boxes), keep-in fence dashed teal with its outside "
       "shaded; upper arm black, forearm blue, tool-tip trace green dashed; dotted circles mark each "
       "obstacle's closest approach, the tightest pose in red."},
      {"motion.svg", motionSize(d), "Motion: the arm following the timeline (SMIL animation, loops)."},
  };
  std::vector<Fig> all_figs(std::begin(figs), std::end(figs));
  if (d.side.present)
    all_figs.push_back(Fig{"side.svg", sideSize(d),
                        "Side view: the tool's lowest point z against time (green), the obstacles the tool passes "
                        "over as bars to their tops over the time it may be above them, the stroke dashed and the "
                        "links' underside solid; XY starts and ends at the dotted blue lines."});
  for (const Fig& f : all_figs) {
    h += "<figure><object type=\"image/svg+xml\" data=\"" + std::string(f.file) + "\" width=\"" + num(kScale * f.size.first, 0) +
         "\" height=\"" + num(kScale * f.size.second, 0) + "\"><a href=\"" + f.file + "\">" + f.file + "</a></object>";
    h += "<figcaption style=\"max-width:" + num(kScale * f.size.first, 0) + "px\">" + xmlEscape(f.caption) + " <a href=\"" + f.file + "\">open</a></figcaption></figure>\n";
  }
  h += "</div>\n<div class=\"tables\">\n<table id=\"numbers\">\n<tr><th colspan=\"2\">plan</th></tr>\n";
  for (const auto& kv : d.numbers) h += "<tr><td>" + xmlEscape(kv.first) + "</td><td>" + xmlEscape(kv.second) + "</td></tr>\n";
  h += "</table>\n";
  if (!d.obstacles.empty()) {
    h += "<table id=\"obstacles\">\n<tr><th>obstacle</th><th>kind</th><th>geometry (m)</th>"
         "<th>cells hit by upper arm</th><th>cells hit by forearm</th><th>closest approach (mm)</th></tr>\n";
    // The first 50 rows; the fence (last) is always listed.
    const std::size_t shown = d.obstacles.size() < 50 ? d.obstacles.size() : 50;
    for (std::size_t j = 0; j < shown; ++j) {
      const std::size_t k = j + 1 == shown && isFence(d, d.obstacles.size() - 1) ? d.obstacles.size() - 1 : j;
      const Shape& o = d.obstacles[k];
      std::string geometry;
      if (o.isPolygon()) {
        for (std::size_t i = 0; i < o.size(); ++i)
          geometry += (i ? " " : "") + std::string("(") + num(o.vertices[i].x(), 4) + ", " + num(o.vertices[i].y(), 4) + ")";
      } else {
        geometry = "centre (" + num(o.circle.x, 4) + ", " + num(o.circle.y, 4) + "), radius " + num(o.circle.radius, 4);
      }
      h += "<tr class=\"obstacle\" data-obstacle=\"" + obstacleLabel(d, k) + "\"><td style=\"color:" +
           obstacleFill(d, k) + "\">&#9632; " + obstacleLabel(d, k) + "</td><td>" +
           xmlEscape(obstacleDescription(d, k)) + "</td><td>" + xmlEscape(geometry) + "</td>";
      if (k < d.attribution.size())
        h += "<td>" + std::to_string(d.attribution[k].upper_arm_cells) + "</td><td>" +
             std::to_string(d.attribution[k].forearm_cells) + "</td>";
      else
        h += "<td>-</td><td>-</td>";
      h += "<td>" + (k < d.approaches.size() && d.approaches[k].valid ? num(1000.0 * d.approaches[k].distance, 1) : "-") +
           "</td></tr>\n";
    }
    if (d.obstacles.size() > shown)
      h += "<tr><td colspan=\"7\">... " + std::to_string(d.obstacles.size() - shown) + " more</td></tr>\n";
    h += "</table>\n";
  }
  h += "</div>\n</body>\n</html>\n";
  return h;
}

}  // namespace plot
}  // namespace scara_planner
