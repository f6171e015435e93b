// scara_plan: plans one scenario file (or the built-in reference case) and prints the result.
// Exit code 0: path found; 1: no path / start or goal unusable; 2: invalid input.
#include <cstdio>
#include <cstring>
#include <string>

#include "plan_report.hpp"
#include "plot/write_plots.hpp"
#include "scenario.hpp"
#include "scara_planner/names.hpp"
#include "scenario_runner.hpp"

namespace {

const char* kUsage =
    "usage: scara_plan [SCENARIO.yaml] [--json] [--cell-mode conservative|center] [--no-corner-cutting]\n"
    "                  [--search auto|astar|jump_point] [--plot DIR]\n"
    "  Without a scenario file, plans the built-in reference case (MR-401-600 arm, 6 deg grid,\n"
    "  obstacles (0.35, 0.40, r 0.08) and (0.20, -0.42, r 0.06), cell 1 -> cell 1600).\n"
    "  --search picks the grid search (default auto: jump points where they apply, else A*;\n"
    "  both give the optimal grid cost).\n"
    "  --plot DIR writes cspace.svg, workspace.svg, motion.svg, index.html and, for a scenario\n"
    "  with a Z axis (robot.z_stroke), side.svg into DIR.\n"
    "  Exit code: 0 path found, 1 no path, 2 invalid input.\n";

int usageError(const std::string& what) {
  std::fprintf(stderr, "scara_plan: %s\n%s", what.c_str(), kUsage);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace scara_planner;
  std::string path;
  bool json = false;
  std::string plot_dir;
  RunOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json") {
      json = true;
    } else if (a == "--no-corner-cutting") {
      options.corner_cutting = false;
    } else if (a == "--cell-mode" || a.rfind("--cell-mode=", 0) == 0) {
      std::string v;
      if (a == "--cell-mode") {
        if (i + 1 >= argc) return usageError("--cell-mode needs a value");
        v = argv[++i];
      } else {
        v = a.substr(std::strlen("--cell-mode="));
      }
      if (v == "conservative") options.cell_mode = CellMode::kConservative;
      else if (v == "center") options.cell_mode = CellMode::kCenter;
      else return usageError("unknown cell mode '" + v + "' (conservative or center)");
    } else if (a == "--search" || a.rfind("--search=", 0) == 0) {
      std::string v;
      if (a == "--search") {
        if (i + 1 >= argc) return usageError("--search needs a value");
        v = argv[++i];
      } else {
        v = a.substr(std::strlen("--search="));
      }
      if (!parseName(v.c_str(), &options.search))
        return usageError("unknown search '" + v + "' (" + namesOf(SearchAlgorithm{}) + ")");
    } else if (a == "--plot" || a.rfind("--plot=", 0) == 0) {
      if (a == "--plot") {
        if (i + 1 >= argc) return usageError("--plot needs a directory");
        plot_dir = argv[++i];
      } else {
        plot_dir = a.substr(std::strlen("--plot="));
      }
      if (plot_dir.empty()) return usageError("--plot needs a directory");
    } else if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      return usageError("unknown option '" + a + "'");
    } else if (path.empty()) {
      path = a;
    } else {
      return usageError("more than one scenario file given");
    }
  }

  const std::string conflict = searchConflict(options.search, options.cell_mode, options.corner_cutting);
  if (!conflict.empty()) return usageError("--search " + conflict);

  Scenario scenario;
  if (path.empty()) {
    scenario = referenceScenario();
  } else {
    std::string error;
    if (!readScenarioFile(path, &scenario, &error)) {
      if (json) {
        nlohmann::json j;
        j["status"] = "invalid_input";
        j["message"] = error;
        std::printf("%s\n", j.dump().c_str());
      } else {
        std::fprintf(stderr, "scara_plan: %s\n", error.c_str());
      }
      return 2;
    }
  }

  const RunReport report = runScenario(scenario, options);
  if (json) {
    nlohmann::json j = toJson(report);
    if (exitCodeOf(report.status) == 2 && isInputError(report.status)) j["status"] = "invalid_input";
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::fputs(toText(report).c_str(), stdout);
  }
  if (!plot_dir.empty()) {
    std::string error;
    if (!writePlots(report, plot_dir, &error)) {
      std::fprintf(stderr, "scara_plan: %s\n", error.c_str());
      return 2;
    }
  }
  return exitCodeOf(report.status);
}
