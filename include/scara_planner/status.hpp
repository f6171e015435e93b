// Status codes returned by every fallible call of the core. The core never throws: expected
// failures come back as a Status, programmer errors go to SCARA_PLANNER_ASSERT.
#pragma once

#include <cstdint>

#ifndef SCARA_PLANNER_ASSERT
#include <cassert>
/// Checks a programmer-error precondition. Override it (define before including any core
/// header) to route violations into firmware fault handling.
#define SCARA_PLANNER_ASSERT(cond) assert(cond)
#endif

namespace scara_planner {

/// Result of every fallible call of the core; converts to text with toString() and toKey().
enum class Status : std::uint8_t {
  kOk = 0,                ///< success
  kInvalidRobot,          ///< link lengths/radii or joint limits non-finite, negative or empty
  kInvalidGrid,           ///< step non-finite, non-positive, not dividing the range, or too many cells
  kInvalidObstacle,       ///< circle with a non-finite centre or a negative/non-finite radius
  kInvalidArgument,       ///< a non-finite configuration or option, or a stale obstacle handle
  kNotConfigured,         ///< a planning call before a successful configure()
  kStartOutOfLimits,      ///< the start configuration is outside the joint limits
  kGoalOutOfLimits,       ///< the goal configuration is outside the joint limits
  kStartInCollision,      ///< the exact start configuration collides
  kGoalInCollision,       ///< the exact goal configuration collides
  kStartCellBlocked,      ///< start is free but its cell (or the join to its centre) is not
  kGoalCellBlocked,       ///< goal is free but its cell (or the join to its centre) is not
  kNoPath,                ///< the start's free component does not contain the goal cell
  kBudgetExhausted,       ///< the expansion budget ran out before the goal was reached
  kStopped,               ///< the caller's stop predicate asked the search to end
  kCapacityExceeded,      ///< the problem does not fit the fixed-size storage
  kGoalUnreachable,       ///< a Cartesian goal outside the arm's annulus of reach
  kGoalNoValidSolution,   ///< a Cartesian goal whose IK solutions all violate limits or collide
  kTrajectoryFailed,      ///< no valid time parameterisation (limits non-positive, ...)
};

/// Human-readable sentence for a status.
constexpr const char* toString(Status s) {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kInvalidRobot: return "invalid robot parameters";
    case Status::kInvalidGrid: return "invalid grid parameters";
    case Status::kInvalidObstacle: return "invalid obstacle";
    case Status::kInvalidArgument: return "invalid argument";
    case Status::kNotConfigured: return "planner not configured";
    case Status::kStartOutOfLimits: return "start configuration outside the joint limits";
    case Status::kGoalOutOfLimits: return "goal configuration outside the joint limits";
    case Status::kStartInCollision: return "start configuration is in collision";
    case Status::kGoalInCollision: return "goal configuration is in collision";
    case Status::kStartCellBlocked:
      return "start is collision-free but its grid cell is blocked at this resolution (a finer grid may help)";
    case Status::kGoalCellBlocked:
      return "goal is collision-free but its grid cell is blocked at this resolution (a finer grid may help)";
    case Status::kNoPath: return "no collision-free path exists on the grid";
    case Status::kBudgetExhausted: return "expansion budget exhausted before reaching the goal";
    case Status::kStopped: return "search stopped by the caller";
    case Status::kCapacityExceeded: return "problem exceeds the fixed storage capacity";
    case Status::kGoalUnreachable: return "Cartesian goal is outside the reach of the arm";
    case Status::kGoalNoValidSolution:
      return "no inverse-kinematics solution of the Cartesian goal is within limits and collision-free";
    case Status::kTrajectoryFailed: return "time parameterisation failed";
  }
  return "unknown status";
}

/// Stable snake_case key (used in JSON output and ROS error names).
constexpr const char* toKey(Status s) {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kInvalidRobot: return "invalid_robot";
    case Status::kInvalidGrid: return "invalid_grid";
    case Status::kInvalidObstacle: return "invalid_obstacle";
    case Status::kInvalidArgument: return "invalid_argument";
    case Status::kNotConfigured: return "not_configured";
    case Status::kStartOutOfLimits: return "start_out_of_limits";
    case Status::kGoalOutOfLimits: return "goal_out_of_limits";
    case Status::kStartInCollision: return "start_in_collision";
    case Status::kGoalInCollision: return "goal_in_collision";
    case Status::kStartCellBlocked: return "start_cell_blocked";
    case Status::kGoalCellBlocked: return "goal_cell_blocked";
    case Status::kNoPath: return "no_path";
    case Status::kBudgetExhausted: return "budget_exhausted";
    case Status::kStopped: return "stopped";
    case Status::kCapacityExceeded: return "capacity_exceeded";
    case Status::kGoalUnreachable: return "goal_unreachable";
    case Status::kGoalNoValidSolution: return "goal_no_valid_solution";
    case Status::kTrajectoryFailed: return "trajectory_failed";
  }
  return "unknown";
}

/// True for statuses caused by malformed parameters rather than by the planning problem.
constexpr bool isInputError(Status s) {
  return s == Status::kInvalidRobot || s == Status::kInvalidGrid || s == Status::kInvalidObstacle ||
         s == Status::kInvalidArgument || s == Status::kNotConfigured ||
         s == Status::kCapacityExceeded;
}

}  // namespace scara_planner
