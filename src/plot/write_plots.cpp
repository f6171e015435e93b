#include "plot/write_plots.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "plot/cspace_plot.hpp"
#include "plot/html_index.hpp"
#include "plot/motion_plot.hpp"
#include "plot/plot_data.hpp"
#include "plot/side_plot.hpp"
#include "plot/workspace_plot.hpp"
#include "scenario_runner.hpp"

namespace scara_planner {
namespace {

bool writeFile(const std::filesystem::path& p, const std::string& text, std::string* error) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  if (out) out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (out) out.close();
  if (!out) {
    if (error) *error = "cannot write " + p.string() + ": " + std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace

bool writePlots(const RunReport& report, const std::string& dir, std::string* error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    if (error) *error = "cannot create directory " + dir + ": " + (ec ? ec.message() : "not a directory");
    return false;
  }
  const plot::PlotData d = plot::plotDataFrom(report);
  const fs::path base(dir);
  return writeFile(base / "cspace.svg", plot::cspaceSvg(d), error) &&
         writeFile(base / "workspace.svg", plot::workspaceSvg(d), error) &&
         writeFile(base / "motion.svg", plot::motionSvg(d), error) &&
         (!d.side.present || writeFile(base / "side.svg", plot::sideSvg(d), error)) &&
         writeFile(base / "index.html", plot::indexHtml(d), error);
}

}  // namespace scara_planner
