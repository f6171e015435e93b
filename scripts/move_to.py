#!/usr/bin/python3
"""Moves the arm with the scara_planner node's move_to action and prints its feedback.

Usage (with the node running and the workspace's setup.bash sourced):
  scripts/move_to.py --goal-deg 60 -30                 # joint goal, degrees
  scripts/move_to.py --position 0.4 0.2 --elbow left   # tool-tip goal, metres in the base frame
  scripts/move_to.py --goal-deg 100 100 --cancel-after 0.8
  scripts/move_to.py --goal-deg 60 60 --then-deg -30 70 --after 0.6   # preempt by a second goal
Exits 0 when the (last) goal succeeded, 1 otherwise.
"""
import argparse
import math
import sys

import actionlib
import rospy
from actionlib_msgs.msg import GoalStatus
from scara_planner.msg import MoveToAction, MoveToFeedback, MoveToGoal

PHASES = {MoveToFeedback.PLANNING: "planning", MoveToFeedback.EXECUTING: "executing",
          MoveToFeedback.REPLANNING: "replanning", MoveToFeedback.STOPPING: "stopping"}

STATES = {GoalStatus.PENDING: "PENDING", GoalStatus.ACTIVE: "ACTIVE", GoalStatus.PREEMPTED: "PREEMPTED",
          GoalStatus.SUCCEEDED: "SUCCEEDED", GoalStatus.ABORTED: "ABORTED", GoalStatus.REJECTED: "REJECTED",
          GoalStatus.RECALLED: "RECALLED", GoalStatus.LOST: "LOST"}


def make_goal(args, joints_deg):
    goal = MoveToGoal()
    if joints_deg is not None:
        goal.goal = [math.radians(v) for v in joints_deg]
    else:
        goal.goal_position.x, goal.goal_position.y = args.position
        goal.elbow = args.elbow
    return goal


def print_feedback(fb):
    def deg(values):
        return "(" + ", ".join("%.2f" % math.degrees(v) for v in values) + ")"
    print("  %-10s progress %5.1f %%  %.3f s left  desired %s deg  actual %s deg  replans %d" % (
        PHASES.get(fb.phase, str(fb.phase)), 100.0 * fb.progress, fb.time_remaining,
        deg(fb.desired_positions), deg(fb.actual_positions), fb.replans))


def print_result(name, client):
    result = client.get_result()
    state = STATES.get(client.get_state(), str(client.get_state()))
    if result is None:
        print("%s: %s, no result" % (name, state))
        return False
    print("%s: %s, error_code %d: %s" % (name, state, result.error_code, result.message))
    print("  planning %.4f s, executed %.3f s, final %s rad (commanded %s rad), replans %d" % (
        result.planning_time, result.executed_duration, list(result.final_positions),
        list(result.final_desired_positions), result.replans))
    return result.error_code == 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    target = parser.add_mutually_exclusive_group(required=True)
    target.add_argument("--goal-deg", nargs=2, type=float, metavar=("Q1", "Q2"))
    target.add_argument("--position", nargs=2, type=float, metavar=("X", "Y"))
    parser.add_argument("--elbow", default="auto", help="left | right | auto (with --position)")
    parser.add_argument("--cancel-after", type=float, metavar="S", help="cancel the goal after S seconds")
    parser.add_argument("--then-deg", nargs=2, type=float, metavar=("Q1", "Q2"),
                        help="a second joint goal that preempts the first")
    parser.add_argument("--after", type=float, default=0.5, metavar="S", help="when to send --then-deg (s)")
    parser.add_argument("--action", default="move_to", help="action name (default move_to)")
    args = parser.parse_args(rospy.myargv()[1:])

    rospy.init_node("move_to_client", anonymous=True)
    client = actionlib.SimpleActionClient(args.action, MoveToAction)
    if not client.wait_for_server(rospy.Duration(10.0)):
        print("no %s action server" % args.action, file=sys.stderr)
        return 1
    client.send_goal(make_goal(args, args.goal_deg), feedback_cb=print_feedback)
    if args.cancel_after is not None:
        if not client.wait_for_result(rospy.Duration(args.cancel_after)):
            print("canceling")
            client.cancel_goal()
    elif args.then_deg is not None:
        if not client.wait_for_result(rospy.Duration(args.after)):
            # A second client, so that the first one still receives its (preempted) result.
            second = actionlib.SimpleActionClient(args.action, MoveToAction)
            second.wait_for_server(rospy.Duration(10.0))
            second.send_goal(make_goal(args, args.then_deg), feedback_cb=print_feedback)
            client.wait_for_result(rospy.Duration(10.0))
            print_result("first goal", client)
            second.wait_for_result()
            return 0 if print_result("second goal", second) else 1
    client.wait_for_result()
    return 0 if print_result("goal", client) else 1


if __name__ == "__main__":
    sys.exit(main())
