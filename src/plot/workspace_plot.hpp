// workspace.svg: the XY plane seen from above (+Y up): reach annulus, obstacles K1.. (circles,
// and polygons and boxes as filled polygons, each with the clearance band it must keep), the
// keep-in fence as a dashed outline with its outside shaded, the arm at evenly spaced times
// along the motion (upper arm black, forearm blue), the tool-tip trace (green dashed) and,
// where the motion comes closest to each obstacle, a clearance circle that reaches the link
// with the distance; the overall tightest pose is drawn in red. Elbow flips (q2 crossing 0)
// are drawn in orange. Machine-checkable data on the root: data-poses, data-obstacles,
// data-fence; each obstacle's <g class="obstacle"> has data-obstacle and data-kind.
#pragma once

#include <string>
#include <utility>

#include "plot/plot_data.hpp"
#include "plot/svg_writer.hpp"

namespace scara_planner {
namespace plot {

/// Maps metres to pixels: x right, y up, base at (cx, cy).
struct WorkspaceFrame {
  double left = 60, top = 58, size = 640;
  double cx = 0, cy = 0, s = 1;  ///< pixel centre and pixels per metre
  double x(double xm) const { return cx + s * xm; }
  double y(double ym) const { return cy - s * ym; }
  static WorkspaceFrame fit(const PlotData& d);
};

/// Poses shown along the motion: evenly spaced in time, first and last included.
constexpr int kWorkspacePoses = 11;

/// The static scene both workspace.svg and motion.svg draw: axes, reach annulus, obstacles
/// and, when `trace`, the tool-tip trace.
void drawWorkspaceScene(SvgWriter& w, const PlotData& d, const WorkspaceFrame& f, bool trace);

/// One arm pose as a <g class=...>: capsules when the links have radii, centre lines, joints.
void drawArm(SvgWriter& w, const PlotData& d, const WorkspaceFrame& f, const JointVector& q, const std::string& cls,
             double opacity, const char* upper_colour = "#000000", const char* fore_colour = "#1f4fd8");

/// Pixel size (width, height) of workspaceSvg(d).
std::pair<double, double> workspaceSize(const PlotData& d);

std::string workspaceSvg(const PlotData& d);

}  // namespace plot
}  // namespace scara_planner
