// The words of the option enums, in one place for every front end (scenario files, the CLI,
// ROS parameters and requests): parseName() turns a word into the enum, toString() (beside
// each enum) turns it back. No allocation; an unknown word is refused, never guessed.
#pragma once

#include <cstring>

#include "scara_planner/astar.hpp"
#include "scara_planner/kinematics.hpp"
#include "scara_planner/planner.hpp"

namespace scara_planner {

namespace detail {
template <typename E, std::size_t N>
bool parseAmong(const char* word, const E (&values)[N], E* out) {
  if (!word) return false;
  for (E v : values) {
    if (std::strcmp(word, toString(v)) == 0) {
      *out = v;
      return true;
    }
  }
  return false;
}
}  // namespace detail

/// "conservative" or "center".
inline bool parseName(const char* word, CellMode* out) {
  static constexpr CellMode kAll[] = {CellMode::kConservative, CellMode::kCenter};
  return detail::parseAmong(word, kAll, out);
}
/// "joint_distance" or "motion_time".
inline bool parseName(const char* word, CostModel* out) {
  static constexpr CostModel kAll[] = {CostModel::kJointDistance, CostModel::kMotionTime};
  return detail::parseAmong(word, kAll, out);
}
/// "auto", "astar" or "jump_point".
inline bool parseName(const char* word, SearchAlgorithm* out) {
  static constexpr SearchAlgorithm kAll[] = {SearchAlgorithm::kAuto, SearchAlgorithm::kAStar,
                                             SearchAlgorithm::kJumpPoint};
  return detail::parseAmong(word, kAll, out);
}
/// "left", "right" or "auto" (a preference: either elbow, the faster).
inline bool parseName(const char* word, Elbow* out) {
  static constexpr Elbow kAll[] = {Elbow::kLeft, Elbow::kRight, Elbow::kAuto};
  return detail::parseAmong(word, kAll, out);
}

/// The accepted words, for messages: "conservative, center" and so on.
constexpr const char* namesOf(CellMode) { return "conservative, center"; }
constexpr const char* namesOf(CostModel) { return "joint_distance, motion_time"; }
constexpr const char* namesOf(SearchAlgorithm) { return "auto, astar, jump_point"; }
constexpr const char* namesOf(Elbow) { return "left, right, auto"; }

}  // namespace scara_planner
