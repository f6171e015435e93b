// Runs the real scara_plan binary and the scenario reader on good and bad input, and checks its
// answers on the workcell scenarios against the independent geometry of cli/workcell_geometry.hpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "cli/cli_run.hpp"
#include "cli/workcell_geometry.hpp"
#include "reference/reference.hpp"
#include "scenario.hpp"

namespace {

using cli_run::CliRun;
using cli_run::replaced;
using cli_run::run;
using cli_run::writeTemp;

const char* const kGood = cli_run::kReferenceScenario;

}  // namespace

TEST(Cli, NoArgumentsPlansTheReferenceCase) {
  const CliRun r = run("");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("40 x 40 = 1600 cells"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("blocked cells"), std::string::npos);
  EXPECT_NE(r.out.find("(-117.0, -117.0)"), std::string::npos);
  EXPECT_NE(r.out.find("(117.0, 117.0)"), std::string::npos);
  EXPECT_NE(r.out.find("timing"), std::string::npos);
}

TEST(Cli, JsonOfTheReferenceFileMatchesTheBuiltInCase) {
  const CliRun builtin = run("--json");
  const CliRun file = run(writeTemp("ref.yaml", kGood) + " --json");
  ASSERT_EQ(builtin.exit_code, 0);
  ASSERT_EQ(file.exit_code, 0);
  const auto a = nlohmann::json::parse(builtin.out);
  const auto b = nlohmann::json::parse(file.out);
  EXPECT_EQ(a["status"], "ok");
  EXPECT_EQ(a["cell_ids"], b["cell_ids"]);
  EXPECT_EQ(a["blocked_cell_ids"], b["blocked_cell_ids"]);
  EXPECT_EQ(a["cell_ids"].front(), 1);
  EXPECT_EQ(a["cell_ids"].back(), 1600);
  EXPECT_EQ(a["blocked_cells"].get<std::size_t>(), a["blocked_cell_ids"].size());
  for (const char* key : {"message", "path_deg", "cost_deg", "expanded", "timing_us"}) EXPECT_TRUE(a.contains(key)) << key;
  for (const char* key : {"cspace", "search", "total"}) EXPECT_TRUE(a["timing_us"].contains(key)) << key;
  const auto& path = a["path_deg"];
  EXPECT_DOUBLE_EQ(path.front()[0].get<double>(), -117.0);
  EXPECT_DOUBLE_EQ(path.back()[1].get<double>(), 117.0);
  // Cost of the path as printed equals cost_deg (a grid path between cell centres).
  double len = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i)
    len += std::hypot(path[i][0].get<double>() - path[i - 1][0].get<double>(),
                      path[i][1].get<double>() - path[i - 1][1].get<double>());
  EXPECT_NEAR(len, a["cost_deg"].get<double>(), 1e-9);
}

TEST(Cli, CellModeAndCornerCuttingFlags) {
  const CliRun c = run("--json --cell-mode center");
  const CliRun n = run("--json --no-corner-cutting");
  ASSERT_EQ(c.exit_code, 0) << c.out;
  ASSERT_EQ(n.exit_code, 0) << n.out;
  const auto jc = nlohmann::json::parse(c.out);
  const auto jd = nlohmann::json::parse(run("--json").out);
  EXPECT_EQ(jc["cell_mode"], "center");
  // Centre mode blocks a subset of the conservative cells.
  EXPECT_LT(jc["blocked_cells"].get<int>(), jd["blocked_cells"].get<int>());
  EXPECT_EQ(nlohmann::json::parse(n.out)["corner_cutting"], false);
  EXPECT_EQ(run("--cell-mode sideways").exit_code, 2);
  EXPECT_EQ(run("--bogus").exit_code, 2);
}

TEST(Cli, SearchFlagPicksTheSearchAndBothGiveTheSameCost) {
  const auto deflt = nlohmann::json::parse(run("--json").out);
  const CliRun a = run("--json --search astar");
  const CliRun j = run("--json --search=jump_point");
  ASSERT_EQ(a.exit_code, 0) << a.out;
  ASSERT_EQ(j.exit_code, 0) << j.out;
  const auto ja = nlohmann::json::parse(a.out), jj = nlohmann::json::parse(j.out);
  EXPECT_EQ(deflt["search"], "jump_point");  // auto, conservative cells, corner cutting
  EXPECT_EQ(ja["search"], "astar");
  EXPECT_EQ(jj["search"], "jump_point");
  EXPECT_EQ(ja["expanded"], 666);  // the reference case's plain A* figure
  EXPECT_LT(jj["expanded"].get<int>(), 100);
  EXPECT_GT(jj["scanned"].get<int>(), 0);
  EXPECT_EQ(ja["scanned"], 0);
  EXPECT_NEAR(ja["cost_deg"].get<double>(), jj["cost_deg"].get<double>(), 1e-9);
  // Centre cells: jump points, their path's moves checked; the same cost as A*.
  const auto centre = nlohmann::json::parse(run("--json --cell-mode center").out);
  const auto centre_astar = nlohmann::json::parse(run("--json --cell-mode center --search astar").out);
  EXPECT_EQ(centre["search"], "jump_point");
  EXPECT_EQ(centre_astar["search"], "astar");
  EXPECT_NEAR(centre["cost_deg"].get<double>(), centre_astar["cost_deg"].get<double>(), 1e-9);
  // Where jump points do not apply: auto falls back to A*, an explicit request is an input error.
  EXPECT_EQ(nlohmann::json::parse(run("--json --no-corner-cutting").out)["search"], "astar");
  const CliRun bad = run("--json --no-corner-cutting --search jump_point");
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_EQ(run("--search dfs").exit_code, 2);
  EXPECT_EQ(run("--search").exit_code, 2);
}

TEST(Cli, ExitCodesForNoPathAndCollision) {
  const std::string dir = SCARA_PLANNER_SCENARIO_DIR;
  const CliRun wall = run(dir + "/008_no_path_wall.yaml --json");
  EXPECT_EQ(wall.exit_code, 1);
  const auto j = nlohmann::json::parse(wall.out);
  EXPECT_EQ(j["status"], "no_path");
  EXPECT_NE(j["message"].get<std::string>().find("reaches"), std::string::npos);
  const CliRun blocked = run(dir + "/013_start_blocked.yaml --json");
  EXPECT_EQ(blocked.exit_code, 1);
  EXPECT_EQ(nlohmann::json::parse(blocked.out)["status"], "start_in_collision");
  const CliRun same = run(dir + "/012_start_eq_goal.yaml --json");
  EXPECT_EQ(same.exit_code, 0);
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(same.out)["cost_deg"].get<double>(), 0.0);
}

using cli_run::BadCase;

class CliBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliBadInput, ExitsTwoAndNamesKeyAndLine) {
  const BadCase& c = GetParam();
  const std::string text = replaced(kGood, c.from, c.to);
  const CliRun r = run(writeTemp(std::string(c.name) + ".yaml", text) + " --json");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "invalid_input");
  const std::string msg = j["message"];
  EXPECT_NE(msg.find(c.expect_key), std::string::npos) << msg;
  if (c.expect_line > 0) {
    EXPECT_NE(msg.find(":" + std::to_string(c.expect_line) + ":"), std::string::npos) << msg;
  }
  // Without --json the message goes to stderr and the exit code is the same.
  EXPECT_EQ(run(writeTemp(std::string(c.name) + "2.yaml", text)).exit_code, 2);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadInput,
    ::testing::Values(
        BadCase{"unknown_key", "grid:\n  step_deg: 6.0", "grid:\n  step_deg: 6.0\n  stpe: 1", "grid.stpe", 7},
        BadCase{"unknown_top", "start_deg", "colour: red\nstart_deg", "colour", 10},
        BadCase{"missing_goal", "goal_deg: [117, 117]\n", "", "goal_deg", 0},
        BadCase{"nan_radius", "radius: 0.08", "radius: .nan", "obstacles[0].radius", 8},
        BadCase{"inf_x", "x: 0.35", "x: .inf", "obstacles[0].x", 8},
        BadCase{"negative_radius", "radius: 0.06", "radius: -0.06", "obstacles[1].radius", 9},
        BadCase{"negative_length", "[0.35, 0.25]", "[0.35, -0.25]", "robot.link_lengths", 2},
        BadCase{"zero_length", "[0.35, 0.25]", "[0.0, 0.25]", "robot.link_lengths", 2},
        BadCase{"negative_link_radius", "link_radii: [0.0, 0.0]", "link_radii: [0.0, -0.01]", "robot.link_radii", 3},
        BadCase{"step_not_dividing", "step_deg: 6.0", "step_deg: 7.0", "grid.step_deg", 6},
        BadCase{"step_zero", "step_deg: 6.0", "step_deg: 0", "grid.step_deg", 6},
        BadCase{"limits_inverted", "[[-120, 120], [-120, 120]]", "[[120, -120], [-120, 120]]", "robot.joint_limits_deg[0]", 4},
        BadCase{"limits_too_wide", "[[-120, 120], [-120, 120]]", "[[-200, 200], [-120, 120]]", "robot.joint_limits_deg[0]", 4},
        BadCase{"not_a_number", "x: 0.35", "x: abc", "obstacles[0].x", 8},
        BadCase{"short_list", "start_deg: [-117, -117]", "start_deg: [-117]", "start_deg", 10},
        BadCase{"both_goals", "goal_deg: [117, 117]", "goal_deg: [117, 117]\ngoal_xy: [0.3, 0.3]", "goal", 0},
        BadCase{"bad_yaml", "grid:", "grid: [", "YAML", 0}),
    [](const ::testing::TestParamInfo<BadCase>& param_info) { return std::string(param_info.param.name); });

TEST(Cli, StartOutsideTheLimitsIsAnInputError) {
  const CliRun r = run(writeTemp("outside.yaml", replaced(kGood, "start_deg: [-117, -117]", "start_deg: [-130, -117]")) +
                       " --json");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "start_out_of_limits");
  EXPECT_NE(j["message"].get<std::string>().find("(-130, -117) deg"), std::string::npos) << j["message"];
}

TEST(Cli, MissingFileAndEmptyFile) {
  CliRun r = run("/nonexistent/scenario.yaml --json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("cannot open"), std::string::npos);
  r = run(writeTemp("empty.yaml", "") + " --json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(nlohmann::json::parse(r.out)["status"], "invalid_input");
}

TEST(Cli, EveryPublicScenarioGivesValidJson) {
  for (const char* name : {"000_random", "001_empty", "002_link_radii", "003_overlap", "004_base_upper_arm",
                           "005_reach_sliver", "006_limit_sliver", "007_elbow_flip", "009_no_path_ring",
                           "010_no_path_random", "011_center_only", "014_big_grid", "reference_mr401"}) {
    const CliRun r = run(std::string(SCARA_PLANNER_SCENARIO_DIR) + "/" + name + ".yaml --json");
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << name << ": " << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(r.exit_code == 0, j["status"] == "ok") << name;
    if (r.exit_code == 0) {
      EXPECT_GE(j["path_deg"].size(), 2u) << name;
      EXPECT_EQ(j["cell_ids"].size() > 0, true) << name;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Workcells: polygons, boxes and a keep-in fence (test/scenarios/workcell/).

namespace {

namespace wg = workcell_geometry;

std::vector<std::string> workcellFiles() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SCARA_PLANNER_SCENARIO_DIR) + "/workcell"))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

/// The public workcell files copied into the repository (other workcell files may sit beside them).
const char* const kPublicWorkcells[] = {"000_mixed",      "001_keep_in",    "002_mixed",       "003_collide_goal",
                                        "004_mixed",      "005_mixed",      "006_keep_in",     "007_mixed",
                                        "008_collide_goal", "009_mixed",    "010_mixed",       "011_keep_in",
                                        "pick_place_cell"};

std::string baseName(const std::string& path) { return std::filesystem::path(path).stem().string(); }

/// Row-major 1-based cell id of joint angles (degrees) on the file's grid.
long cellIdOf(const wg::Cell& c, double q1, double q2) {
  const long cols = std::lround((c.hi1 - c.lo1) / c.step1), rows = std::lround((c.hi2 - c.lo2) / c.step2);
  const long col = std::min(cols - 1, static_cast<long>(std::floor((q1 - c.lo1) / c.step1)));
  const long row = std::min(rows - 1, static_cast<long>(std::floor((q2 - c.lo2) / c.step2)));
  return row * cols + col + 1;
}

/// Does the closed cell `id` hold (q1, q2)? A configuration on a cell edge lies in every cell
/// that edge bounds; the planner may take any of them.
bool cellHolds(const wg::Cell& c, long id, double q1, double q2) {
  const long cols = std::lround((c.hi1 - c.lo1) / c.step1);
  const double col = static_cast<double>((id - 1) % cols), row = static_cast<double>((id - 1) / cols);
  const double eps = 1e-9;
  return q1 >= c.lo1 + col * c.step1 - eps && q1 <= c.lo1 + (col + 1) * c.step1 + eps &&
         q2 >= c.lo2 + row * c.step2 - eps && q2 <= c.lo2 + (row + 1) * c.step2 + eps;
}

}  // namespace

TEST(CliWorkcell, ThePublicWorkcellFilesAreInTheRepository) {
  const std::vector<std::string> files = workcellFiles();
  std::set<std::string> names;
  for (const std::string& f : files) names.insert(baseName(f));
  for (const char* n : kPublicWorkcells) EXPECT_TRUE(names.count(n)) << n;
}

TEST(CliWorkcell, EveryWorkcellPlansWithWellFormedJsonAndACollisionFreePath) {
  for (const std::string& file : workcellFiles()) {
    SCOPED_TRACE(file);
    const wg::Cell cell = wg::load(file);
    const CliRun r = run(file + " --json");
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    for (const char* key : {"status", "message", "path_deg", "cell_ids", "cost_deg", "blocked_cells", "blocked_cell_ids",
                            "min_clearance_m", "min_clearance_at", "timing_us", "trajectory"})
      EXPECT_TRUE(j.contains(key)) << key;
    const std::string status = j["status"];
    EXPECT_EQ(r.exit_code == 0, status == "ok") << status;
    EXPECT_EQ(j["blocked_cells"].get<std::size_t>(), j["blocked_cell_ids"].size());
    const long cells = std::lround((cell.hi1 - cell.lo1) / cell.step1) * std::lround((cell.hi2 - cell.lo2) / cell.step2);
    EXPECT_EQ(j["grid"]["cells"].get<long>(), cells);

    // Start and goal collisions decided here, independently. A start or goal within a
    // micrometre of touching (110_start_touching_fence) is free but its conservative cell is
    // blocked; the reference test (test/reference) decides that case exactly.
    const double m_start = wg::margin(cell, cell.start_deg.x, cell.start_deg.y);
    const double m_goal = wg::margin(cell, cell.goal_deg.x, cell.goal_deg.y);
    if (std::fabs(m_start) <= 1e-6 || std::fabs(m_goal) <= 1e-6) {
      EXPECT_TRUE(status == "start_cell_blocked" || status == "goal_cell_blocked" || status == "ok") << status;
      continue;
    }
    if (m_start < 0.0) {
      EXPECT_EQ(status, "start_in_collision");
      EXPECT_EQ(r.exit_code, 1);
      continue;
    }
    if (m_goal < 0.0) {
      EXPECT_EQ(status, "goal_in_collision");
      EXPECT_EQ(r.exit_code, 1);
      continue;
    }
    EXPECT_TRUE(status == "ok" || status == "no_path" || status == "start_cell_blocked" || status == "goal_cell_blocked")
        << status << ": " << j["message"];
    if (status != "ok") continue;

    // Path cells: none blocked, each the cell of its waypoint, neighbours 8-connected.
    const std::set<long> blocked(j["blocked_cell_ids"].begin(), j["blocked_cell_ids"].end());
    const auto& ids = j["cell_ids"];
    const auto& path = j["path_deg"];
    ASSERT_EQ(path.size(), ids.size() + 2);
    EXPECT_TRUE(cellHolds(cell, ids.front().get<long>(), cell.start_deg.x, cell.start_deg.y)) << ids.front();
    EXPECT_TRUE(cellHolds(cell, ids.back().get<long>(), cell.goal_deg.x, cell.goal_deg.y)) << ids.back();
    for (std::size_t i = 0; i < ids.size(); ++i) {
      EXPECT_FALSE(blocked.count(ids[i].get<long>())) << "path cell " << ids[i] << " is blocked";
      EXPECT_EQ(cellIdOf(cell, path[i + 1][0].get<double>(), path[i + 1][1].get<double>()), ids[i].get<long>());
    }
    EXPECT_NEAR(path.front()[0].get<double>(), cell.start_deg.x, 1e-9);
    EXPECT_NEAR(path.back()[1].get<double>(), cell.goal_deg.y, 1e-9);

    // Conservative cells: no configuration of a path cell collides (corners, edge middles and
    // centre sampled here).
    const long cols = std::lround((cell.hi1 - cell.lo1) / cell.step1);
    for (const auto& id : ids) {
      const long z = id.get<long>() - 1;
      const double q1 = cell.lo1 + static_cast<double>(z % cols) * cell.step1;
      const double q2 = cell.lo2 + static_cast<double>(z / cols) * cell.step2;
      for (int a = 0; a <= 2; ++a)
        for (int b = 0; b <= 2; ++b)
          EXPECT_GE(wg::margin(cell, q1 + 0.5 * a * cell.step1, q2 + 0.5 * b * cell.step2), -1e-9) << "cell " << id;
    }

    // The grid path, the smoothed path and the trajectory samples: free at every sample (joint
    // segments sampled every 0.05 deg).
    auto checkPolyline = [&](const nlohmann::json& pts, const char* what) {
      for (std::size_t i = 1; i < pts.size(); ++i) {
        const double a1 = pts[i - 1][0], a2 = pts[i - 1][1], b1 = pts[i][0], b2 = pts[i][1];
        const int n = std::max(1, static_cast<int>(std::ceil(std::max(std::fabs(b1 - a1), std::fabs(b2 - a2)) / 0.05)));
        for (int k = 0; k <= n; ++k) {
          const double u = static_cast<double>(k) / n;
          const double m = wg::margin(cell, a1 + u * (b1 - a1), a2 + u * (b2 - a2));
          if (m < -1e-9) {
            ADD_FAILURE() << what << " segment " << i << " collides (margin " << m << ")";
            return;
          }
        }
      }
    };
    checkPolyline(path, "grid path");
    checkPolyline(j["smoothed_path_deg"], "smoothed path");
    for (const auto& q : j["trajectory"]["q_deg"])
      ASSERT_GE(wg::margin(cell, q[0].get<double>(), q[1].get<double>()), -1e-9) << "trajectory sample " << q;

    // The minimum clearance names its obstacle and link, and is that obstacle's distance there.
    const auto& at = j["min_clearance_at"];
    ASSERT_TRUE(at.is_object());
    const std::size_t k = at["obstacle"];
    ASSERT_LT(k, cell.obstacles.size());
    EXPECT_EQ(at["obstacle_kind"], cell.obstacles[k].kind);
    EXPECT_EQ(at["obstacle_key"], k + 1 == cell.obstacles.size() && cell.obstacles[k].kind == "keep_in"
                                      ? std::string("keep_in")
                                      : "obstacles[" + std::to_string(k) + "]");
    const wg::Pose p = wg::pose(cell, at["q_deg"][0], at["q_deg"][1]);
    const bool upper = at["link"] == "upper_arm";
    const double own = upper ? wg::axisClearance(cell.obstacles[k], wg::P{0, 0}, p.elbow) - cell.r1
                             : wg::axisClearance(cell.obstacles[k], p.elbow, p.tip) - cell.r2;
    EXPECT_NEAR(own, j["min_clearance_m"].get<double>(), 1e-7);
    // No sampled trajectory state comes closer than the reported minimum.
    for (const auto& q : j["trajectory"]["q_deg"])
      EXPECT_GE(wg::margin(cell, q[0].get<double>(), q[1].get<double>()) + cell.clearance,
                j["min_clearance_m"].get<double>() - 1e-7);
  }
}

TEST(CliWorkcell, CenterCellsAreTheCellsWhoseCentreCollides) {
  // In centre mode a cell is blocked exactly when its centre configuration collides: checked
  // cell for cell on the coarser workcells (cells within 1e-7 m of touching are skipped).
  int compared_files = 0;
  for (const std::string& file : workcellFiles()) {
    const wg::Cell cell = wg::load(file);
    const long cols = std::lround((cell.hi1 - cell.lo1) / cell.step1), rows = std::lround((cell.hi2 - cell.lo2) / cell.step2);
    if (cols * rows > 20000) continue;
    SCOPED_TRACE(file);
    ++compared_files;
    const CliRun r = run(file + " --json --cell-mode center");
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    const std::set<long> blocked(j["blocked_cell_ids"].begin(), j["blocked_cell_ids"].end());
    long skipped = 0, wrong = 0;
    for (long row = 0; row < rows; ++row)
      for (long col = 0; col < cols; ++col) {
        const double m = wg::margin(cell, cell.lo1 + (static_cast<double>(col) + 0.5) * cell.step1,
                                    cell.lo2 + (static_cast<double>(row) + 0.5) * cell.step2);
        if (std::fabs(m) < 1e-7) {
          ++skipped;
          continue;
        }
        const long id = row * cols + col + 1;
        if ((m < 0.0) != (blocked.count(id) > 0)) {
          if (++wrong <= 5) ADD_FAILURE() << "cell " << id << ": margin " << m << ", planner " << (blocked.count(id) ? "blocked" : "free");
        }
      }
    EXPECT_EQ(wrong, 0);
    EXPECT_LT(skipped, cols * rows / 100 + 1);
  }
  EXPECT_GE(compared_files, 5);
}

TEST(CliWorkcell, TextOutputNamesTheShapesAndTheClosestObstacle) {
  const CliRun r = run(std::string(SCARA_PLANNER_SCENARIO_DIR) + "/workcell/pick_place_cell.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("1 circle, 2 polygons, 2 boxes and a keep_in fence (4 vertices)"), std::string::npos) << r.out;
  const auto line = r.out.substr(r.out.find("clearance     min"));
  EXPECT_TRUE(line.find("(obstacles[") != std::string::npos || line.find("(keep_in, keep_in)") != std::string::npos)
      << line;
}

// Bad shapes: each one is invalid_input (exit code 2) naming the key and the line.
namespace {

const char* kGoodCell = R"(robot:
  link_lengths: [0.35, 0.25]
  joint_limits_deg: [[-120, 120], [-120, 120]]
grid:
  step_deg: 6.0
obstacles:
  - {x: 0.35, y: 0.40, radius: 0.08}
  - polygon: [[0.10, -0.50], [0.30, -0.50], [0.30, -0.40], [0.10, -0.40]]
  - box: {center: [-0.30, -0.30], size: [0.10, 0.20], yaw_deg: 30}
keep_in: [[-0.7, -0.7], [0.7, -0.7], [0.7, 0.7], [-0.7, 0.7]]
start_deg: [-117, -117]
goal_deg: [117, 117]
)";

const char* kGoodPolygon = "[[0.10, -0.50], [0.30, -0.50], [0.30, -0.40], [0.10, -0.40]]";
const char* kGoodFence = "[[-0.7, -0.7], [0.7, -0.7], [0.7, 0.7], [-0.7, 0.7]]";

/// A regular polygon of n vertices about (0.2, -0.45), radius 0.05, in flow style.
std::string regularPolygon(int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    char b[64];
    std::snprintf(b, sizeof b, "%s[%.6f, %.6f]", i ? ", " : "", 0.2 + 0.05 * std::cos(a), -0.45 + 0.05 * std::sin(a));
    s += b;
  }
  return s + "]";
}

struct ShapeCase {
  std::string name, from, to, key;  ///< key as quoted in the message
  int line;
};

std::vector<ShapeCase> shapeCases() {
  const std::string p = "polygon: ", poly = kGoodPolygon;
  return {
      {"too_few", kGoodPolygon, "[[0.10, -0.50], [0.30, -0.50]]", "obstacles[1].polygon", 8},
      {"zero_area", kGoodPolygon, "[[0.10, -0.50], [0.20, -0.50], [0.30, -0.50]]", "obstacles[1].polygon", 8},
      {"sliver", kGoodPolygon, "[[0.10, -0.50], [0.30, -0.50], [0.20, -0.4999999999999]]", "obstacles[1].polygon", 8},
      {"crossing", kGoodPolygon, "[[0.10, -0.50], [0.30, -0.40], [0.30, -0.50], [0.10, -0.40]]", "obstacles[1].polygon[2]", 8},
      {"repeated", kGoodPolygon, "[[0.10, -0.50], [0.10, -0.50], [0.30, -0.40], [0.10, -0.40]]", "obstacles[1].polygon[1]", 8},
      {"closed_ring", kGoodPolygon, "[[0.10, -0.50], [0.30, -0.50], [0.30, -0.40], [0.10, -0.50]]", "obstacles[1].polygon[0]", 8},
      {"nan_vertex", kGoodPolygon, "[[.nan, -0.50], [0.30, -0.50], [0.30, -0.40], [0.10, -0.40]]", "obstacles[1].polygon[0][0]", 8},
      {"inf_vertex", kGoodPolygon, "[[0.10, -0.50], [0.30, -.inf], [0.30, -0.40], [0.10, -0.40]]", "obstacles[1].polygon[1][1]", 8},
      {"absurd_vertex", kGoodPolygon, "[[0.10, -0.50], [0.30, -0.50], [3.0e7, -0.40], [0.10, -0.40]]", "obstacles[1].polygon[2][0]", 8},
      {"short_vertex", kGoodPolygon, "[[0.10], [0.30, -0.50], [0.30, -0.40], [0.10, -0.40]]", "obstacles[1].polygon[0]", 8},
      {"text_vertex", kGoodPolygon, "[[0.10, abc], [0.30, -0.50], [0.30, -0.40], [0.10, -0.40]]", "obstacles[1].polygon[0][1]", 8},
      {"not_a_list", p + poly, "polygon: 3", "obstacles[1].polygon", 8},
      {"too_many", kGoodPolygon, regularPolygon(65), "obstacles[1].polygon[64]", 8},
      {"unknown_key", p + poly, "{polygon: " + poly + ", colour: red}", "obstacles[1].colour", 8},
      {"mixed_forms", "{x: 0.35, y: 0.40, radius: 0.08}", "{x: 0.35, y: 0.40, radius: 0.08, polygon: " + poly + "}",
       "obstacles[0]", 7},
      {"none_of_three", "{x: 0.35, y: 0.40, radius: 0.08}", "{}", "obstacles[0]", 7},
      {"a_list_entry", "{x: 0.35, y: 0.40, radius: 0.08}", "[0.35, 0.40, 0.08]", "obstacles[0]", 7},
      {"circle_without_radius", "{x: 0.35, y: 0.40, radius: 0.08}", "{x: 0.35, y: 0.40}", "obstacles[0].radius", 7},
      {"box_zero_width", "size: [0.10, 0.20]", "size: [0.0, 0.20]", "obstacles[2].box.size[0]", 9},
      {"box_negative_height", "size: [0.10, 0.20]", "size: [0.10, -0.20]", "obstacles[2].box.size[1]", 9},
      {"box_absurd_size", "size: [0.10, 0.20]", "size: [0.10, 2.0e6]", "obstacles[2].box.size[1]", 9},
      {"box_no_center", "center: [-0.30, -0.30], ", "", "obstacles[2].box.center", 9},
      {"box_nan_center", "center: [-0.30, -0.30]", "center: [.nan, -0.30]", "obstacles[2].box.center[0]", 9},
      {"box_inf_yaw", "yaw_deg: 30", "yaw_deg: .inf", "obstacles[2].box.yaw_deg", 9},
      {"box_absurd_yaw", "yaw_deg: 30", "yaw_deg: 1.0e9", "obstacles[2].box.yaw_deg", 9},
      {"box_unknown_key", "yaw_deg: 30", "yaw: 30", "obstacles[2].box.yaw", 9},
      {"box_not_a_map", "box: {center: [-0.30, -0.30], size: [0.10, 0.20], yaw_deg: 30}", "box: [0.1, 0.2]",
       "obstacles[2].box", 9},
      {"fence_crossing", kGoodFence, "[[-0.7, -0.7], [0.7, 0.7], [0.7, -0.7], [-0.7, 0.7]]", "keep_in[2]", 10},
      {"fence_too_few", kGoodFence, "[[-0.7, -0.7], [0.7, -0.7]]", "keep_in", 10},
      {"fence_zero_area", kGoodFence, "[[-0.7, -0.7], [0.0, 0.0], [0.7, 0.7]]", "keep_in", 10},
      {"fence_not_a_list", "keep_in: " + std::string(kGoodFence), "keep_in: {x: 1}", "keep_in", 10},
      {"fence_repeated", kGoodFence, "[[-0.7, -0.7], [0.7, -0.7], [0.7, -0.7], [-0.7, 0.7]]", "keep_in[2]", 10},
  };
}

}  // namespace

TEST(CliWorkcell, TheGoodCellIsAccepted) {
  const CliRun r = run(writeTemp("good_cell.yaml", kGoodCell) + " --json");
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.out;
  EXPECT_NE(nlohmann::json::parse(r.out)["status"], "invalid_input");
}

TEST(CliWorkcell, EveryBadShapeIsAnInputErrorNamingTheKeyAndTheLine) {
  for (const ShapeCase& c : shapeCases()) {
    SCOPED_TRACE(c.name);
    const std::string text = replaced(kGoodCell, c.from, c.to);
    const CliRun r = run(writeTemp("bad_shape_" + c.name + ".yaml", text) + " --json");
    EXPECT_EQ(r.exit_code, 2) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["status"], "invalid_input");
    const std::string msg = j["message"];
    EXPECT_NE(msg.find("'" + c.key + "'"), std::string::npos) << msg;
    EXPECT_NE(msg.find(".yaml:" + std::to_string(c.line) + ":"), std::string::npos) << msg;
    // Without --json: the same exit code, the message on stderr.
    const CliRun t = run(writeTemp("bad_shape_" + c.name + "_text.yaml", text));
    EXPECT_EQ(t.exit_code, 2);
    EXPECT_NE(t.out.find("'" + c.key + "'"), std::string::npos) << t.out;
  }
}

TEST(CliWorkcell, AVertexErrorInABlockListNamesTheVertexLine) {
  // Block style: one vertex per line, so the line points at the vertex itself.
  const std::string block =
      "polygon:\n      - [0.10, -0.50]\n      - [0.30, -0.50]\n      - [0.30, -0.50]\n      - [0.10, -0.40]";
  const std::string text = replaced(kGoodCell, "polygon: " + std::string(kGoodPolygon), block);
  const CliRun r = run(writeTemp("block_polygon.yaml", text) + " --json");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  const std::string msg = nlohmann::json::parse(r.out)["message"];
  EXPECT_NE(msg.find(".yaml:11: 'obstacles[1].polygon[2]'"), std::string::npos) << msg;
}

TEST(CliWorkcell, SixtyFourVerticesAreAccepted) {
  const CliRun r = run(writeTemp("sixty_four.yaml", replaced(kGoodCell, kGoodPolygon, regularPolygon(64))) + " --json");
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.out;
  EXPECT_NE(nlohmann::json::parse(r.out)["status"], "invalid_input");
}
