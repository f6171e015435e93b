// Shared helpers for the core tests: scenario files, conversion to the independent reference's
// types, random scenarios with a printed, replayable seed.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <dirent.h>
#include <functional>
#include <map>
#include <queue>
#include <random>
#include <string>
#include <vector>

#include "reference/reference.hpp"
#include "scara_planner/scara_planner.hpp"
#include "scenario.hpp"

namespace scara_test {

namespace sp = scara_planner;
namespace ref = scara_planner_ref;

/// Every *.yaml under the test scenario directory, sorted.
inline std::vector<std::string> scenarioFiles() {
  std::vector<std::string> out;
  const std::string dir = SCARA_PLANNER_SCENARIO_DIR;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n.size() > 5 && n.substr(n.size() - 5) == ".yaml") out.push_back(dir + "/" + n);
    }
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

inline sp::Scenario loadScenario(const std::string& path) {
  sp::Scenario s;
  std::string err;
  EXPECT_TRUE(sp::readScenarioFile(path, &s, &err)) << err;
  return s;
}

inline ref::RefRobot toRef(const sp::Robot& r) {
  ref::RefRobot o;
  o.l1 = r.link_length[0];
  o.l2 = r.link_length[1];
  o.r1 = r.link_radius[0];
  o.r2 = r.link_radius[1];
  o.lo1 = r.limits[0].lower;
  o.hi1 = r.limits[0].upper;
  o.lo2 = r.limits[1].lower;
  o.hi2 = r.limits[1].upper;
  return o;
}

inline std::vector<ref::RefCircle> toRef(const std::vector<sp::CircleObstacle>& cs) {
  std::vector<ref::RefCircle> o;
  for (const auto& c : cs) o.push_back(ref::RefCircle{c.x, c.y, c.radius});
  return o;
}

/// The circles of a scenario's obstacle list (a test failure for a polygon or box: the circle
/// reference knows only circles).
inline std::vector<ref::RefCircle> toRef(const std::vector<sp::Shape>& shapes) {
  std::vector<ref::RefCircle> o;
  for (const auto& s : shapes) {
    EXPECT_FALSE(s.isPolygon()) << "the circle reference was given a " << sp::toString(s.kind);
    o.push_back(ref::RefCircle{s.circle.x, s.circle.y, s.circle.radius});
  }
  return o;
}

/// Seed from SCARA_TEST_SEED or a fixed default; printed so a failure can be replayed.
inline unsigned testSeed(unsigned fallback) {
  const char* env = std::getenv("SCARA_TEST_SEED");
  const unsigned seed = env ? static_cast<unsigned>(std::strtoul(env, nullptr, 10)) : fallback;
  std::printf("[ seed     ] SCARA_TEST_SEED=%u\n", seed);
  return seed;
}

/// A random, small (<= ~6400 cells) scenario with obstacles placed where they matter.
inline sp::Scenario randomScenario(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  sp::Scenario s;
  s.name = "random";
  s.robot.link_length = {0.15 + 0.5 * u(rng), 0.1 + 0.5 * u(rng)};
  s.robot.link_radius = {u(rng) < 0.5 ? 0.0 : 0.03 * u(rng), u(rng) < 0.5 ? 0.0 : 0.03 * u(rng)};
  const double steps[] = {2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0, 15.0};
  const double step = steps[rng() % 9];
  for (int k = 0; k < 2; ++k) {
    const int n = 4 + static_cast<int>(rng() % static_cast<unsigned>(std::max(1.0, 300.0 / step - 4)));
    const double lo = -step * std::floor(u(rng) * n);
    s.robot.limits[k] = sp::JointRange{sp::degToRad(lo), sp::degToRad(lo + n * step)};
  }
  s.step = {sp::degToRad(step), sp::degToRad(step)};
  const int n_obs = static_cast<int>(rng() % 7);
  const double reach = s.robot.reach();
  for (int i = 0; i < n_obs; ++i) {
    const double d = reach * (0.05 + 1.1 * u(rng));
    const double a = sp::kTwoPi * u(rng);
    s.obstacles.push_back(sp::Shape::makeCircle(d * std::cos(a), d * std::sin(a), reach * 0.15 * u(rng)));
  }
  auto randomQ = [&]() {
    return sp::JointVector(s.robot.limits[0].lower + u(rng) * s.robot.limits[0].width(),
                           s.robot.limits[1].lower + u(rng) * s.robot.limits[1].width());
  };
  s.start = randomQ();
  s.goal = randomQ();
  return s;
}

inline std::vector<sp::Scenario> randomScenarios(unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::vector<sp::Scenario> out;
  for (int i = 0; i < count; ++i) out.push_back(randomScenario(rng));
  return out;
}

/// The core's blocked flags indexed by id - 1.
template <typename Map>
std::vector<bool> blockedById(const Map& map) {
  const sp::GridGeometry& g = map.grid();
  std::vector<bool> out(g.cellCount());
  for (int row = 0; row < g.rows(); ++row)
    for (int col = 0; col < g.cols(); ++col) out[g.id(sp::Cell{col, row}) - 1] = map.blocked(sp::Cell{col, row});
  return out;
}

}  // namespace scara_test
