// Adapters from the core's types to the trajectory oracle's plain structs, and the seed of the
// randomised trajectory-layer tests (SCARA_TEST_SEED overrides it), shared by their test files.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "core/trajectory_oracle.hpp"
#include "scara_planner/shape.hpp"
#include "scara_planner/types.hpp"

namespace scara_planner {
namespace oracle_adapters {

inline unsigned testSeed() {
  const char* env = std::getenv("SCARA_TEST_SEED");
  return env ? static_cast<unsigned>(std::strtoul(env, nullptr, 10)) : 20240611u;
}

inline traj_oracle::Arm armOf(const Robot& r) {
  return traj_oracle::Arm{r.link_length[0], r.link_length[1], r.link_radius[0], r.link_radius[1]};
}

inline std::vector<traj_oracle::Disk> disksOf(const std::vector<CircleObstacle>& c) {
  std::vector<traj_oracle::Disk> d;
  for (const CircleObstacle& x : c) d.push_back(traj_oracle::Disk{x.x, x.y, x.radius});
  return d;
}

/// The discs of a scenario's obstacle list; a polygon or fence is a test failure (the oracle
/// knows discs only).
inline std::vector<traj_oracle::Disk> disksOf(const std::vector<Shape>& shapes) {
  std::vector<traj_oracle::Disk> d;
  for (const Shape& s : shapes) {
    if (s.isPolygon()) ADD_FAILURE() << "the disc oracle was given a " << toString(s.kind);
    d.push_back(traj_oracle::Disk{s.circle.x, s.circle.y, s.circle.radius});
  }
  return d;
}

}  // namespace oracle_adapters
}  // namespace scara_planner
