// cspace_hash: one hash of the C-spaces of many seeded random maps (random arms, joint limits,
// grid steps 0.25-6 deg, 1-6 circles, clearance on some), in both cell modes. Two builds print
// the same line exactly when their C-space construction blocks the same cells on every map,
// e.g. before and after an optimisation:
//
//   cspace_hash [SEED (default 7)] [MAPS (default 600)]
//
// (MAPS maps, each rasterised in conservative and in centre mode.)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "scara_planner/obstacle_map.hpp"

int main(int argc, char** argv) {
  namespace sp = scara_planner;
  const unsigned long seed = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 7;
  const int maps = argc > 2 ? std::atoi(argv[2]) : 600;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  unsigned long long total = 0;
  std::size_t blocked = 0, cells = 0;
  for (int t = 0; t < maps; ++t) {
    sp::Robot robot;
    robot.link_length = {0.1 + 0.5 * u(rng), 0.05 + 0.5 * u(rng)};
    robot.link_radius = {t % 3 == 0 ? 0.0 : 0.03 * u(rng), t % 2 == 0 ? 0.0 : 0.03 * u(rng)};
    const double step = t % 4 == 0 ? 0.25 : (t % 4 == 1 ? 1.0 : (t % 4 == 2 ? 3.0 : 6.0));
    const double step2 = step * (t % 3 == 0 ? 1.0 : 0.5);
    double w1 = 6.0 * std::floor(10 + 20 * u(rng));
    const double w2 = 6.0 * std::floor(10 + 20 * u(rng));
    if (t % 7 == 0) w1 = 180;  // a full turn of joint 1
    robot.limits[0] = {sp::degToRad(-w1), sp::degToRad(w1)};
    robot.limits[1] = {sp::degToRad(-w2), sp::degToRad(w2)};
    sp::GridSpec spec = sp::GridSpec::fromRobot(robot, 0.0);
    spec.step = {sp::degToRad(step), sp::degToRad(step2)};
    sp::GridGeometry grid;
    if (sp::GridGeometry::make(spec, &grid) != sp::Status::kOk) {
      std::fprintf(stderr, "cspace_hash: map %d: grid refused\n", t);
      return 1;
    }
    for (sp::CellMode mode : {sp::CellMode::kConservative, sp::CellMode::kCenter}) {
      sp::CSpaceOptions options;
      options.mode = mode;
      options.clearance = t % 5 == 0 ? 0.01 : 0.0;
      sp::ObstacleMap<> map;
      if (map.configure(robot, grid, options) != sp::Status::kOk) {
        std::fprintf(stderr, "cspace_hash: map %d: configure failed\n", t);
        return 1;
      }
      const int n = 1 + t % 6;
      for (int k = 0; k < n; ++k) {
        const double r = robot.reach() * 1.3 * u(rng), a = 2.0 * sp::kPi * u(rng);
        if (map.add(sp::CircleObstacle{r * std::cos(a), r * std::sin(a), 0.005 + 0.12 * u(rng)}) != sp::Status::kOk) {
          std::fprintf(stderr, "cspace_hash: map %d: circle refused\n", t);
          return 1;
        }
      }
      unsigned long long h = 1469598103934665603ull;  // FNV-1a over the blocked flags
      for (std::size_t i = 0; i < grid.cellCount(); ++i)
        h = (h ^ static_cast<unsigned long long>(map.blocked(static_cast<sp::CellIndex>(i)))) * 1099511628211ull;
      total = total * 31 + h;
      blocked += map.blockedCount();
      cells += grid.cellCount();
    }
  }
  std::printf("seed %lu, %d maps x 2 modes, %zu cells, %zu blocked: hash %016llx\n", seed, maps, cells, blocked, total);
  return 0;
}
