// rostest client of the planner node (real master, real node): the plan service on the
// reference case and on random requests, checked by an independent exact collision and limit
// check; markers, C-space and the latched trajectory; every error code; bad obstacle messages
// that must leave the state intact; frames; concurrent calls.
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <trajectory_msgs/JointTrajectory.h>
#include <visualization_msgs/MarkerArray.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <random>
#include <thread>

#include "test_helpers.hpp"

using independent_check::Disc;
using scara_planner::Plan;
using scara_planner::PlanResponse;
using test_helpers::jointRequest;
using test_helpers::kDeg;

namespace {

const std::vector<Disc> kReference{{0.35, 0.40, 0.08}, {0.20, -0.42, 0.06}};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class PlannerNode : public ::testing::Test {
 protected:
  void SetUp() override {
    obstacles_pub_ = nh_.advertise<scara_planner::CircleObstacles>("obstacles", 10);
    // Persistent: one connection for the hundreds of calls below (a plain client looks the
    // service up at the master and connects anew on every call).
    plan_ = nh_.serviceClient<Plan>("plan", true);
    ASSERT_TRUE(plan_.waitForExistence(ros::Duration(30.0)));
    ASSERT_TRUE(test_helpers::waitForSubscribers(obstacles_pub_));
    arm_ = test_helpers::armFromParameters("/scara_planner");
  }
  bool setObstacles(const std::vector<Disc>& discs, const std::string& frame = "") {
    return test_helpers::publishAndWait(obstacles_pub_, plan_, test_helpers::obstaclesMessage(discs, frame));
  }
  Plan call(Plan srv) {
    if (!plan_.call(srv)) {
      // A dropped connection is made again once; a second failure is the node's.
      std::printf("plan call failed (connection %s): reconnecting once\n", plan_.isValid() ? "open" : "dropped");
      plan_ = nh_.serviceClient<Plan>("plan", true);
      EXPECT_TRUE(plan_.waitForExistence(ros::Duration(5.0)));
      EXPECT_TRUE(plan_.call(srv));
    }
    return srv;
  }
  /// The trajectory of a successful response: well formed, within limits, collision-free,
  /// from start to goal.
  void expectValid(const Plan& srv, const std::vector<Disc>& discs, const std::vector<double>& start,
                   const std::vector<double>& goal) {
    ASSERT_TRUE(srv.response.success) << srv.response.message;
    EXPECT_EQ(srv.response.error_code, PlanResponse::OK);
    const auto& traj = srv.response.trajectory;
    EXPECT_EQ(independent_check::checkTrajectory(traj, arm_, discs), "");
    EXPECT_EQ(traj.joint_names, (std::vector<std::string>{"joint1", "joint2"}));
    ASSERT_FALSE(traj.points.empty());
    for (int k = 0; k < 2; ++k) {
      if (!start.empty()) EXPECT_NEAR(traj.points.front().positions[k], start[k], 1e-12);
      if (!goal.empty()) EXPECT_NEAR(traj.points.back().positions[k], goal[k], 1e-12);
    }
    EXPECT_FALSE(srv.response.cell_ids.empty());
    EXPECT_GE(srv.response.planning_time, 0.0);
  }

  ros::NodeHandle nh_;
  ros::Publisher obstacles_pub_;
  ros::ServiceClient plan_;
  independent_check::Arm arm_;
};

// Runs first (gtest keeps the file order): nothing has published joint_states yet.
TEST_F(PlannerNode, EmptyStartWithoutJointStatesIsNoCurrentState) {
  const Plan srv = call(jointRequest({}, {0.1, 0.1}));
  EXPECT_FALSE(srv.response.success);
  EXPECT_EQ(srv.response.error_code, PlanResponse::NO_CURRENT_STATE) << srv.response.message;
}

TEST_F(PlannerNode, ReferenceCaseFromCell1ToCell1600) {
  ASSERT_TRUE(setObstacles(kReference));
  const std::vector<double> start{-117 * kDeg, -117 * kDeg}, goal{117 * kDeg, 117 * kDeg};
  const Plan srv = call(jointRequest(start, goal));
  expectValid(srv, kReference, start, goal);
  EXPECT_EQ(srv.response.cell_ids.front(), 1u);
  EXPECT_EQ(srv.response.cell_ids.back(), 1600u);
  EXPECT_EQ(srv.response.message.rfind("ok", 0), 0u);
  // Faster than the old law (stop at every corner of the grid path): its lower bound from the
  // limits along the returned cells (the grid path: exact start, cell centres, exact goal).
  std::vector<double> step{6.0, 6.0};  // deg
  ros::NodeHandle("/scara_planner").getParam("grid_step_deg", step);
  step = {step[0] * kDeg, step[1] * kDeg};
  const int cols = static_cast<int>(std::lround((arm_.upper[0] - arm_.lower[0]) / step[0]));
  std::vector<std::array<double, 2>> grid_path;
  for (std::size_t i = 0; i < srv.response.cell_ids.size(); ++i) {
    const int id = static_cast<int>(srv.response.cell_ids[i]) - 1;
    grid_path.push_back({arm_.lower[0] + (id % cols + 0.5) * step[0], arm_.lower[1] + (id / cols + 0.5) * step[1]});
  }
  grid_path.front() = {start[0], start[1]};
  grid_path.back() = {goal[0], goal[1]};
  const double bound = independent_check::stopAtEveryCornerLowerBound(grid_path, arm_);
  const double duration = srv.response.trajectory.points.back().time_from_start.toSec();
  std::printf("reference case: %.4f s, %zu points; stopping at every grid-path corner takes >= %.4f s\n", duration,
              srv.response.trajectory.points.size(), bound);
  EXPECT_LT(duration, bound) << srv.response.message;
}

TEST_F(PlannerNode, PublishesTrajectoryMarkersAndCSpace) {
  ASSERT_TRUE(setObstacles(kReference));
  std::mutex m;
  trajectory_msgs::JointTrajectory traj;
  visualization_msgs::MarkerArray markers;
  nav_msgs::OccupancyGrid grid;
  bool got_markers = false, got_grid = false;
  auto s1 = nh_.subscribe<trajectory_msgs::JointTrajectory>(
      "planned_trajectory", 1, [&](const trajectory_msgs::JointTrajectory::ConstPtr& msg) {
        std::lock_guard<std::mutex> l(m);
        traj = *msg;
      });
  auto s2 = nh_.subscribe<visualization_msgs::MarkerArray>("markers", 5,
                                                           [&](const visualization_msgs::MarkerArray::ConstPtr& msg) {
                                                             std::lock_guard<std::mutex> l(m);
                                                             markers = *msg;
                                                             got_markers = true;
                                                           });
  auto s3 = nh_.subscribe<nav_msgs::OccupancyGrid>("cspace", 5, [&](const nav_msgs::OccupancyGrid::ConstPtr& msg) {
    std::lock_guard<std::mutex> l(m);
    grid = *msg;
    got_grid = true;
  });
  const std::vector<double> start{-117 * kDeg, -117 * kDeg}, goal{117 * kDeg, 117 * kDeg};
  const Plan srv = call(jointRequest(start, goal, /*dry_run=*/false));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  // Wait until the published trajectory is this plan and the markers show it.
  bool done = false;
  for (int i = 0; i < 300 && !done; ++i) {
    ros::WallDuration(0.01).sleep();
    std::lock_guard<std::mutex> l(m);
    bool has_trace = false;
    for (const auto& mk : markers.markers) has_trace |= mk.ns == "tool_trace";
    done = traj.points.size() == srv.response.trajectory.points.size() && got_grid && has_trace;
  }
  ASSERT_TRUE(done) << "no trajectory/markers/cspace for the plan";
  std::lock_guard<std::mutex> l(m);
  EXPECT_EQ(traj.points.back().positions, srv.response.trajectory.points.back().positions);
  int cylinders = 0;
  for (const auto& mk : markers.markers) {
    if (mk.ns != "obstacles") continue;
    ++cylinders;
    EXPECT_EQ(mk.type, visualization_msgs::Marker::CYLINDER);
    const Disc& d = kReference.at(static_cast<std::size_t>(mk.id));
    EXPECT_NEAR(mk.pose.position.x, d.x, 1e-12);
    EXPECT_NEAR(mk.scale.x, 2 * d.r, 1e-12);
  }
  EXPECT_EQ(cylinders, 2);
  ASSERT_EQ(grid.info.width, 40u);
  ASSERT_EQ(grid.info.height, 40u);
  ASSERT_EQ(grid.data.size(), 1600u);
  // Blocked cells: every cell whose centre collides (independent check) must show as blocked;
  // the path cells are marked.
  int blocked = 0;
  for (int row = 0; row < 40; ++row)
    for (int col = 0; col < 40; ++col) {
      const int v = grid.data[row * 40 + col];
      blocked += v == 100;
      if (independent_check::margin(arm_, kReference, (-117 + 6 * col) * kDeg, (-117 + 6 * row) * kDeg) < 0)
        EXPECT_EQ(v, 100) << "cell " << row * 40 + col + 1;
    }
  EXPECT_GT(blocked, 50);
  for (std::uint32_t id : srv.response.cell_ids) EXPECT_EQ(grid.data[id - 1], 50) << id;
}

TEST_F(PlannerNode, JointSpaceErrorCodes) {
  ASSERT_TRUE(setObstacles(kReference));
  // Pointing straight at K1: the forearm runs through its centre.
  const double at_k1 = std::atan2(0.40, 0.35);
  ASSERT_LT(independent_check::margin(arm_, kReference, at_k1, 0.0), 0.0);
  struct Case {
    std::vector<double> start, goal;
    std::uint8_t code;
  } cases[] = {
      {{kNaN, 0.0}, {0.1, 0.1}, PlanResponse::INVALID_ARGUMENT},
      {{0.0, 0.0, 0.0}, {0.1, 0.1}, PlanResponse::INVALID_ARGUMENT},
      {{0.0}, {0.1, 0.1}, PlanResponse::INVALID_ARGUMENT},
      {{0.0, 0.0}, {0.1}, PlanResponse::INVALID_ARGUMENT},
      {{0.0, 0.0}, {0.1, std::numeric_limits<double>::infinity()}, PlanResponse::INVALID_ARGUMENT},
      {{2.5, 0.0}, {0.1, 0.1}, PlanResponse::START_OUT_OF_LIMITS},
      {{0.0, -2.2}, {0.1, 0.1}, PlanResponse::START_OUT_OF_LIMITS},
      {{0.0, 0.0}, {0.1, 2.2}, PlanResponse::GOAL_OUT_OF_LIMITS},
      {{at_k1, 0.0}, {0.1, 0.1}, PlanResponse::START_IN_COLLISION},
      {{0.1, 0.1}, {at_k1, 0.0}, PlanResponse::GOAL_IN_COLLISION},
  };
  for (const Case& c : cases) {
    const Plan srv = call(jointRequest(c.start, c.goal));
    EXPECT_FALSE(srv.response.success);
    EXPECT_EQ(static_cast<int>(srv.response.error_code), static_cast<int>(c.code)) << srv.response.message;
    EXPECT_FALSE(srv.response.message.empty());
    EXPECT_TRUE(srv.response.trajectory.points.empty());
  }
  // The node is still fine.
  const std::vector<double> start{-117 * kDeg, -117 * kDeg}, goal{117 * kDeg, 117 * kDeg};
  expectValid(call(jointRequest(start, goal)), kReference, start, goal);
}

TEST_F(PlannerNode, NoPathBehindAWall) {
  // A post next to the base blocks the upper arm around q1 = 0 for every q2: a wall in C-space.
  const std::vector<Disc> wall{{0.12, 0.0, 0.03}};
  ASSERT_TRUE(setObstacles(wall));
  const Plan srv = call(jointRequest({-60 * kDeg, 0.0}, {60 * kDeg, 0.0}));
  EXPECT_EQ(srv.response.error_code, PlanResponse::NO_PATH) << srv.response.message;
  EXPECT_NE(srv.response.message.find("reachable"), std::string::npos) << srv.response.message;
  const std::vector<double> s{-60 * kDeg, 0.0}, g{-90 * kDeg, 30 * kDeg};
  expectValid(call(jointRequest(s, g)), wall, s, g);
}

TEST_F(PlannerNode, CellBlockedAtThisResolution) {
  ASSERT_TRUE(setObstacles(kReference));
  // A configuration just clear of K1 (margin in (0, 2 mm)): its 6 deg cell also holds
  // colliding configurations, so the conservative grid blocks it.
  const double q1 = std::atan2(0.40, 0.35);
  double q2 = 0.0;
  for (double x = 0.0; x < 1.5; x += 1e-5) {
    const double m = independent_check::margin(arm_, kReference, q1, x);
    if (m > 1e-4 && m < 2e-3) {
      q2 = x;
      break;
    }
  }
  ASSERT_GT(q2, 0.0);
  Plan srv = call(jointRequest({q1, q2}, {-117 * kDeg, -117 * kDeg}));
  EXPECT_EQ(srv.response.error_code, PlanResponse::START_CELL_BLOCKED) << srv.response.message;
  srv = call(jointRequest({-117 * kDeg, -117 * kDeg}, {q1, q2}));
  EXPECT_EQ(srv.response.error_code, PlanResponse::GOAL_CELL_BLOCKED) << srv.response.message;
}

TEST_F(PlannerNode, CartesianGoals) {
  ASSERT_TRUE(setObstacles(kReference));
  const std::vector<double> start{-117 * kDeg, -117 * kDeg};
  for (const char* elbow : {"left", "right", "auto", ""}) {
    Plan srv = jointRequest(start, {});
    srv.request.goal_position.x = 0.45;
    srv.request.goal_position.y = 0.05;
    srv.request.elbow = elbow;
    srv = call(srv);
    expectValid(srv, kReference, start, {});
    if (!srv.response.success) continue;
    const auto& last = srv.response.trajectory.points.back().positions;
    double x, y;
    independent_check::tip(arm_, last[0], last[1], &x, &y);
    EXPECT_NEAR(x, 0.45, 1e-9) << elbow;
    EXPECT_NEAR(y, 0.05, 1e-9) << elbow;
    if (std::string(elbow) == "left") EXPECT_LT(last[1], 0.0);   // q2 < 0 is the left elbow
    if (std::string(elbow) == "right") EXPECT_GT(last[1], 0.0);
  }
  struct Case {
    double x, y;
    const char* elbow;
    std::uint8_t code;
  } cases[] = {
      {1.0, 0.0, "auto", PlanResponse::GOAL_UNREACHABLE},
      {0.05, 0.0, "auto", PlanResponse::GOAL_UNREACHABLE},      // inside the inner radius 0.1 m
      {0.35, 0.40, "auto", PlanResponse::GOAL_NO_VALID_SOLUTION},  // the tip inside K1
      {-0.55, 0.0, "right", PlanResponse::GOAL_NO_VALID_SOLUTION},  // behind the base: q1 beyond 120 deg
      {0.45, 0.05, "sideways", PlanResponse::INVALID_ARGUMENT},
      {kNaN, 0.05, "auto", PlanResponse::INVALID_ARGUMENT},
  };
  for (const Case& c : cases) {
    Plan srv = jointRequest(start, {});
    srv.request.goal_position.x = c.x;
    srv.request.goal_position.y = c.y;
    srv.request.elbow = c.elbow;
    srv = call(srv);
    EXPECT_FALSE(srv.response.success);
    EXPECT_EQ(static_cast<int>(srv.response.error_code), static_cast<int>(c.code))
        << c.x << " " << c.y << " " << c.elbow << ": " << srv.response.message;
  }
}

TEST_F(PlannerNode, BudgetExhaustedAndStopped) {
  ros::ServiceClient tight = nh_.serviceClient<Plan>("/tight/plan");
  ros::ServiceClient hurried = nh_.serviceClient<Plan>("/hurried/plan");
  ASSERT_TRUE(tight.waitForExistence(ros::Duration(20.0)));
  ASSERT_TRUE(hurried.waitForExistence(ros::Duration(20.0)));
  Plan srv = jointRequest({-117 * kDeg, -117 * kDeg}, {117 * kDeg, 117 * kDeg});
  ASSERT_TRUE(tight.call(srv));
  EXPECT_EQ(srv.response.error_code, PlanResponse::BUDGET_EXHAUSTED) << srv.response.message;
  srv = jointRequest({-117 * kDeg, -117 * kDeg}, {117 * kDeg, 117 * kDeg});
  ASSERT_TRUE(hurried.call(srv));
  EXPECT_EQ(srv.response.error_code, PlanResponse::STOPPED) << srv.response.message;
  EXPECT_EQ(srv.response.message, "stopped: planning_timeout of 1e-06 s elapsed in the grid search");
  EXPECT_GE(srv.response.total_planning_time, srv.response.planning_time);
}

TEST_F(PlannerNode, InvalidParametersKeepTheNodeFromStarting) {
  // The node under /broken has a grid step that does not divide the joint range; the one under
  // /broken_search asks for jump point search in centre mode.
  EXPECT_FALSE(ros::service::waitForService("/broken/plan", ros::Duration(3.0)));
  EXPECT_FALSE(ros::service::waitForService("/broken_search/plan", ros::Duration(1.0)));
}

TEST_F(PlannerNode, BadObstacleMessagesAreRejectedAndLogged) {
  ASSERT_TRUE(setObstacles(kReference));
  const ros::Time good = test_helpers::currentObstaclesStamp(plan_);
  std::mutex m;
  std::vector<std::string> logs;
  auto sub = nh_.subscribe<rosgraph_msgs::Log>("/rosout", 100, [&](const rosgraph_msgs::Log::ConstPtr& msg) {
    std::lock_guard<std::mutex> l(m);
    if (msg->name == "/scara_planner") logs.push_back(msg->msg);
  });
  ros::WallDuration(0.5).sleep();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::vector<Disc>> bad{{{0.3, 0.3, 0.05}, {kNaN, 0.0, 0.1}},
                                           {{inf, 0.0, 0.1}},
                                           {{0.3, 0.3, -0.01}},
                                           {{0.3, 0.3, kNaN}},
                                           {{0.3, 0.3, inf}},
                                           std::vector<Disc>(100000, Disc{0.5, 0.0, 0.01})};
  for (const auto& discs : bad) {
    EXPECT_FALSE(test_helpers::publishAndWait(obstacles_pub_, plan_, test_helpers::obstaclesMessage(discs), 0.3));
    ros::WallDuration(0.15).sleep();  // the node logs at most 10 lines a second
  }
  EXPECT_EQ(test_helpers::currentObstaclesStamp(plan_), good);
  // Still planning against the reference obstacles.
  const std::vector<double> start{-117 * kDeg, -117 * kDeg}, goal{117 * kDeg, 117 * kDeg};
  const Plan srv = call(jointRequest(start, goal));
  expectValid(srv, kReference, start, goal);
  const double at_k1 = std::atan2(0.40, 0.35);
  EXPECT_EQ(call(jointRequest({at_k1, 0.0}, goal)).response.error_code, PlanResponse::START_IN_COLLISION);
  ros::WallDuration(0.3).sleep();
  std::lock_guard<std::mutex> l(m);
  // One log line (at least) naming each rejected message's problem.
  for (const char* expected : {"circle 1 (x nan", "circle 0 (x inf", "radius -0.01)", "radius nan)", "radius inf)",
                               "capacity_exceeded: problem exceeds the fixed storage capacity; 100000 circles"}) {
    bool found = false;
    for (const auto& s : logs) found |= s.find("obstacles rejected") != std::string::npos && s.find(expected) != std::string::npos;
    EXPECT_TRUE(found) << "no log line with '" << expected << "'";
  }
}

TEST_F(PlannerNode, ObstaclesInOtherFrames) {
  tf2_ros::StaticTransformBroadcaster broadcaster;
  std::vector<geometry_msgs::TransformStamped> tfs(2);
  tfs[0].header.frame_id = "base_link";
  tfs[0].child_frame_id = "table";
  tfs[0].transform.translation.x = 0.1;
  tfs[0].transform.translation.y = -0.05;
  tfs[0].transform.translation.z = 0.4;
  const double yaw = 30 * kDeg;
  tfs[0].transform.rotation.z = std::sin(yaw / 2);
  tfs[0].transform.rotation.w = std::cos(yaw / 2);
  tfs[1].header.frame_id = "base_link";
  tfs[1].child_frame_id = "tilted";
  tfs[1].transform.rotation.x = std::sin(5 * kDeg);
  tfs[1].transform.rotation.w = std::cos(5 * kDeg);
  broadcaster.sendTransform(tfs);
  ros::WallDuration(0.5).sleep();

  // K1 and K2 expressed in the table frame: p_table = R(-yaw) (p_base - t).
  std::vector<Disc> in_table;
  for (const Disc& d : kReference) {
    const double x = d.x - 0.1, y = d.y + 0.05;
    in_table.push_back({std::cos(yaw) * x + std::sin(yaw) * y, -std::sin(yaw) * x + std::cos(yaw) * y, d.r});
  }
  bool taken = false;
  for (int attempt = 0; attempt < 5 && !taken; ++attempt) taken = setObstacles(in_table, "table");
  ASSERT_TRUE(taken);
  const std::vector<double> start{-117 * kDeg, -117 * kDeg}, goal{117 * kDeg, 117 * kDeg};
  expectValid(call(jointRequest(start, goal)), kReference, start, goal);
  const double at_k1 = std::atan2(0.40, 0.35);
  EXPECT_EQ(call(jointRequest({at_k1, 0.0}, goal)).response.error_code, PlanResponse::START_IN_COLLISION);

  const ros::Time before = test_helpers::currentObstaclesStamp(plan_);
  EXPECT_FALSE(setObstacles({{0.1, 0.1, 0.05}}, "tilted"));
  EXPECT_FALSE(setObstacles({{0.1, 0.1, 0.05}}, "nowhere"));
  EXPECT_EQ(test_helpers::currentObstaclesStamp(plan_), before);
}

TEST_F(PlannerNode, RandomRequestsAreCollisionFreeOrCorrectlyRefused) {
  const unsigned seed = std::getenv("SCARA_TEST_SEED") ? std::atoi(std::getenv("SCARA_TEST_SEED")) : 20240611u;
  std::printf("random requests: seed %u (set SCARA_TEST_SEED to replay)\n", seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-0.6, 0.6), rad(0.01, 0.09), q(-125 * kDeg, 125 * kDeg);
  int successes = 0;
  for (int scene = 0; scene < 8; ++scene) {
    std::vector<Disc> discs;
    const int n = 1 + static_cast<int>(rng() % 5);
    for (int i = 0; i < n; ++i) discs.push_back({pos(rng), pos(rng), rad(rng)});
    ASSERT_TRUE(setObstacles(discs));
    for (int r = 0; r < 25; ++r) {
      const std::vector<double> s{q(rng), q(rng)}, g{q(rng), q(rng)};
      const Plan srv = call(jointRequest(s, g));
      SCOPED_TRACE("scene " + std::to_string(scene) + " request " + std::to_string(r));
      if (srv.response.success) {
        ++successes;
        expectValid(srv, discs, s, g);
        continue;
      }
      // A refusal must agree with the independent check where that is unambiguous.
      const auto code = srv.response.error_code;
      const bool s_in = s[0] >= arm_.lower[0] && s[0] <= arm_.upper[0] && s[1] >= arm_.lower[1] && s[1] <= arm_.upper[1];
      const bool g_in = g[0] >= arm_.lower[0] && g[0] <= arm_.upper[0] && g[1] >= arm_.lower[1] && g[1] <= arm_.upper[1];
      const double ms = independent_check::margin(arm_, discs, s[0], s[1]);
      const double mg = independent_check::margin(arm_, discs, g[0], g[1]);
      if (!s_in) {
        EXPECT_EQ(code, PlanResponse::START_OUT_OF_LIMITS) << srv.response.message;
      } else if (!g_in) {
        EXPECT_EQ(code, PlanResponse::GOAL_OUT_OF_LIMITS) << srv.response.message;
      } else if (ms < -1e-9) {
        EXPECT_EQ(code, PlanResponse::START_IN_COLLISION) << srv.response.message;
      } else if (ms > 1e-9 && mg < -1e-9) {
        EXPECT_EQ(code, PlanResponse::GOAL_IN_COLLISION) << srv.response.message;
      } else if (ms > 1e-9 && mg > 1e-9) {
        EXPECT_TRUE(code == PlanResponse::START_CELL_BLOCKED || code == PlanResponse::GOAL_CELL_BLOCKED ||
                    code == PlanResponse::NO_PATH)
            << srv.response.message;
      }
    }
  }
  EXPECT_GT(successes, 20);
}

TEST_F(PlannerNode, ConcurrentCallsAllAnswerCorrectly) {
  ASSERT_TRUE(setObstacles(kReference));
  std::atomic<int> ok{0}, bad{0};
  std::vector<std::string> problems;
  std::mutex m;
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      // One persistent connection per thread, as doc/ros.md advises for frequent callers: the
      // node's handler answers every call, and a fresh connection per call adds only failures
      // of the transport.
      ros::ServiceClient client = nh_.serviceClient<Plan>("plan", true);
      if (!client.waitForExistence(ros::Duration(5.0))) {
        bad += 25;
        return;
      }
      for (int i = 0; i < 25; ++i) {
        // Alternate valid requests and errors.
        Plan srv = (i % 3 == 2) ? jointRequest({kNaN, 0.0}, {0.0, 0.0})
                                : jointRequest({-117 * kDeg, (-117 + 6 * t) * kDeg}, {117 * kDeg, (117 - 6 * i) * kDeg});
        if (!client.call(srv)) {
          ++bad;
          continue;
        }
        if (i % 3 == 2) {
          (srv.response.error_code == PlanResponse::INVALID_ARGUMENT ? ok : bad)++;
          continue;
        }
        const std::string why = srv.response.success
                                    ? independent_check::checkTrajectory(srv.response.trajectory, arm_, kReference)
                                    : srv.response.message;
        if (why.empty()) {
          ++ok;
        } else {
          ++bad;
          std::lock_guard<std::mutex> l(m);
          problems.push_back(why);
        }
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(bad.load(), 0) << (problems.empty() ? "" : problems.front());
  EXPECT_EQ(ok.load(), 100);
}

TEST_F(PlannerNode, EmptyStartUsesJointStates) {
  ASSERT_TRUE(setObstacles(kReference));
  ros::Publisher js_pub = nh_.advertise<sensor_msgs::JointState>("joint_states", 1, true);
  sensor_msgs::JointState js;
  js.name = {"joint2", "joint1"};
  js.position = {-33 * kDeg, -93 * kDeg};
  js.header.stamp = ros::Time::now();
  js_pub.publish(js);
  ASSERT_TRUE(test_helpers::waitForSubscribers(js_pub));
  Plan srv;
  for (int i = 0; i < 100; ++i) {
    srv = call(jointRequest({}, {100 * kDeg, 20 * kDeg}));
    if (srv.response.success) break;
    ros::WallDuration(0.02).sleep();
  }
  expectValid(srv, kReference, {-93 * kDeg, -33 * kDeg}, {100 * kDeg, 20 * kDeg});
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "planner_node_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
