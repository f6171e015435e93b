// A stand-in for a joint_trajectory_controller in the rostests: takes trajectory_msgs/
// JointTrajectory on `command` (a new one replaces the old from its header.stamp, 0 = now) and
// publishes joint_states at 100 Hz: the commanded positions, linearly interpolated between
// points, delayed by ~lag seconds, plus an offset on joint 1 that grows with the time into the
// trajectory to ~final_offset rad at its end (an arm that falls short); with ~silent true it
// publishes nothing. The three parameters are read on every
// command, so a test sets them before sending a goal. ~initial_positions: where it starts.
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <algorithm>
#include <mutex>
#include <vector>

namespace {

struct FakeController {
  std::mutex m;
  trajectory_msgs::JointTrajectory traj;
  ros::Time start;
  std::vector<double> hold{0.0, 0.0};
  double lag = 0.0, final_offset = 0.0;
  bool silent = false;
  ros::NodeHandle pnh{"~"};

  void command(const trajectory_msgs::JointTrajectory::ConstPtr& msg) {
    std::lock_guard<std::mutex> l(m);
    const ros::Time now = ros::Time::now();
    hold = positionAt(now);  // an empty command holds where the arm is
    traj = *msg;
    start = msg->header.stamp.isZero() ? now : msg->header.stamp;
    pnh.param("lag", lag, 0.0);
    pnh.param("final_offset", final_offset, 0.0);
    pnh.param("silent", silent, false);
  }

  /// Commanded positions at time `at` (expects the mutex held).
  std::vector<double> positionAt(const ros::Time& at) const {
    if (traj.points.empty()) return hold;
    const double t = (at - start).toSec();
    const auto& p = traj.points;
    if (t <= p.front().time_from_start.toSec()) return t < 0.0 ? hold : p.front().positions;
    for (std::size_t i = 1; i < p.size(); ++i) {
      const double t1 = p[i].time_from_start.toSec();
      if (t <= t1) {
        const double t0 = p[i - 1].time_from_start.toSec();
        const double w = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
        return {(1 - w) * p[i - 1].positions[0] + w * p[i].positions[0],
                (1 - w) * p[i - 1].positions[1] + w * p[i].positions[1]};
      }
    }
    return p.back().positions;
  }

  bool state(std::vector<double>* q) {
    std::lock_guard<std::mutex> l(m);
    if (silent) return false;
    const ros::Time now = ros::Time::now();
    *q = positionAt(now - ros::Duration(lag));
    if (!traj.points.empty()) {
      const double end = traj.points.back().time_from_start.toSec();
      const double share = end > 0.0 ? std::max(0.0, std::min(1.0, (now - start).toSec() / end)) : 1.0;
      (*q)[0] += final_offset * share;
    }
    return true;
  }
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "fake_controller");
  ros::NodeHandle nh;
  FakeController fc;
  fc.pnh.param("initial_positions", fc.hold, fc.hold);
  ros::Subscriber sub = fc.pnh.subscribe("command", 10, &FakeController::command, &fc);
  ros::Publisher pub = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
  ros::AsyncSpinner spinner(1);
  spinner.start();
  ros::WallRate rate(100.0);
  while (ros::ok()) {
    std::vector<double> q;
    if (fc.state(&q)) {
      sensor_msgs::JointState js;
      js.header.stamp = ros::Time::now();
      js.name = {"joint1", "joint2"};
      js.position = q;
      pub.publish(js);
    }
    rate.sleep();
  }
  return 0;
}
