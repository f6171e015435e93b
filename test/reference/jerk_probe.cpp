// Prints scara_planner's jerk-limited times for the cases read from stdin, for
// ruckig_reference_test.py to compare with ruckig (an independent time-optimal generator):
//   axis D V A J          -> restToRestTime(D, {V, A, J}), seconds
//   line DQ1 DQ2          -> duration of timeViaPath on the straight joint motion (0, 0) -> (DQ1, DQ2)
//                            under the default JerkLimits, seconds
// One number per line, in the order of the cases (%.17g).
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

#include "scara_planner/scara_planner.hpp"
#include "scara_planner/third_axis.hpp"

using namespace scara_planner;

int main() {
  PlannerConfig cfg;
  cfg.robot.limits = {JointRange{-3.0, 3.0}, JointRange{-3.0, 3.0}};
  cfg.step = {0.5, 0.5};
  Planner<> planner;
  if (planner.configure(cfg) != Status::kOk) return 2;
  const MapCollisionChecker<Planner<>::Map> checker(planner.obstacleMap());
  std::string line;
  while (std::getline(std::cin, line)) {
    std::istringstream in(line);
    std::string kind;
    if (!(in >> kind)) continue;
    if (kind == "axis") {
      double d, v, a, j;
      in >> d >> v >> a >> j;
      std::printf("%.17g\n", restToRestTime(d, AxisLimits{v, a, j}));
    } else if (kind == "line") {
      double x, y;
      in >> x >> y;
      Buffer<JointVector, 0> pts;
      if (!pts.pushBack(JointVector(0.0, 0.0)) || !pts.pushBack(JointVector(x, y))) return 2;
      ViaTrajectory<> t;
      if (timeViaPath(checker, pts, JerkLimits{}, ViaOptions{}, &t) != Status::kOk) return 1;
      std::printf("%.17g\n", t.duration());
    } else {
      return 2;
    }
  }
  return 0;
}
