// scara_planner node: see doc/ros.md for its topics, service and parameters.
#include <ros/ros.h>

#include "move_to_server.hpp"
#include "planner_ros.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "scara_planner");
  ros::NodeHandle nh, pnh("~");
  scara_planner_ros::PlannerRos node(nh, pnh);
  if (!node.ok()) return 1;
  scara_planner_ros::MoveToServer move_to(nh, pnh, &node);
  if (!move_to.ok()) return 1;
  // Several threads: a long plan must not hold up obstacle updates or execution (they still
  // serialise on the planner's mutex, but tf lookups and message handling do not).
  ros::AsyncSpinner spinner(4);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
