#include "plot/workspace_plot.hpp"

#include <algorithm>
#include <cmath>

#include "plot/figure_common.hpp"

namespace scara_planner {
namespace plot {

WorkspaceFrame WorkspaceFrame::fit(const PlotData& d) {
  WorkspaceFrame f;
  const double reach = d.robot.reach() + std::max(d.robot.link_radius[0], d.robot.link_radius[1]);
  double extent = reach;
  for (const Shape& o : d.obstacles) {
    if (!o.isPolygon()) extent = std::max(extent, std::hypot(o.circle.x, o.circle.y) + o.circle.radius + d.clearance);
    for (std::size_t i = 0; i < o.size(); ++i) extent = std::max(extent, o.vertices[i].norm() + d.clearance);
  }
  extent = std::min(extent, 2.0 * reach) * 1.06;  // farther obstacles are clipped
  f.s = 0.5 * f.size / extent;
  f.cx = f.left + 0.5 * f.size;
  f.cy = f.top + 0.5 * f.size;
  return f;
}

void drawWorkspaceScene(SvgWriter& w, const PlotData& d, const WorkspaceFrame& f, bool trace) {
  w.begin("defs");
  w.begin("clipPath").attr("id", "plot-area");
  w.begin("rect").attr("x", f.left).attr("y", f.top).attr("width", f.size).attr("height", f.size).end();
  w.end();
  w.end();
  w.begin("rect").attr("x", f.left).attr("y", f.top).attr("width", f.size).attr("height", f.size).attr("fill", "#ffffff")
      .attr("stroke", "#000000").attr("stroke-width", 1).end();

  // Axes with metre ticks.
  const double extent = 0.5 * f.size / f.s;
  const double step = tickSpacing(2.0 * extent, 8);
  w.begin("g").attr("id", "axes").attr("font-size", 11).attr("fill", "#000000");
  for (double v = std::ceil(-extent / step) * step; v <= extent + 1e-12; v += step) {
    const double x = f.x(v), y = f.y(v);
    w.begin("line").attr("x1", x).attr("y1", f.top).attr("x2", x).attr("y2", f.top + f.size).attr("stroke", "#efefef").end();
    w.begin("line").attr("x1", f.left).attr("y1", y).attr("x2", f.left + f.size).attr("y2", y).attr("stroke", "#efefef").end();
    w.begin("text").attr("x", x).attr("y", f.top + f.size + 16).attr("text-anchor", "middle").text(num(v, 3)).end();
    w.begin("text").attr("x", f.left - 6).attr("y", y + 4).attr("text-anchor", "end").text(num(v, 3)).end();
  }
  w.begin("text").attr("x", f.left + f.size / 2).attr("y", f.top + f.size + 34).attr("font-size", 13)
      .attr("text-anchor", "middle").text("x (m)").end();
  w.begin("text").attr("x", 16).attr("y", f.top + f.size / 2).attr("font-size", 13).attr("text-anchor", "middle")
      .attr("transform", "rotate(-90 16 " + num(f.top + f.size / 2) + ")").text("y (m)").end();
  w.end();

  w.begin("g").attr("clip-path", "url(#plot-area)");
  // Reach annulus (tip distance from the base, whatever the joint limits).
  const double r_out = d.robot.reach(), r_in = std::fabs(d.robot.link_length[0] - d.robot.link_length[1]);
  auto circlePath = [&](double r) {
    const double x0 = f.x(-r), x1 = f.x(r), y0 = f.y(0);
    const std::string rr = num(r * f.s, 2);
    return "M" + num(x0, 2) + " " + num(y0, 2) + "A" + rr + " " + rr + " 0 1 0 " + num(x1, 2) + " " + num(y0, 2) + "A" + rr +
           " " + rr + " 0 1 0 " + num(x0, 2) + " " + num(y0, 2) + "Z";
  };
  w.begin("path").attr("id", "reach-annulus").attr("d", circlePath(r_out) + (r_in > 0 ? circlePath(r_in) : ""))
      .attr("fill", "#f3f0e6").attr("fill-rule", "evenodd").attr("stroke", "#b9ad86").attr("stroke-dasharray", "4 3").end();
  // Tip positions reachable within the joint limits: sweep the boundary of the joint box.
  {
    std::string p;
    const JointRange a = d.robot.limits[0], b = d.robot.limits[1];
    const int n = 90;
    auto at = [&](double q1, double q2, bool first) {
      const Point2 t = forwardKinematics(d.robot, JointVector(q1, q2)).tip;
      p += (first ? "M" : "L") + num(f.x(t.x()), 2) + " " + num(f.y(t.y()), 2);
    };
    for (int i = 0; i <= n; ++i) at(a.lower + a.width() * i / n, b.lower, i == 0);
    for (int i = 0; i <= n; ++i) at(a.upper, b.lower + b.width() * i / n, false);
    for (int i = 0; i <= n; ++i) at(a.upper - a.width() * i / n, b.upper, false);
    for (int i = 0; i <= n; ++i) at(a.lower, b.upper - b.width() * i / n, false);
    w.begin("path").attr("id", "joint-limit-boundary").attr("d", p + "Z").attr("fill", "none").attr("stroke", "#b9ad86")
        .attr("stroke-width", 1).end();
  }
  // Base.
  w.begin("circle").attr("cx", f.x(0)).attr("cy", f.y(0)).attr("r", 5).attr("fill", "#444444").end();

  // The keep-in fence: its outside shaded, its outline dashed (and, with a clearance, the band
  // inside it the links must keep out of).
  for (std::size_t k = 0; k < d.obstacles.size(); ++k) {
    if (!isFence(d, k)) continue;
    const Shape& fence = d.obstacles[k];
    const std::string col = obstacleFill(d, k);
    w.begin("g").attr("id", "keep-in").attr("class", "fence").attr("data-obstacle", obstacleLabel(d, k))
        .attr("data-vertices", fence.size());
    w.textElement("title", "fence: " + obstacleDescription(d, k) + "; every link stays inside");
    const std::string pts = polygonPoints(fence, f);
    w.begin("path").attr("class", "outside-fence")
        .attr("d", "M" + num(f.left) + " " + num(f.top) + "h" + num(f.size) + "v" + num(f.size) + "h-" + num(f.size) +
                       "Z M" + pts + "Z")
        .attr("fill", col).attr("fill-opacity", 0.1).attr("fill-rule", "evenodd").attr("stroke", "none").end();
    if (d.clearance > 0.0)
      w.begin("polygon").attr("class", "clearance-band").attr("points", pts).attr("fill", "none").attr("stroke", col)
          .attr("stroke-opacity", 0.2).attr("stroke-width", 2.0 * d.clearance * f.s).attr("stroke-linejoin", "round").end();
    w.begin("polygon").attr("class", "fence-outline").attr("points", pts).attr("fill", "none").attr("stroke", col)
        .attr("stroke-width", 2).attr("stroke-dasharray", "9 5").end();
    w.end();
  }

  // Obstacles: circles as circles, polygons and boxes as filled polygons.
  std::size_t n_obstacles = 0;
  for (std::size_t k = 0; k < d.obstacles.size(); ++k) n_obstacles += !isFence(d, k);
  w.begin("g").attr("id", "obstacles").attr("data-obstacles", n_obstacles);
  for (std::size_t k = 0; k < d.obstacles.size(); ++k) {
    if (isFence(d, k)) continue;
    const Shape& o = d.obstacles[k];
    const std::string col = obstacleFill(d, k);
    const std::string kind = k < d.obstacle_kinds.size() ? d.obstacle_kinds[k] : toString(o.kind);
    w.begin("g").attr("class", "obstacle").attr("data-obstacle", obstacleLabel(d, k)).attr("data-kind", kind);
    w.textElement("title", obstacleLabel(d, k) + ": " + obstacleDescription(d, k));
    Point2 label_at;
    if (o.isPolygon()) {
      const std::string pts = polygonPoints(o, f);
      // A stroke of width 2 c centred on the outline, with round joins, covers exactly the
      // points within c of the polygon outside it: the clearance the links keep.
      if (d.clearance > 0.0)
        w.begin("polygon").attr("class", "clearance-band").attr("points", pts).attr("fill", "none").attr("stroke", col)
            .attr("stroke-opacity", 0.25).attr("stroke-width", 2.0 * d.clearance * f.s).attr("stroke-linejoin", "round")
            .end();
      w.begin("polygon").attr("class", "obstacle-shape").attr("points", pts).attr("data-vertices", o.size())
          .attr("fill", col).attr("fill-opacity", 0.35).attr("stroke", col).attr("stroke-width", 1.5)
          .attr("stroke-linejoin", "round").end();
      label_at = Point2::Zero();
      for (std::size_t i = 0; i < o.size(); ++i) label_at += o.vertices[i];
      label_at /= static_cast<double>(o.size());
    } else {
      const CircleObstacle& c = o.circle;
      if (d.clearance > 0.0)
        w.begin("circle").attr("cx", f.x(c.x)).attr("cy", f.y(c.y)).attr("r", (c.radius + d.clearance) * f.s)
            .attr("fill", "none").attr("stroke", col).attr("stroke-dasharray", "3 3").end();
      w.begin("circle").attr("class", "obstacle-shape").attr("cx", f.x(c.x)).attr("cy", f.y(c.y))
          .attr("r", std::max(0.5, c.radius * f.s)).attr("fill", col).attr("fill-opacity", 0.35).attr("stroke", col)
          .attr("stroke-width", 1.5).end();
      label_at = Point2(c.x, c.y);
    }
    if (d.obstacles.size() <= 30)
      w.begin("text").attr("x", f.x(label_at.x())).attr("y", f.y(label_at.y()) + 4).attr("font-size", 12)
          .attr("text-anchor", "middle").attr("font-weight", "bold").attr("fill", "#222222").text(obstacleLabel(d, k)).end();
    w.end();
  }
  w.end();

  if (trace) {
    const std::vector<TimedPose> dense = denseTimeline(d, degToRad(0.5), 4000);
    std::string pts;
    for (const TimedPose& s : dense) {
      const Point2 t = forwardKinematics(d.robot, s.q).tip;
      pts += num(f.x(t.x()), 2) + "," + num(f.y(t.y()), 2) + " ";
    }
    w.begin("polyline").attr("id", "tip-trace").attr("data-points", dense.size()).attr("points", pts).attr("fill", "none")
        .attr("stroke", "#12a012").attr("stroke-width", 2).attr("stroke-dasharray", "6 4").end();
  }
  w.end();  // clip group
}

void drawArm(SvgWriter& w, const PlotData& d, const WorkspaceFrame& f, const JointVector& q, const std::string& cls,
             double opacity, const char* upper_colour, const char* fore_colour) {
  const ArmPose p = forwardKinematics(d.robot, q);
  w.begin("g").attr("class", cls).attr("opacity", opacity, 2).attr("stroke-linecap", "round");
  const Point2 ends[3] = {Point2::Zero(), p.elbow, p.tip};
  const char* colours[2] = {upper_colour, fore_colour};
  for (int k = 0; k < 2; ++k) {
    const double r = d.robot.link_radius[k];
    if (r > 0.0)
      w.begin("line").attr("x1", f.x(ends[k].x())).attr("y1", f.y(ends[k].y())).attr("x2", f.x(ends[k + 1].x()))
          .attr("y2", f.y(ends[k + 1].y())).attr("stroke", colours[k]).attr("stroke-opacity", 0.15)
          .attr("stroke-width", 2.0 * r * f.s).end();
    w.begin("line").attr("class", k == 0 ? "upper-arm" : "forearm").attr("x1", f.x(ends[k].x())).attr("y1", f.y(ends[k].y()))
        .attr("x2", f.x(ends[k + 1].x())).attr("y2", f.y(ends[k + 1].y())).attr("stroke", colours[k]).attr("stroke-width", 2.5)
        .end();
  }
  w.begin("circle").attr("cx", f.x(p.elbow.x())).attr("cy", f.y(p.elbow.y())).attr("r", 2.5).attr("fill", upper_colour).end();
  w.begin("circle").attr("cx", f.x(p.tip.x())).attr("cy", f.y(p.tip.y())).attr("r", 2.5).attr("fill", fore_colour).end();
  w.end();
}

std::pair<double, double> workspaceSize(const PlotData& d) {
  const WorkspaceFrame f = WorkspaceFrame::fit(d);
  return {f.left + f.size + 24 + 250, f.top + f.size + 50};
}

std::string workspaceSvg(const PlotData& d) {
  const WorkspaceFrame f = WorkspaceFrame::fit(d);
  const double legend_x = f.left + f.size + 24;
  const double width = workspaceSize(d).first, height = workspaceSize(d).second;
  SvgWriter w(width, height);
  std::size_t fences = 0;
  for (std::size_t k = 0; k < d.obstacles.size(); ++k) fences += isFence(d, k);
  w.attr("data-figure", "workspace").attr("data-obstacles", d.obstacles.size() - fences).attr("data-fence", fences).attr("data-poses", kWorkspacePoses)
      .attr("data-elbow-flips", d.elbow_flips.size()).attr("data-status", d.status_key);
  w.textElement("title", "Workspace of " + d.name);
  w.begin("rect").attr("width", width).attr("height", height).attr("fill", "#ffffff").end();
  writeHeading(w, d, "Workspace: " + d.name, f.left, 24);
  drawWorkspaceScene(w, d, f, true);

  w.begin("g").attr("clip-path", "url(#plot-area)");
  // Where the motion comes close to an obstacle (within 15 % of the reach, at most the 6
  // nearest, always the tightest): a clearance circle of radius (obstacle radius + distance).
  // Far obstacles get none, so that their large circles do not hide the picture.
  std::vector<const Approach*> near;
  for (const Approach& a : d.approaches)
    if (a.valid && (a.distance <= 0.15 * d.robot.reach() || (d.tightest.valid && a.obstacle == d.tightest.obstacle)))
      near.push_back(&a);
  std::sort(near.begin(), near.end(), [](const Approach* a, const Approach* b) { return a->distance < b->distance; });
  if (near.size() > 6) near.resize(6);
  w.begin("g").attr("id", "clearance").attr("data-circles", near.size());
  for (const Approach* a : near) {
    const std::size_t k = static_cast<std::size_t>(a->obstacle);
    const Shape& o = d.obstacles[k];
    const Point2 away = a->on_link - a->on_obstacle;
    const Point2 dir = away.norm() > 0 ? Point2(away.normalized()) : Point2(1, 0);
    // A circle gets its clearance circle (radius + distance); a polygon or the fence a circle
    // of radius `distance` about its closest point, which reaches the link's surface.
    const Point2 centre = o.isPolygon() ? a->on_obstacle : Point2(o.circle.x, o.circle.y);
    const double r = (o.isPolygon() ? 0.0 : o.circle.radius) + std::max(0.0, a->distance);
    w.begin("circle").attr("class", "clearance-circle").attr("cx", f.x(centre.x())).attr("cy", f.y(centre.y()))
        .attr("r", r * f.s).attr("fill", "none").attr("stroke", a == near.front() ? "#d62020" : "#666666")
        .attr("stroke-width", 1).attr("stroke-dasharray", "2 2");
    w.textElement("title", obstacleLabel(d, k) + ": closest approach " + num(1000.0 * a->distance, 1) + " mm (" +
                               (a->link == kUpperArm ? "upper arm" : "forearm") + ") at t = " + num(a->t, 3) + " s");
    w.end();
    // Closest points: on the link's centre line, and on the obstacle's boundary.
    w.begin("line").attr("x1", f.x(a->on_obstacle.x())).attr("y1", f.y(a->on_obstacle.y())).attr("x2", f.x(a->on_link.x()))
        .attr("y2", f.y(a->on_link.y())).attr("stroke", "#d62020").attr("stroke-width", 1.2).end();
    const Point2 lab = centre + (r + 0.02) * dir;
    w.begin("text").attr("x", f.x(lab.x())).attr("y", f.y(lab.y())).attr("font-size", 11).attr("fill", "#b01010")
        .attr("text-anchor", dir.x() >= 0 ? "start" : "end").text(num(1000.0 * a->distance, 1) + " mm").end();
  }
  w.end();

  // The arm along the motion.
  w.begin("g").attr("id", "poses");
  for (int i = 0; i < kWorkspacePoses; ++i) {
    const double t = d.duration * i / (kWorkspacePoses - 1);
    const bool end = i == 0 || i == kWorkspacePoses - 1;
    drawArm(w, d, f, poseAt(d, t), end ? (i == 0 ? "arm-pose start" : "arm-pose goal") : "arm-pose", end ? 1.0 : 0.45);
  }
  w.end();
  for (const TimedPose& p : d.elbow_flips) drawArm(w, d, f, p.q, "elbow-flip", 0.9, "#e07b00", "#e07b00");
  if (d.tightest.valid) drawArm(w, d, f, d.tightest.q, "tightest-pose", 0.9, "#d62020", "#d62020");
  w.end();

  // Legend.
  double ly = f.top + 6;
  auto text = [&](const std::string& s, double x) {
    w.begin("text").attr("x", x).attr("y", ly + 10).attr("font-size", 12).text(s).end();
  };
  auto swatch = [&](const char* colour, const char* dash, double width_px) {
    w.begin("line").attr("x1", legend_x).attr("y1", ly + 6).attr("x2", legend_x + 28).attr("y2", ly + 6).attr("stroke", colour)
        .attr("stroke-width", width_px);
    if (dash) w.attr("stroke-dasharray", dash);
    w.end();
  };
  w.begin("g").attr("id", "legend");
  swatch("#000000", nullptr, 2.5);
  text("upper arm", legend_x + 36);
  ly += 18;
  swatch("#1f4fd8", nullptr, 2.5);
  text("forearm", legend_x + 36);
  ly += 18;
  swatch("#12a012", "6 4", 2);
  text("tool-tip trace", legend_x + 36);
  ly += 18;
  text(std::to_string(kWorkspacePoses) + " poses evenly spaced in time", legend_x);
  ly += 16;
  text(d.timeline_is_trajectory ? "(timed trajectory, " + num(d.duration, 3) + " s)"
                                : "(path at uniform time per waypoint)",
       legend_x);
  ly += 22;
  swatch("#666666", "2 2", 1);
  text("closest approach (near obstacles)", legend_x + 36);
  ly += 18;
  if (d.tightest.valid) {
    swatch("#d62020", nullptr, 2.5);
    text("tightest: " + num(1000.0 * d.tightest.distance, 1) + " mm, " + obstacleLabel(d, static_cast<std::size_t>(d.tightest.obstacle)) +
             " " + (d.tightest.link == kUpperArm ? "upper arm" : "forearm"),
         legend_x + 36);
    ly += 18;
  }
  if (!d.elbow_flips.empty()) {
    swatch("#e07b00", nullptr, 2.5);
    text("elbow flip (q2 = 0) x" + std::to_string(d.elbow_flips.size()), legend_x + 36);
    ly += 18;
  }
  if (d.clearance > 0.0) {
    swatch("#555555", "3 3", 1);
    text("required clearance " + num(1000.0 * d.clearance, 1) + " mm", legend_x + 36);
    ly += 18;
  }
  bool any_polygon = false, fence = false;
  for (std::size_t k = 0; k < d.obstacles.size(); ++k) {
    fence = fence || isFence(d, k);
    any_polygon = any_polygon || (d.obstacles[k].isPolygon() && !isFence(d, k));
  }
  if (any_polygon) {
    w.begin("path").attr("d", "M" + num(legend_x) + " " + num(ly + 12) + "l6 -12h16l6 12z").attr("fill", obstacleColour(0))
        .attr("fill-opacity", 0.35).attr("stroke", obstacleColour(0)).end();
    text("polygon / box obstacle (K1, K2, ...)", legend_x + 36);
    ly += 18;
  }
  if (fence) {
    swatch(obstacleFill(d, d.obstacles.size() - 1).c_str(), "9 5", 2);
    text("keep-in fence (links stay inside)", legend_x + 36);
    ly += 18;
  }
  w.begin("path").attr("d", "M" + num(legend_x) + " " + num(ly) + "h28v12h-28z").attr("fill", "#f3f0e6").attr("stroke", "#b9ad86")
      .attr("stroke-dasharray", "4 3").end();
  text("reach annulus", legend_x + 36);
  ly += 18;
  swatch("#b9ad86", nullptr, 1);
  text("tip with a joint at its limit", legend_x + 36);
  w.end();
  return w.finish();
}

}  // namespace plot
}  // namespace scara_planner
