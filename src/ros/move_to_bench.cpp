// Benchmark: the move_to action's round trip on the reference case (MR-401-600, K1 and K2,
// cell 1 -> cell 1600) with the simulated arm, from a C++ actionlib client. Per goal: goal
// sent -> first feedback (PLANNING), first feedback -> first EXECUTING feedback (the planning
// phase as the client sees it), and the server's own planning_time (goal accepted -> motion
// started). Each goal is canceled once it executes and the arm is brought back to the start.
// Prints median/min/max in milliseconds; a benchmark, so the only assertions are that every
// goal is accepted and planned. Run: rostest scara_planner move_to_bench.test [goals:=N].
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <scara_planner/CircleObstacles.h>
#include <scara_planner/MoveToAction.h>
#include <scara_planner/Plan.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <string>
#include <vector>

namespace {

int g_goals = 100;
constexpr double kDeg = 3.14159265358979323846 / 180.0;
using Clock = std::chrono::steady_clock;
using Client = actionlib::SimpleActionClient<scara_planner::MoveToAction>;

void report(const char* what, std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  std::printf("move_to_bench: %s: %zu goals, median %.3f ms, min %.3f ms, max %.3f ms\n", what, ms.size(),
              ms[ms.size() / 2], ms.front(), ms.back());
}

struct Timing {
  std::mutex m;
  std::condition_variable cv;
  Clock::time_point first, executing;
  bool have_first = false, have_executing = false, done = false;
  std::string state;
  scara_planner::MoveToResult result;
};

}  // namespace

TEST(MoveToBench, ReferenceCaseRoundTrip) {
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
  ros::ServiceClient plan = nh.serviceClient<scara_planner::Plan>("plan");
  scara_planner::Plan srv;
  srv.request.start = {0.0, 0.0};
  srv.request.goal = {0.0, 0.0};
  srv.request.dry_run = true;
  for (int i = 0; i < 500 && srv.response.obstacles_header.stamp != obstacles.header.stamp; ++i) {
    ASSERT_TRUE(plan.call(srv));
    ros::WallDuration(0.01).sleep();
  }
  ASSERT_EQ(srv.response.obstacles_header.stamp, obstacles.header.stamp);

  Client client(nh, "move_to", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(30.0)));
  const std::vector<double> start{-117 * kDeg, -117 * kDeg}, goal{117 * kDeg, 117 * kDeg};
  auto run = [&](const std::vector<double>& q, bool cancel_when_executing, Timing* t) {
    scara_planner::MoveToGoal g;
    g.goal = q;
    const Clock::time_point sent = Clock::now();
    client.sendGoal(
        g,
        [t](const actionlib::SimpleClientGoalState& s, const scara_planner::MoveToResultConstPtr& r) {
          std::lock_guard<std::mutex> l(t->m);
          t->state = s.toString();
          if (r) t->result = *r;
          t->done = true;
          t->cv.notify_all();
        },
        Client::SimpleActiveCallback(),
        [t](const scara_planner::MoveToFeedbackConstPtr& f) {
          const Clock::time_point now = Clock::now();
          std::lock_guard<std::mutex> l(t->m);
          if (!t->have_first) {
            t->first = now;
            t->have_first = true;
          }
          if (f->phase == scara_planner::MoveToFeedback::EXECUTING && !t->have_executing) {
            t->executing = now;
            t->have_executing = true;
          }
          t->cv.notify_all();
        });
    std::unique_lock<std::mutex> l(t->m);
    if (cancel_when_executing) {
      t->cv.wait_for(l, std::chrono::seconds(10), [t] { return t->have_executing || t->done; });
      l.unlock();
      client.cancelGoal();
      l.lock();
    }
    t->cv.wait_for(l, std::chrono::seconds(30), [t] { return t->done; });
    return sent;
  };

  std::vector<double> to_first, planning_phase, server_planning;
  // actionlib's client now and then reports a goal of such a quick sequence as LOST (its status
  // missed in a status message); those repetitions are counted and left out.
  int lost = 0;
  for (int i = 0; i < g_goals + 5 && lost <= g_goals / 10; ++i) {  // the first 5 are warm-up
    Timing back;
    run(start, false, &back);
    ASSERT_TRUE(back.done);
    if (back.state == "LOST") {
      ++lost;
      ros::WallDuration(0.5).sleep();
      continue;
    }
    ASSERT_EQ(back.result.error_code, scara_planner::MoveToResult::OK)
        << "goal " << i << ": " << back.state << ", " << back.result.message;
    Timing t;
    const Clock::time_point sent = run(goal, true, &t);
    ASSERT_TRUE(t.done);
    if (t.state == "LOST") {
      ++lost;
      ros::WallDuration(0.5).sleep();
      continue;
    }
    ASSERT_TRUE(t.have_first && t.have_executing);
    ASSERT_EQ(t.result.error_code, scara_planner::MoveToResult::CANCELED)
        << "goal " << i << ": " << t.state << ", " << t.result.message;
    if (i < 5) continue;
    to_first.push_back(std::chrono::duration<double, std::milli>(t.first - sent).count());
    planning_phase.push_back(std::chrono::duration<double, std::milli>(t.executing - t.first).count());
    server_planning.push_back(t.result.planning_time * 1e3);
  }
  std::printf("move_to_bench: %d goals reported LOST by the client, left out\n", lost);
  ASSERT_LE(lost, g_goals / 10);
  ASSERT_FALSE(to_first.empty());
  report("goal sent -> first feedback (PLANNING)", to_first);
  report("first feedback -> first EXECUTING feedback", planning_phase);
  report("server planning_time (accepted -> motion started)", server_planning);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "move_to_bench", ros::init_options::AnonymousName);
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--goals") == 0) g_goals = std::max(1, std::atoi(argv[i + 1]));
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
