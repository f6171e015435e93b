// minimal_plan.cpp plus the trajectory layer (shorten, blend, time-parameterise), for the
// layer's extra flash size (doc/firmware.md).
#include "board.hpp"
#include "scara_planner/planner.hpp"
#include "scara_planner/shortcut.hpp"
#include "scara_planner/trajectory.hpp"

namespace sp = scara_planner;

namespace {
sp::Planner<1600, 8> g_planner;
sp::PathResult<128> g_path;
sp::Buffer<sp::JointVector, 130> g_shortened;  // shortenPath starts from a copy of the path
sp::BlendedPath<128> g_blended;
sp::Trajectory<128, 1024> g_trajectory;
const sp::CircleObstacle kCircles[2] = {{0.35, 0.40, 0.08}, {0.20, -0.42, 0.06}};
}  // namespace

int main() {
  if (g_planner.configure(sp::PlannerConfig{}) != sp::Status::kOk) return 1;
  if (g_planner.setObstacles(kCircles, 2) != sp::Status::kOk) return 1;
  if (g_planner.plan(sp::JointVector(sp::degToRad(-117.0), sp::degToRad(-117.0)),
                     sp::JointVector(sp::degToRad(117.0), sp::degToRad(117.0)), &g_path) != sp::Status::kOk)
    return 1;
  const auto checker = sp::makeCollisionChecker(g_planner.cspace());
  if (sp::shortenPath(checker, g_path.waypoints, sp::ShortcutOptions{}, &g_shortened) != sp::Status::kOk) return 1;
  if (sp::blendPath(checker, g_shortened, sp::BlendOptions{}, &g_blended) != sp::Status::kOk) return 1;
  if (sp::timeParameterize(g_blended, sp::JointLimits{}, sp::TimingOptions{}, &g_trajectory) != sp::Status::kOk)
    return 1;
  return g_trajectory.duration() > 0.0 ? 0 : 1;
}
