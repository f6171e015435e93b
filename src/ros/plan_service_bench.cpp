// Benchmark: round trip of the `plan` service on the reference case (MR-401-600, K1 and K2,
// cell 1 -> cell 1600) from a C++ client over a persistent connection, dry_run so that nothing
// is published; then the same with K1 and K2 made of 10 000 circles of radius 5 mm
// (bench/many_circles.hpp), three sets in turn: the time from publishing each to the first plan
// on it, the plans answered meanwhile (against the previous set), and the round trip of later
// plans.
// Prints median/min/max in milliseconds, and the node's own
// planning_time (search) and total_planning_time (whole plan); a benchmark, so the only
// assertion is that every call succeeds. Run: rostest scara_planner plan_service_bench.test,
// or against a running node: rosrun scara_planner scara_planner_plan_service_bench
// [--calls N] [--many-calls N] (the 10 000-circle case needs planning_timeout above its whole plan).
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <scara_planner/CircleObstacles.h>
#include <scara_planner/Plan.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "many_circles.hpp"

namespace {
int g_calls = 1000;
int g_many_calls = 50;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

void report(const char* what, std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  std::printf("plan_service_bench: %s: %zu calls, median %.3f ms, min %.3f ms, max %.3f ms\n", what, ms.size(),
              ms[ms.size() / 2], ms.front(), ms.back());
}
}  // namespace

TEST(PlanServiceBench, ReferenceCaseRoundTrip) {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<scara_planner::CircleObstacles>("obstacles", 1, true);
  ASSERT_TRUE(ros::service::waitForService("plan", ros::Duration(30.0)));
  scara_planner::CircleObstacles obstacles;
  obstacles.header.stamp = ros::Time(4242, 0);
  for (const auto& c : {std::array<double, 3>{0.35, 0.40, 0.08}, {0.20, -0.42, 0.06}}) {
    scara_planner::Circle m;
    m.x = c[0];
    m.y = c[1];
    m.radius = c[2];
    obstacles.circles.push_back(m);
  }
  pub.publish(obstacles);

  ros::ServiceClient client = nh.serviceClient<scara_planner::Plan>("plan", /*persistent=*/true);
  scara_planner::Plan srv;
  srv.request.start = {-117 * kDeg, -117 * kDeg};
  srv.request.goal = {117 * kDeg, 117 * kDeg};
  srv.request.dry_run = true;
  for (int i = 0; i < 500; ++i) {  // until the node has the obstacles
    ASSERT_TRUE(client.call(srv));
    if (srv.response.obstacles_header.stamp == obstacles.header.stamp) break;
    ros::WallDuration(0.01).sleep();
  }
  ASSERT_EQ(srv.response.obstacles_header.stamp, obstacles.header.stamp);
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  std::printf("plan_service_bench: %zu cells, %zu trajectory points, core planning time %.3f ms\n",
              srv.response.cell_ids.size(), srv.response.trajectory.points.size(), srv.response.planning_time * 1e3);

  for (int i = 0; i < 20; ++i) ASSERT_TRUE(client.call(srv));  // warm-up
  std::vector<double> round_trip, planning;
  for (int i = 0; i < g_calls; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_TRUE(client.call(srv));
    round_trip.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    ASSERT_TRUE(srv.response.success) << srv.response.message;
    planning.push_back(srv.response.planning_time * 1e3);
  }
  report("round trip (persistent connection)", round_trip);
  report("core planning time inside the node", planning);  // planning_time: the search (label read by scripts/run_bench.sh)

  // A fresh connection per call, as `rosservice call` or a non-persistent client does.
  std::vector<double> fresh;
  for (int i = 0; i < std::min(g_calls, 200); ++i) {
    ros::ServiceClient once = nh.serviceClient<scara_planner::Plan>("plan");
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_TRUE(once.call(srv));
    fresh.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  report("round trip (new connection per call)", fresh);
}

TEST(PlanServiceBench, TenThousandCirclesRoundTrip) {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<scara_planner::CircleObstacles>("obstacles", 1, true);
  ASSERT_TRUE(ros::service::waitForService("plan", ros::Duration(30.0)));
  scara_planner::CircleObstacles obstacles;
  obstacles.header.stamp = ros::Time(4243, 0);
  for (const auto& c : many_circles::fillDiscs(many_circles::referenceDiscs(), 10000, 0.005, 22)) {
    scara_planner::Circle m;
    m.x = c.x;
    m.y = c.y;
    m.radius = c.radius;
    obstacles.circles.push_back(m);
  }
  // The same circles mirrored in y: a set of the same size that differs everywhere.
  scara_planner::CircleObstacles mirrored = obstacles;
  mirrored.header.stamp = ros::Time(4244, 0);
  for (auto& c : mirrored.circles) c.y = -c.y;
  ros::ServiceClient client = nh.serviceClient<scara_planner::Plan>("plan", /*persistent=*/true);
  scara_planner::Plan srv;
  srv.request.start = {-117 * kDeg, -117 * kDeg};
  srv.request.goal = {117 * kDeg, 117 * kDeg};
  srv.request.dry_run = true;
  // The node's connection to this new publisher first, so that its setup is not timed.
  for (int i = 0; i < 500 && pub.getNumSubscribers() == 0; ++i) ros::WallDuration(0.01).sleep();
  ASSERT_GT(pub.getNumSubscribers(), 0u);
  // Three new sets in turn (K1 and K2 of circles, mirrored, and again): plans go on while the
  // node takes each (against the previous set, as their obstacles_header says); the first
  // plan on the new set is timed apart. The first update also allocates the node's buffers.
  const char* names[] = {"first set", "second set", "third set"};
  for (int update = 0; update < 3; ++update) {
    scara_planner::CircleObstacles& msg = update == 1 ? mirrored : obstacles;
    msg.header.stamp.nsec = static_cast<std::uint32_t>(update);
    ASSERT_TRUE(client.call(srv));
    const ros::Time previous = srv.response.obstacles_header.stamp;
    const auto published = std::chrono::steady_clock::now();
    pub.publish(msg);
    std::vector<double> meanwhile;
    double first = -1.0, taken = -1.0;
    for (int i = 0; i < 20000; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      ASSERT_TRUE(client.call(srv));
      const auto t1 = std::chrono::steady_clock::now();
      const double ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
      if (srv.response.obstacles_header.stamp == msg.header.stamp) {
        first = ms;
        taken = std::chrono::duration<double, std::milli>(t1 - published).count();
        break;
      }
      ASSERT_EQ(srv.response.obstacles_header.stamp, previous);
      meanwhile.push_back(ms);
      ros::WallDuration(0.001).sleep();
    }
    ASSERT_EQ(srv.response.obstacles_header.stamp, msg.header.stamp);
    ASSERT_TRUE(srv.response.success) << srv.response.message;
    std::printf("plan_service_bench: 10 000 circles, %s: published -> first plan on them %.3f ms; that plan's "
                "round trip %.3f ms (search %.3f ms, whole plan %.3f ms)\n",
                names[update], taken, first, srv.response.planning_time * 1e3, srv.response.total_planning_time * 1e3);
    if (!meanwhile.empty())
      report((std::string("10 000 circles, ") + names[update] + ": round trip of the plans answered meanwhile").c_str(),
             meanwhile);
  }
  std::vector<double> round_trip, planning, total;
  for (int i = 0; i < g_many_calls; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_TRUE(client.call(srv));
    round_trip.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    ASSERT_TRUE(srv.response.success) << srv.response.message;
    planning.push_back(srv.response.planning_time * 1e3);
    total.push_back(srv.response.total_planning_time * 1e3);
  }
  report("10 000 circles: round trip (persistent connection)", round_trip);
  report("10 000 circles: search inside the node (planning_time)", planning);
  report("10 000 circles: whole plan inside the node (total_planning_time)", total);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "plan_service_bench", ros::init_options::AnonymousName);
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--calls") == 0) g_calls = std::max(1, std::atoi(argv[i + 1]));
    else if (std::strcmp(argv[i], "--many-calls") == 0) g_many_calls = std::max(1, std::atoi(argv[i + 1]));
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
