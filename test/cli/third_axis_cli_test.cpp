// The third axis through scara_plan: the JSON fields of a run with a Z stroke, the tool-height
// rule and the links checked along the samples with the independent geometry of
// cli/workcell_geometry.hpp (heights read from the file here, not through src/scenario.cpp),
// velocity, acceleration and jerk bounds by finite differences of the samples, the side view,
// bad third-axis keys, and planar runs left as they were.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_run.hpp"
#include "cli/workcell_geometry.hpp"

namespace {

using cli_run::CliRun;
using cli_run::replaced;
using cli_run::run;
using cli_run::writeTemp;
using nlohmann::json;
namespace wg = workcell_geometry;

constexpr double kPi = 3.14159265358979323846;

std::string scenarioPath(const std::string& name) {
  return std::string(SCARA_PLANNER_SCENARIO_DIR) + "/third_axis/" + name + ".yaml";
}

const char* const kThirdAxisScenarios[] = {"over_the_feeder", "standard_cycle", "column_and_trays"};

/// The third-axis keys of a file, read here with yaml-cpp (defaults as doc/scenario_format.md).
struct ZModel {
  double arm_bottom_z = 0.0, z_min = 0.0, z_max = 0.0, tool_radius = 0.0;
  std::vector<double> heights;  ///< per obstacle, +inf when not given
  double v1 = 360, v2 = 540, a1 = 1440, a2 = 2160, j1 = 28800, j2 = 43200;  ///< deg based
  double zv = 1.0, za = 10.0, zj = 200.0;
};

ZModel loadZ(const std::string& path) {
  const YAML::Node root = YAML::LoadFile(path);
  ZModel m;
  const YAML::Node robot = root["robot"];
  m.arm_bottom_z = robot["arm_bottom_z"].as<double>();
  m.z_min = robot["z_stroke"][0].as<double>();
  m.z_max = robot["z_stroke"][1].as<double>();
  if (robot["tool_radius"]) m.tool_radius = robot["tool_radius"].as<double>();
  for (const YAML::Node& o : root["obstacles"])
    m.heights.push_back(o["height"] ? o["height"].as<double>() : std::numeric_limits<double>::infinity());
  if (const YAML::Node l = root["limits"]) {
    m.v1 = l["max_velocity_deg_s"][0].as<double>();
    m.v2 = l["max_velocity_deg_s"][1].as<double>();
    m.a1 = l["max_acceleration_deg_s2"][0].as<double>();
    m.a2 = l["max_acceleration_deg_s2"][1].as<double>();
    if (l["max_jerk_deg_s3"]) {
      m.j1 = l["max_jerk_deg_s3"][0].as<double>();
      m.j2 = l["max_jerk_deg_s3"][1].as<double>();
    }
    if (l["z_max_velocity_m_s"]) m.zv = l["z_max_velocity_m_s"].as<double>();
    if (l["z_max_acceleration_m_s2"]) m.za = l["z_max_acceleration_m_s2"].as<double>();
    if (l["z_max_jerk_m_s3"]) m.zj = l["z_max_jerk_m_s3"].as<double>();
  }
  return m;
}

json planJson(const std::string& path) {
  const CliRun r = run(path + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.out.substr(0, 2000);
  return json::parse(r.out);
}

std::vector<double> column(const json& traj, const char* key) { return traj.at(key).get<std::vector<double>>(); }
std::vector<double> column(const json& traj, const char* key, int joint) {
  std::vector<double> out;
  for (const json& p : traj.at(key)) out.push_back(p[joint].get<double>());
  return out;
}

/// Largest |k-th finite difference| / dt^k over consecutive samples a fixed period apart (the
/// last sample, at the exact end, is left out: its spacing is shorter).
double maxDifference(const std::vector<double>& x, double dt, int order) {
  std::vector<double> d(x.begin(), x.end() - 1);
  for (int k = 0; k < order; ++k) {
    for (std::size_t i = 0; i + 1 < d.size(); ++i) d[i] = (d[i + 1] - d[i]) / dt;
    d.pop_back();
  }
  double m = 0.0;
  for (double v : d) m = std::max(m, std::fabs(v));
  return m;
}

}  // namespace

TEST(CliThirdAxis, TheScenariosAreInTheRepositoryAndPlan) {
  for (const char* name : kThirdAxisScenarios) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(std::filesystem::exists(scenarioPath(name)));
    const json j = planJson(scenarioPath(name));
    EXPECT_EQ(j["status"], "ok");
  }
}

TEST(CliThirdAxis, JsonHasTheZFieldsTheProfileTheLevelsAndTheBounds) {
  for (const char* name : kThirdAxisScenarios) {
    SCOPED_TRACE(name);
    const json j = planJson(scenarioPath(name));
    const json& tr = j["trajectory"];
    const std::size_t n = tr["t_s"].size();
    ASSERT_GE(n, 3u);
    for (const char* key : {"t_s", "q_deg", "qd_deg_s", "qdd_deg_s2", "qddd_deg_s3", "z_m", "zd_m_s", "zdd_m_s2",
                            "zddd_m_s3"})
      EXPECT_EQ(tr.at(key).size(), n) << key;
    const double duration = j["duration_s"].get<double>();
    EXPECT_EQ(tr["t_s"].back().get<double>(), duration);  // the last sample at the exact end
    const double period = j["sample_period_s"].get<double>();
    for (std::size_t i = 0; i + 1 < n; ++i) EXPECT_NEAR(tr["t_s"][i].get<double>(), static_cast<double>(i) * period, 1e-9);
    EXPECT_EQ(j["timing_law"], "jerk_limited");
    const json& zp = j["z_profile"];
    for (const char* key : {"peak_m", "rise_start_s", "rise_end_s", "descend_start_s", "descend_end_s", "xy_start_s",
                            "xy_end_s", "intervals", "levels", "chosen_level_m"})
      EXPECT_TRUE(zp.contains(key)) << key;
    // The peak is the highest sample, reached between the rise's end and the descent's start.
    const std::vector<double> z = column(tr, "z_m");
    EXPECT_NEAR(*std::max_element(z.begin(), z.end()), zp["peak_m"].get<double>(), 1e-9);
    EXPECT_LE(zp["rise_end_s"].get<double>(), zp["descend_start_s"].get<double>() + 1e-12);
    EXPECT_GE(zp["levels"].size(), 1u);
    bool chosen_ok = false;
    for (const json& l : zp["levels"]) {
      for (const char* key : {"level_m", "status", "duration_s"}) EXPECT_TRUE(l.contains(key)) << key;
      if (l["status"] == "ok") {
        EXPECT_GE(l["duration_s"].get<double>(), duration - 1e-12);
      }
      chosen_ok = chosen_ok || (l["level_m"] == zp["chosen_level_m"] && l["duration_s"].get<double>() == duration);
    }
    EXPECT_TRUE(chosen_ok);
    for (const json& iv : zp["intervals"])
      for (const char* key : {"t_begin_s", "t_end_s", "height_m", "obstacle", "obstacle_key"})
        EXPECT_TRUE(iv.contains(key)) << key;
    // Lower bounds: no motion beats a rest-to-rest move of one axis; the issue's target is 1.15x of
    // the larger of the two bounds on the reference case (planar check below), here only sanity.
    const json& b = j["bounds"];
    for (double t : b["rest_to_rest_s"]["joints"].get<std::vector<double>>()) EXPECT_LE(t, duration + 1e-9);
    EXPECT_LE(b["rest_to_rest_s"]["z"].get<double>(), duration + 1e-9);
    EXPECT_GT(b["accel_limited_s"].get<double>(), 0.0);
    EXPECT_TRUE(j["limits"].contains("max_jerk_deg_s3"));
    EXPECT_TRUE(j["limits"].contains("z_max_jerk_m_s3"));
  }
}

TEST(CliThirdAxis, TheToolIsNeverBelowAnObstacleItIsOverAndTheLinksStayClear) {
  for (const char* name : kThirdAxisScenarios) {
    SCOPED_TRACE(name);
    const std::string path = scenarioPath(name);
    const wg::Cell cell = wg::load(path);
    const ZModel zm = loadZ(path);
    const json j = planJson(path);
    const json& tr = j["trajectory"];
    const std::vector<double> t = column(tr, "t_s"), z = column(tr, "z_m");
    const std::vector<double> q1 = column(tr, "q_deg", 0), q2 = column(tr, "q_deg", 1);
    // The planner's own intervals: z at least the height throughout.
    for (const json& iv : j["z_profile"]["intervals"]) {
      const double a = iv["t_begin_s"], b = iv["t_end_s"], h = iv["height_m"];
      EXPECT_DOUBLE_EQ(h, zm.heights[iv["obstacle"].get<std::size_t>()]);
      for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] >= a && t[i] <= b) {
          EXPECT_GE(z[i], h) << "t = " << t[i];
        }
    }
    // Independently: wherever the tool's disc meets an obstacle, z is at least its height; the
    // links keep off every obstacle taller than their underside; z stays within the stroke.
    std::size_t over = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      EXPECT_GE(z[i], zm.z_min - 1e-12);
      EXPECT_LE(z[i], zm.z_max + 1e-12);
      const wg::Pose p = wg::pose(cell, q1[i], q2[i]);
      for (std::size_t k = 0; k < cell.obstacles.size(); ++k) {
        const double h = zm.heights[k];
        if (wg::axisClearance(cell.obstacles[k], p.tip, p.tip) < zm.tool_radius - 1e-9) {
          EXPECT_GE(z[i], h) << "t = " << t[i] << ", obstacle " << k;
          ++over;
        }
        if (h > zm.arm_bottom_z) {
          EXPECT_GE(wg::obstacleMargin(cell, k, q1[i], q2[i]), -1e-9) << "t = " << t[i];
        }
      }
    }
    if (std::string(name) != "over_the_feeder") {
      EXPECT_GT(over, 0u) << "the route passes over an obstacle";
    }
  }
}

TEST(CliThirdAxis, FiniteDifferencesStayWithinEveryLimit) {
  for (const char* name : kThirdAxisScenarios) {
    SCOPED_TRACE(name);
    const std::string path = scenarioPath(name);
    const ZModel zm = loadZ(path);
    const json j = planJson(path);
    const json& tr = j["trajectory"];
    const double dt = j["sample_period_s"];
    const double v[2] = {zm.v1, zm.v2}, a[2] = {zm.a1, zm.a2}, jk[2] = {zm.j1, zm.j2};
    for (int i = 0; i < 2; ++i) {
      const std::vector<double> q = column(tr, "q_deg", i);
      // A difference quotient is a mean of the derivative over the stencil: within the bound.
      EXPECT_LE(maxDifference(q, dt, 1), v[i] * (1 + 1e-9) + 1e-6) << "joint " << i;
      EXPECT_LE(maxDifference(q, dt, 2), a[i] * (1 + 1e-6) + 1e-3) << "joint " << i;
      EXPECT_LE(maxDifference(q, dt, 3), jk[i] * (1 + 1e-4) + 1.0) << "joint " << i;
      // The reported derivatives too.
      for (const char* key : {"qd_deg_s", "qdd_deg_s2", "qddd_deg_s3"}) {
        const double bound = key[2] == '_' ? v[i] : (key[3] == '_' ? a[i] : jk[i]);
        for (double x : column(tr, key, i)) EXPECT_LE(std::fabs(x), bound * (1 + 1e-9)) << key;
      }
    }
    const std::vector<double> z = column(tr, "z_m");
    EXPECT_LE(maxDifference(z, dt, 1), zm.zv * (1 + 1e-9) + 1e-9);
    EXPECT_LE(maxDifference(z, dt, 2), zm.za * (1 + 1e-6) + 1e-6);
    EXPECT_LE(maxDifference(z, dt, 3), zm.zj * (1 + 1e-4) + 1e-3);
    for (double x : column(tr, "zd_m_s")) EXPECT_LE(std::fabs(x), zm.zv * (1 + 1e-9));
    for (double x : column(tr, "zdd_m_s2")) EXPECT_LE(std::fabs(x), zm.za * (1 + 1e-9));
    for (double x : column(tr, "zddd_m_s3")) EXPECT_LE(std::fabs(x), zm.zj * (1 + 1e-9));
    // At rest at both ends.
    EXPECT_EQ(tr["qd_deg_s"].back()[0].get<double>(), 0.0);
    EXPECT_NEAR(tr["zd_m_s"].back().get<double>(), 0.0, 1e-12);
  }
}

TEST(CliThirdAxis, TheStandardCycleBeatsRestToRestJumpByFifteenPercent) {
  const json j = planJson(scenarioPath("standard_cycle"));
  const json& zp = j["z_profile"];
  EXPECT_NEAR(zp["peak_m"].get<double>(), 0.025, 1e-12);
  ASSERT_EQ(zp["intervals"].size(), 1u);
  EXPECT_EQ(zp["intervals"][0]["obstacle_key"], "obstacles[0]");
  // The tip goes 305 mm across: independent forward kinematics of the ends.
  const auto tip = [](const json& q) {
    const double a = q[0].get<double>() * kPi / 180, b = (q[0].get<double>() + q[1].get<double>()) * kPi / 180;
    return std::make_pair(0.35 * std::cos(a) + 0.25 * std::cos(b), 0.35 * std::sin(a) + 0.25 * std::sin(b));
  };
  const auto s = tip(j["trajectory"]["q_deg"].front()), g = tip(j["trajectory"]["q_deg"].back());
  EXPECT_NEAR(std::hypot(g.first - s.first, g.second - s.second), 0.305, 1e-6);
  // Jump with no arch: Z up 25 mm, XY, Z down, each rest to rest. A 25 mm jerk-limited S-curve
  // (1 m/s, 10 m/s^2, 200 m/s^3 never reached: 2 * (0.025 / (2 * 200))^(1/3) per half, two
  // jerk phases each): T = 4 * (0.025 / (2 * 200))^(1/3).
  const double z_move = 4.0 * std::cbrt(0.025 / (2.0 * 200.0));
  const double xy = j["bounds"]["rest_to_rest_s"]["joints"][0].get<double>();  // q2 does not move
  const double jump = 2.0 * z_move + xy;
  const double d = j["duration_s"].get<double>();
  EXPECT_LE(d, 0.85 * jump) << "planned " << d << " s, Jump " << jump << " s";
}

TEST(CliThirdAxis, TheColumnBlocksTheStraightLineAndTheRoutePassesOverATray) {
  const std::string path = scenarioPath("column_and_trays");
  const wg::Cell cell = wg::load(path);
  // Mid-way on the straight joint-space line the arm is in the column (taller than the links'
  // underside, so no Z height passes it).
  const double m1 = 0.5 * (cell.start_deg.x + cell.goal_deg.x), m2 = 0.5 * (cell.start_deg.y + cell.goal_deg.y);
  EXPECT_LT(wg::obstacleMargin(cell, 0, m1, m2), 0.0);
  const json j = planJson(path);
  bool over_tray = false;
  for (const json& iv : j["z_profile"]["intervals"]) over_tray = over_tray || iv["obstacle"].get<int>() > 0;
  EXPECT_TRUE(over_tray);
  const double peak = j["z_profile"]["peak_m"];
  EXPECT_LE(peak, 0.05 + 1e-12);  // no higher than a tray needs
  EXPECT_GE(peak, 0.03 - 1e-12);
}

TEST(CliThirdAxis, SideViewIsWrittenAndLinkedForAZAxisOnly) {
  namespace fs = std::filesystem;
  const std::string dir = ::testing::TempDir() + "/cli_side";
  fs::remove_all(dir);
  const CliRun r = run(scenarioPath("standard_cycle") + " --plot " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  ASSERT_TRUE(fs::exists(dir + "/side.svg"));
  std::stringstream svg, html;
  svg << std::ifstream(dir + "/side.svg").rdbuf();
  html << std::ifstream(dir + "/index.html").rdbuf();
  EXPECT_NE(svg.str().find("data-bands=\"1\""), std::string::npos);
  EXPECT_NE(svg.str().find("class=\"band\""), std::string::npos);
  EXPECT_NE(svg.str().find("class=\"arm-bottom\""), std::string::npos);
  EXPECT_NE(svg.str().find("id=\"tool-z\""), std::string::npos);
  EXPECT_NE(html.str().find("side.svg"), std::string::npos);
  const std::string planar = ::testing::TempDir() + "/cli_side_planar";
  fs::remove_all(planar);
  ASSERT_EQ(run("--plot " + planar).exit_code, 0);
  EXPECT_FALSE(fs::exists(planar + "/side.svg"));
  std::stringstream planar_html;
  planar_html << std::ifstream(planar + "/index.html").rdbuf();
  EXPECT_EQ(planar_html.str().find("side.svg"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Bad third-axis input: exit 2, invalid_input, the key and its line named.

namespace {

const char* kZGood = R"(robot:
  link_lengths: [0.35, 0.25]
  joint_limits_deg: [[-120, 120], [-120, 120]]
  arm_bottom_z: 0.25
  z_stroke: [0.0, 0.2]
  tool_radius: 0.01
grid: {step_deg: 6.0}
obstacles:
  - {x: 0.35, y: 0.40, radius: 0.08, height: 0.05}
  - {x: 0.20, y: -0.42, radius: 0.06}
start_deg: [-117, -117]
start_z: 0.01
goal_deg: [117, 117]
goal_z: 0.01
limits:
  max_velocity_deg_s: [360, 540]
  max_acceleration_deg_s2: [1440, 2160]
  z_max_velocity_m_s: 1.0
)";

using ZBadCase = cli_run::BadCase;

class CliThirdAxisBadInput : public ::testing::TestWithParam<ZBadCase> {};

}  // namespace

TEST(CliThirdAxis, TheGoodFilePlans) {
  const CliRun r = run(writeTemp("z_good.yaml", kZGood) + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.out.substr(0, 500);
  EXPECT_EQ(json::parse(r.out)["status"], "ok");
}

TEST_P(CliThirdAxisBadInput, ExitsTwoAndNamesKeyAndLine) {
  const ZBadCase& c = GetParam();
  const std::string text = replaced(kZGood, c.from, c.to);
  const CliRun r = run(writeTemp(std::string("z_") + c.name + ".yaml", text) + " --json");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["status"], "invalid_input");
  const std::string msg = j["message"];
  EXPECT_NE(msg.find(std::string("'") + c.expect_key + "'"), std::string::npos) << msg;
  EXPECT_NE(msg.find(":" + std::to_string(c.expect_line) + ":"), std::string::npos) << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliThirdAxisBadInput,
    ::testing::Values(
        ZBadCase{"stroke_above_arm", "z_stroke: [0.0, 0.2]", "z_stroke: [0.0, 0.3]", "robot.z_stroke", 5},
        ZBadCase{"stroke_inverted", "z_stroke: [0.0, 0.2]", "z_stroke: [0.2, 0.1]", "robot.z_stroke", 5},
        ZBadCase{"stroke_negative", "z_stroke: [0.0, 0.2]", "z_stroke: [-0.1, 0.2]", "robot.z_stroke", 5},
        ZBadCase{"arm_bottom_negative", "arm_bottom_z: 0.25", "arm_bottom_z: -0.25", "robot.arm_bottom_z", 4},
        ZBadCase{"arm_bottom_missing", "  arm_bottom_z: 0.25\n", "", "robot.arm_bottom_z", 2},
        ZBadCase{"start_z_outside", "start_z: 0.01", "start_z: 0.25", "start_z", 12},
        ZBadCase{"goal_z_below", "goal_z: 0.01", "goal_z: -0.01", "goal_z", 14},
        ZBadCase{"tool_radius_negative", "tool_radius: 0.01", "tool_radius: -0.01", "robot.tool_radius", 6},
        ZBadCase{"height_negative", "height: 0.05", "height: -0.05", "obstacles[0].height", 9},
        ZBadCase{"height_nan", "height: 0.05", "height: .nan", "obstacles[0].height", 9},
        ZBadCase{"height_text", "height: 0.05", "height: tall", "obstacles[0].height", 9},
        ZBadCase{"start_z_missing", "start_z: 0.01\n", "", "start_z", 1},
        ZBadCase{"goal_z_missing", "goal_z: 0.01\n", "", "goal_z", 1},
        ZBadCase{"z_velocity_zero", "z_max_velocity_m_s: 1.0", "z_max_velocity_m_s: 0", "limits.z_max_velocity_m_s", 18},
        ZBadCase{"z_jerk_negative", "z_max_velocity_m_s: 1.0", "z_max_jerk_m_s3: -200", "limits.z_max_jerk_m_s3", 18},
        ZBadCase{"z_acceleration_inf", "z_max_velocity_m_s: 1.0", "z_max_acceleration_m_s2: .inf",
                 "limits.z_max_acceleration_m_s2", 18},
        ZBadCase{"jerk_zero", "z_max_velocity_m_s: 1.0", "max_jerk_deg_s3: [0, 43200]", "limits.max_jerk_deg_s3[0]", 18},
        ZBadCase{"unknown_z_key", "tool_radius: 0.01", "tool_radius: 0.01\n  tool_length: 0.1", "robot.tool_length", 7}),
    [](const ::testing::TestParamInfo<ZBadCase>& param_info) { return std::string(param_info.param.name); });

namespace {

const char* const kPlanar = cli_run::kReferenceScenario;

}  // namespace

TEST(CliThirdAxis, ZKeysWithoutAStrokeAreErrorsNamingTheKey) {
  struct Case {
    std::string text, key;
  };
  const std::vector<Case> cases = {
      {replaced(kPlanar, "goal_deg: [117, 117]", "goal_deg: [117, 117]\nstart_z: 0.01"), "start_z"},
      {replaced(kPlanar, "goal_deg: [117, 117]", "goal_deg: [117, 117]\ngoal_z: 0.01"), "goal_z"},
      {replaced(kPlanar, "radius: 0.08}", "radius: 0.08, height: 0.1}"), "obstacles[0].height"},
      {replaced(kPlanar, "joint_limits_deg: [[-120, 120], [-120, 120]]",
                "joint_limits_deg: [[-120, 120], [-120, 120]]\n  tool_radius: 0.01"),
       "robot.tool_radius"},
      {replaced(kPlanar, "joint_limits_deg: [[-120, 120], [-120, 120]]",
                "joint_limits_deg: [[-120, 120], [-120, 120]]\n  arm_bottom_z: 0.25"),
       "robot.arm_bottom_z"},
      {std::string(kPlanar) + "limits:\n  max_velocity_deg_s: [360, 540]\n  max_acceleration_deg_s2: [1440, 2160]\n"
                              "  z_max_jerk_m_s3: 200\n",
       "limits.z_max_jerk_m_s3"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const CliRun r = run(writeTemp("z_nostroke" + std::to_string(i) + ".yaml", cases[i].text) + " --json");
    EXPECT_EQ(r.exit_code, 2) << r.out;
    const std::string msg = json::parse(r.out)["message"];
    EXPECT_NE(msg.find("'" + cases[i].key + "'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("robot.z_stroke"), std::string::npos) << msg;
  }
}

TEST(CliThirdAxis, PlanarRunsAreUnchanged) {
  // The reference case's figure (doc/trajectory.md) and no third-axis field.
  const json a = json::parse(run("--json").out);
  const json b = json::parse(run(writeTemp("z_planar.yaml", kPlanar) + " --json").out);
  for (const json* j : {&a, &b}) {
    EXPECT_EQ((*j)["status"], "ok");
    EXPECT_NEAR((*j)["duration_s"].get<double>(), 1.5446307914355517, 1e-12);
    for (const char* key : {"z_profile", "bounds", "timing_law", "third_axis"}) EXPECT_FALSE(j->contains(key)) << key;
    EXPECT_FALSE((*j)["trajectory"].contains("z_m"));
    EXPECT_FALSE((*j)["trajectory"].contains("qddd_deg_s3"));
    EXPECT_FALSE((*j)["limits"].contains("max_jerk_deg_s3"));
  }
}

TEST(CliThirdAxis, JerkLimitsWithoutAStrokePlanAPlanarJerkLimitedMotion) {
  const std::string text = std::string(kPlanar) +
                           "limits:\n  max_velocity_deg_s: [360, 540]\n  max_acceleration_deg_s2: [1440, 2160]\n"
                           "  max_jerk_deg_s3: [28800, 43200]\n";
  const CliRun r = run(writeTemp("z_jerk_planar.yaml", text) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.out.substr(0, 500);
  const json j = json::parse(r.out);
  EXPECT_EQ(j["timing_law"], "jerk_limited");
  EXPECT_TRUE(j["trajectory"].contains("qddd_deg_s3"));
  EXPECT_FALSE(j["trajectory"].contains("z_m"));
  EXPECT_FALSE(j.contains("z_profile"));
  const double d = j["duration_s"], lower = j["bounds"]["lower_bound_s"];
  EXPECT_GE(d, lower - 1e-9);
  // The reference case's route, jerk-limited: within the issue's 1.15x of the larger bound.
  EXPECT_LE(d, 1.15 * lower) << "duration " << d << " s, bound " << lower << " s";
  const json& tr = j["trajectory"];
  const double dt = j["sample_period_s"];
  EXPECT_LE(maxDifference(column(tr, "q_deg", 0), dt, 3), 28800 * (1 + 1e-4) + 1.0);
  EXPECT_LE(maxDifference(column(tr, "q_deg", 1), dt, 2), 2160 * (1 + 1e-6) + 1e-3);
}
