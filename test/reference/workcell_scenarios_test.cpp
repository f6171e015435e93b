// The workcell scenarios (test/scenarios/workcell/*.yaml: polygons, boxes, circles, a keep-in
// fence) against the independent reference. The files are read here with yaml-cpp directly
// (test-only code, the keys of test/scenarios/README.md), so that this test does not depend on
// the CLI's reader. For every file:
//  * the core's cells (ObstacleMap via Planner::obstacles()) equal the reference's, both cell
//    modes, on the coarsest grid of 6, 5, 4, 3, 2 or 1 deg that divides the joint ranges, and
//    on the file's own grid when it has at most kOwnGridCells cells (always for the files in
//    kOneDegreeFiles, which are also checked at 1 deg);
//  * plan() on the file's own grid: the status agrees with the reference's endpoint margins;
//    a path is certified collision-free by the reference and costs what refDijkstra finds on
//    the core's cells, and, where the reference's own C-space was computed and has no
//    ambiguous cell, what refDijkstra finds there (a no_path: the reference finds no path).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "property/polygon_support.hpp"

namespace {

using namespace scara_property;
namespace fs = std::filesystem;

constexpr std::size_t kOwnGridCells = 30000;
const char* const kOneDegreeFiles[] = {"100_pick_place_conveyor", "101_l_fixture", "102_narrow_gap", "109_conveyor_narrow",
                                       "pick_place_cell"};

struct Workcell {
  sp::Robot robot;
  std::array<double, 2> step_deg{6.0, 6.0};
  double clearance = 0.0;
  PolygonScene scene;
  sp::JointVector start, goal;
};

std::array<double, 2> pairOf(const YAML::Node& n) {
  if (!n.IsSequence() || n.size() != 2) throw std::runtime_error("expected a pair");
  return {n[0].as<double>(), n[1].as<double>()};
}

std::vector<std::array<double, 2>> pointsOf(const YAML::Node& n) {
  std::vector<std::array<double, 2>> v;
  for (const YAML::Node& p : n) v.push_back(pairOf(p));
  return v;
}

Workcell load(const fs::path& file) {
  const YAML::Node root = YAML::LoadFile(file.string());
  Workcell w;
  const YAML::Node robot = root["robot"];
  const auto len = pairOf(robot["link_lengths"]);
  w.robot.link_length = {len[0], len[1]};
  if (robot["link_radii"]) {
    const auto rad = pairOf(robot["link_radii"]);
    w.robot.link_radius = {rad[0], rad[1]};
  } else {
    w.robot.link_radius = {0.0, 0.0};
  }
  for (int k = 0; k < 2; ++k) {
    const auto lim = pairOf(robot["joint_limits_deg"][k]);
    w.robot.limits[k] = sp::JointRange{sp::degToRad(lim[0]), sp::degToRad(lim[1])};
  }
  const YAML::Node step = root["grid"]["step_deg"];
  w.step_deg = step.IsSequence() ? pairOf(step) : std::array<double, 2>{step.as<double>(), step.as<double>()};
  if (root["clearance"]) w.clearance = root["clearance"].as<double>();
  for (const YAML::Node& o : root["obstacles"]) {
    if (o["polygon"]) {
      w.scene.shapes.push_back(ShapeGen::fromVertices('c', pointsOf(o["polygon"]), false));
    } else if (o["box"]) {
      const YAML::Node b = o["box"];
      const auto c = pairOf(b["center"]), s = pairOf(b["size"]);
      const double yaw = b["yaw_deg"] ? b["yaw_deg"].as<double>() : 0.0;
      ShapeGen g(0);
      w.scene.shapes.push_back(g.box(c[0], c[1], s[0], s[1], yaw));
    } else {
      w.scene.shapes.push_back(ShapeGen::circle(o["x"].as<double>(), o["y"].as<double>(), o["radius"].as<double>()));
    }
  }
  if (root["keep_in"]) w.scene.shapes.push_back(ShapeGen::fromVertices('k', pointsOf(root["keep_in"]), false));
  const auto s = pairOf(root["start_deg"]), g = pairOf(root["goal_deg"]);
  w.start = sp::JointVector(sp::degToRad(s[0]), sp::degToRad(s[1]));
  w.goal = sp::JointVector(sp::degToRad(g[0]), sp::degToRad(g[1]));
  return w;
}

std::vector<std::string> workcellFiles() {
  std::vector<std::string> out;
  const fs::path dir = fs::path(SCARA_PLANNER_SCENARIO_DIR) / "workcell";
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".yaml") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

bool divides(double width_deg, double step_deg) {
  const double n = width_deg / step_deg;
  return std::fabs(n - std::round(n)) < 1e-9 * std::max(1.0, n);
}

sp::PlannerConfig configOf(const Workcell& w, std::array<double, 2> step_deg, sp::CellMode mode) {
  sp::PlannerConfig cfg;
  cfg.robot = w.robot;
  cfg.step = {sp::degToRad(step_deg[0]), sp::degToRad(step_deg[1])};
  cfg.cspace.clearance = w.clearance;
  cfg.cspace.mode = mode;
  return cfg;
}

/// The core's cells at this step and mode against the reference; "" when they agree.
std::string auditAt(const Workcell& w, std::array<double, 2> step_deg, sp::CellMode mode, CSpaceAudit* out = nullptr) {
  sp::Planner<> planner;
  const sp::PlannerConfig cfg = configOf(w, step_deg, mode);
  if (planner.configure(cfg) != sp::Status::kOk) return "configure failed";
  const std::vector<sp::Shape> shapes = w.scene.coreShapes();
  std::size_t bad = 0;
  const sp::Status s = planner.setObstacles(shapes.data(), shapes.size(), &bad);
  if (s != sp::Status::kOk) return std::string("setObstacles: ") + sp::toKey(s) + " at " + std::to_string(bad);
  CSpaceAudit a = auditCSpaceWorld(planner.cspace(), cfg.step, w.scene.world());
  std::size_t blocked = 0;
  for (bool b : a.core_blocked) blocked += b;
  std::printf("[ workcell ]   %s cells at %g x %g deg: %lld cells, %zu blocked, %lld ambiguous\n", sp::toString(mode),
              step_deg[0], step_deg[1], a.cells, blocked, a.ambiguous);
  std::string p = a.problems;
  if (out) *out = std::move(a);
  return p;
}

class WorkcellScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(WorkcellScenario, CellsAndPlanAgreeWithReference) {
  const std::string name = GetParam();
  const fs::path file = fs::path(SCARA_PLANNER_SCENARIO_DIR) / "workcell" / (name + ".yaml");
  Workcell w;
  try {
    w = load(file);
  } catch (const std::exception& e) {
    FAIL() << file << ": " << e.what();
  }
  std::printf("[ workcell ] %s: %s\n", name.c_str(), w.scene.kinds().c_str());
  const double width[2] = {sp::radToDeg(w.robot.limits[0].width()), sp::radToDeg(w.robot.limits[1].width())};
  // 1. Cells on a coarse grid, both modes.
  double coarse = 0.0;
  for (double s : {6.0, 5.0, 4.0, 3.0, 2.0, 1.0}) {
    if (divides(width[0], s) && divides(width[1], s)) {
      coarse = s;
      break;
    }
  }
  ASSERT_GT(coarse, 0.0) << "no grid of 6..1 deg divides the joint ranges";
  for (sp::CellMode mode : {sp::CellMode::kConservative, sp::CellMode::kCenter}) {
    const std::string p = auditAt(w, {coarse, coarse}, mode);
    EXPECT_TRUE(p.empty()) << name << " at " << coarse << " deg, " << sp::toString(mode) << ":\n"
                           << w.scene.describe() << p;
  }
  const bool one_degree = std::find(std::begin(kOneDegreeFiles), std::end(kOneDegreeFiles), name) != std::end(kOneDegreeFiles);
  if (one_degree && coarse != 1.0) {
    const std::string p = auditAt(w, {1.0, 1.0}, sp::CellMode::kConservative);
    EXPECT_TRUE(p.empty()) << name << " at 1 deg:\n" << p;
  }

  // 2. Plan on the file's own grid.
  const sp::PlannerConfig cfg = configOf(w, w.step_deg, sp::CellMode::kConservative);
  sp::Planner<> planner;
  ASSERT_EQ(planner.configure(cfg), sp::Status::kOk);
  const std::vector<sp::Shape> shapes = w.scene.coreShapes();
  ASSERT_EQ(planner.setObstacles(shapes.data(), shapes.size()), sp::Status::kOk);
  const sp::GridGeometry& grid = planner.grid();
  CSpaceAudit own;
  bool have_own = false;
  if (grid.cellCount() <= kOwnGridCells || one_degree) {
    const std::string p = auditAt(w, w.step_deg, sp::CellMode::kConservative, &own);
    EXPECT_TRUE(p.empty()) << name << " on its own grid:\n" << p;
    have_own = p.empty();
  }
  sp::PathResult<> res;
  const sp::Status status = planner.plan(w.start, w.goal, &res);
  const ref::RefRobot rr = toRef(w.robot);
  const ref::RefWorld world = w.scene.world();
  const double m_start = ref::refMargin(rr, world, w.clearance, w.start.x(), w.start.y());
  const double m_goal = ref::refMargin(rr, world, w.clearance, w.goal.x(), w.goal.y());
  std::printf("[ workcell ]   plan at %g deg: %s, cost %.6f rad, start margin %.6g m, goal margin %.6g m\n", w.step_deg[0],
              sp::toKey(status), res.cost, m_start, m_goal);
  if (m_start < -kRefTol) {
    EXPECT_EQ(status, sp::Status::kStartInCollision);
  }
  if (m_start > kRefTol && m_goal < -kRefTol) {
    EXPECT_EQ(status, sp::Status::kGoalInCollision);
  }
  if (status == sp::Status::kStartInCollision) {
    EXPECT_LT(m_start, kRefTol);
  }
  if (status == sp::Status::kGoalInCollision) {
    EXPECT_LT(m_goal, kRefTol);
  }
  if (status != sp::Status::kOk && status != sp::Status::kNoPath) return;
  // The core's cells (all rasterised) and Dijkstra on them.
  const auto& map = planner.obstacleMap();
  std::vector<bool> core_blocked(grid.cellCount());
  for (int row = 0; row < grid.rows(); ++row)
    for (int col = 0; col < grid.cols(); ++col)
      core_blocked[grid.id(sp::Cell{col, row}) - 1] = map.blocked(sp::Cell{col, row});
  auto dijkstra = [&](const std::vector<bool>& blocked) {
    return ref::refDijkstra(grid.cols(), grid.rows(), cfg.step[0], cfg.step[1], blocked, static_cast<int>(res.start_cell),
                            static_cast<int>(res.goal_cell), cfg.search.corner_cutting);
  };
  const ref::RefDijkstraResult d = dijkstra(core_blocked);
  const bool ref_set = have_own && own.ambiguous == 0 && own.blocked_within_tol == 0 &&
                       !own.ref_blocked[res.start_cell - 1] && !own.ref_blocked[res.goal_cell - 1];
  const ref::RefDijkstraResult dr = ref_set ? dijkstra(own.ref_blocked) : ref::RefDijkstraResult{};
  if (status == sp::Status::kNoPath) {
    EXPECT_FALSE(d.found) << "the reference finds a path of cost " << d.cost;
    EXPECT_EQ(d.reachable, res.reachable_cells);
    if (ref_set) {
      EXPECT_FALSE(dr.found) << "Dijkstra on the reference's C-space finds cost " << dr.cost;
    }
    return;
  }
  const std::string pp = auditPathWorld(w.robot, world, w.clearance, res.waypoints, w.start, w.goal);
  EXPECT_TRUE(pp.empty()) << pp;
  ASSERT_TRUE(d.found);
  EXPECT_NEAR(res.cost, d.cost, 1e-9 * (1.0 + d.cost));
  if (ref_set) {
    ASSERT_TRUE(dr.found);
    EXPECT_NEAR(res.cost, dr.cost, 1e-9 * (1.0 + dr.cost));
  }
}

std::string paramName(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return "f" + s;
}

INSTANTIATE_TEST_SUITE_P(Files, WorkcellScenario, ::testing::ValuesIn(workcellFiles()), paramName);

TEST(WorkcellScenarioFiles, AtLeastTwentyFilesAreThere) {
  // The public ones (000..011, pick_place_cell) and the project's own (100..).
  const std::vector<std::string> files = workcellFiles();
  EXPECT_GE(files.size(), 20u);
  int own = 0;
  for (const std::string& f : files) own += f.rfind("1", 0) == 0;
  EXPECT_GE(own, 10);
}

}  // namespace
