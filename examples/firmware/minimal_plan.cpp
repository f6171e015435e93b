// The planning path alone, for its flash size (doc/firmware.md): configure, setObstacles and
// plan of the reference case on the RAM-budget planner, no output but the exit status.
#include "board.hpp"
#include "scara_planner/planner.hpp"

namespace sp = scara_planner;

namespace {
sp::Planner<1600, 8> g_planner;
sp::PathResult<128> g_path;
const sp::CircleObstacle kCircles[2] = {{0.35, 0.40, 0.08}, {0.20, -0.42, 0.06}};
}  // namespace

int main() {
  if (g_planner.configure(sp::PlannerConfig{}) != sp::Status::kOk) return 1;
  if (g_planner.setObstacles(kCircles, 2) != sp::Status::kOk) return 1;
  const sp::Status s = g_planner.plan(sp::JointVector(sp::degToRad(-117.0), sp::degToRad(-117.0)),
                                      sp::JointVector(sp::degToRad(117.0), sp::degToRad(117.0)), &g_path);
  return s == sp::Status::kOk && g_path.cell_ids.size() == 66 ? 0 : 1;
}
