// The one entry point the CLI calls: writes cspace.svg, workspace.svg, motion.svg, side.svg
// (runs with a Z axis) and index.html for a run into a directory (created when missing).
#pragma once

#include <string>

namespace scara_planner {

struct RunReport;

/// Returns false and sets *error (when given) to "cannot write <file>: <reason>" on failure.
/// Works for every report, failed runs included (the figures then show what exists).
bool writePlots(const RunReport& report, const std::string& dir, std::string* error);

}  // namespace scara_planner
