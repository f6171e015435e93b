// side.svg: the third axis seen from the side. The tool's lowest point z against the tip's path
// length in the plane (the trajectory samples), the obstacles the tool passes over as bars from
// the base plane to their tops where the tool may be above them (the planner's certified
// intervals), the
// stroke [z_min, z_max] dashed and the links' underside as a solid line. XY starts and ends at
// the dotted verticals. The root carries data-peak-m, data-duration-s and data-bands.
#pragma once

#include <string>
#include <utility>

#include "plot/plot_data.hpp"

namespace scara_planner {
namespace plot {

/// Pixel size (width, height) of sideSvg(d).
std::pair<double, double> sideSize(const PlotData& d);

/// The figure; d.side.present must hold (otherwise an empty figure with a note).
std::string sideSvg(const PlotData& d);

}  // namespace plot
}  // namespace scara_planner
