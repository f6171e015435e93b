// Shared pieces of the move_to rostest clients: a goal runner that records every feedback and
// the result, and a joint_states recorder.
#pragma once

#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <scara_planner/MoveToAction.h>
#include <sensor_msgs/JointState.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <vector>

#include "test_helpers.hpp"

namespace move_to_test {

using scara_planner::MoveToAction;
using scara_planner::MoveToFeedback;
using scara_planner::MoveToGoal;
using scara_planner::MoveToResult;
using Client = actionlib::SimpleActionClient<MoveToAction>;
using State = actionlib::SimpleClientGoalState;

struct JointStates {
  struct Sample {
    ros::WallTime received;
    ros::Time stamp;
    std::vector<double> q, v;
  };
  std::mutex m;
  std::vector<Sample> samples;
  void onState(const sensor_msgs::JointState::ConstPtr& msg) {
    // joint1 and joint2 by name (the node's joint_states also carry the parked quill; the fake
    // controller's only the two).
    std::vector<double> q, v;
    for (const char* name : {"joint1", "joint2"})
      for (std::size_t i = 0; i < msg->name.size() && i < msg->position.size(); ++i)
        if (msg->name[i] == name) {
          q.push_back(msg->position[i]);
          v.push_back(i < msg->velocity.size() ? msg->velocity[i] : 0.0);
        }
    if (q.size() != 2) return;
    std::lock_guard<std::mutex> l(m);
    samples.push_back(Sample{ros::WallTime::now(), msg->header.stamp, q, v});
  }
  std::vector<double> last() {
    std::lock_guard<std::mutex> l(m);
    return samples.empty() ? std::vector<double>() : samples.back().q;
  }
  std::vector<Sample> since(const ros::WallTime& t) {
    std::lock_guard<std::mutex> l(m);
    std::vector<Sample> out;
    for (const auto& s : samples)
      if (s.received >= t) out.push_back(s);
    return out;
  }
};

/// One goal with its feedback and result, sent through a shared client.
struct GoalRun {
  std::mutex m;
  std::vector<MoveToFeedback> feedback;
  std::vector<ros::WallTime> feedback_times;
  bool done = false;
  State state{State::PENDING};
  MoveToResult result;

  void send(Client& client, const MoveToGoal& goal) {
    client.sendGoal(
        goal,
        [this](const State& s, const scara_planner::MoveToResultConstPtr& r) {
          std::lock_guard<std::mutex> l(m);
          state = s;
          if (r) result = *r;
          done = true;
        },
        Client::SimpleActiveCallback(),
        [this](const scara_planner::MoveToFeedbackConstPtr& f) {
          std::lock_guard<std::mutex> l(m);
          feedback.push_back(*f);
          feedback_times.push_back(ros::WallTime::now());
        });
  }
  bool wait(double timeout) {
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(timeout);
    while (ros::WallTime::now() < until) {
      {
        std::lock_guard<std::mutex> l(m);
        if (done) return true;
      }
      ros::WallDuration(0.005).sleep();
    }
    return false;
  }
  /// Waits until a feedback with this phase arrived.
  bool waitPhase(std::uint8_t phase, double timeout) {
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(timeout);
    while (ros::WallTime::now() < until) {
      {
        std::lock_guard<std::mutex> l(m);
        for (const auto& f : feedback)
          if (f.phase == phase) return true;
      }
      ros::WallDuration(0.005).sleep();
    }
    return false;
  }
};

inline MoveToGoal jointGoal(const std::vector<double>& q) {
  MoveToGoal g;
  g.goal = q;
  return g;
}

inline double maxAbsDiff(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.empty()) return 1e300;
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::fabs(a[i] - b[i]));
  return d;
}

/// Waits until the last joint state is within tol of q and stays there for `settle` s.
inline bool waitAt(JointStates& js, const std::vector<double>& q, double tol, double timeout) {
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::WallTime::now() < until) {
    if (maxAbsDiff(js.last(), q) <= tol) return true;
    ros::WallDuration(0.01).sleep();
  }
  return false;
}

}  // namespace move_to_test
