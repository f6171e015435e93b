// The plan service's answer as the node fills it in: on the wire it is scara_planner/PlanResponse,
// byte for byte (same type name and MD5, so every client uses the generated Plan service), but
// its trajectory points are never built as JointTrajectoryPoint messages (three heap vectors
// each, built, serialised and freed on every call): they are sampled from the core trajectory
// while the answer is serialised (sp::forEachSample), straight into roscpp's buffer. Everything
// else is an ordinary PlanResponse in `fields`.
//
// roscpp serialises a service response with ros::serialization::Serializer<Response> and takes
// the service's type and MD5 from ros::service_traits, so the specialisations below are all it
// needs; the request stays the generated scara_planner::PlanRequest.
#pragma once

#include <ros/serialization.h>
#include <ros/service_traits.h>

#include <cstdint>
#include <string>

#include "conversions.hpp"
#include "messages.hpp"
#include "scara_planner/trajectory.hpp"

namespace scara_planner_ros {

struct PlanReply {
  /// Every field of the answer. While `sampled` is set, fields.trajectory.points is not sent:
  /// the points are the samples of `trajectory` every `sample_period`.
  scara_planner::PlanResponse fields;
  bool sampled = false;
  sp::Trajectory<> trajectory;
  double sample_period = 0.0;

  /// The points become the samples of `t` every `period` s (sp::sampleTrajectory's samples:
  /// positions, velocities, accelerations, time_from_start), with these joint names and frame.
  /// kInvalidArgument for a period sp::forEachSample refuses (the reply is then unchanged).
  sp::Status setTrajectory(const sp::Trajectory<>& t, double period, const JointNames& names,
                           const std::string& frame_id);
  /// Points the answer carries.
  std::size_t pointCount() const {
    return sampled ? sp::sampleCount(trajectory, sample_period) : fields.trajectory.points.size();
  }
};

/// The same answer as the generated message (the points built as messages), e.g. for a test
/// or to publish it.
scara_planner::PlanResponse toMessage(const PlanReply& reply);

/// Wire size of one point: positions, velocities, accelerations (a uint32 length and two
/// float64 each), an empty effort array (a uint32) and time_from_start (two int32).
constexpr std::uint32_t kSerializedPointBytes = 3 * (4 + 2 * 8) + 4 + 8;

namespace detail {
/// A ROS trait of PlanReply that answers what `Of` (the same trait of a generated type) does.
template <typename Of>
struct TraitAs {
  static const char* value() { return Of::value(); }
  static const char* value(const PlanReply&) { return value(); }
};
}  // namespace detail

}  // namespace scara_planner_ros

namespace ros {
namespace message_traits {  // the message: scara_planner/PlanResponse
template <>
struct IsMessage<scara_planner_ros::PlanReply> : TrueType {};
template <>
struct MD5Sum<scara_planner_ros::PlanReply> : scara_planner_ros::detail::TraitAs<MD5Sum<scara_planner::PlanResponse>> {};
template <>
struct DataType<scara_planner_ros::PlanReply>
    : scara_planner_ros::detail::TraitAs<DataType<scara_planner::PlanResponse>> {};
template <>
struct Definition<scara_planner_ros::PlanReply>
    : scara_planner_ros::detail::TraitAs<Definition<scara_planner::PlanResponse>> {};
}  // namespace message_traits

namespace service_traits {  // the service: scara_planner/Plan
template <>
struct MD5Sum<scara_planner_ros::PlanReply> : scara_planner_ros::detail::TraitAs<MD5Sum<scara_planner::Plan>> {};
template <>
struct DataType<scara_planner_ros::PlanReply> : scara_planner_ros::detail::TraitAs<DataType<scara_planner::Plan>> {};
}  // namespace service_traits

namespace serialization {
/// Writes the fields in scara_planner/PlanResponse's order; only the points differ in where
/// they come from. Write only: the node never reads its own answers.
template <>
struct Serializer<scara_planner_ros::PlanReply> {
  template <typename Stream>
  static void write(Stream& stream, const scara_planner_ros::PlanReply& r) {
    const scara_planner::PlanResponse& f = r.fields;
    stream.next(f.success);
    stream.next(f.error_code);
    stream.next(f.message);
    stream.next(f.trajectory.header);
    stream.next(f.trajectory.joint_names);
    if (r.sampled) {
      stream.next(static_cast<std::uint32_t>(r.pointCount()));
      // The period was accepted by setTrajectory, so this cannot fail.
      (void)scara_planner::forEachSample(r.trajectory, r.sample_period, [&stream](const scara_planner::TrajectoryState& s) {
        for (const scara_planner::JointVector* v : {&s.q, &s.qd, &s.qdd}) {
          stream.next(std::uint32_t{2});
          stream.next(v->x());
          stream.next(v->y());
        }
        stream.next(std::uint32_t{0});  // effort
        stream.next(ros::Duration(s.t));
      });
    } else {
      stream.next(f.trajectory.points);
    }
    stream.next(f.cell_ids);
    stream.next(f.planning_time);
    stream.next(f.total_planning_time);
    stream.next(f.obstacles_header);
  }

  static std::uint32_t serializedLength(const scara_planner_ros::PlanReply& r) {
    const scara_planner::PlanResponse& f = r.fields;
    std::uint32_t n = serializationLength(f.success) + serializationLength(f.error_code) +
                      serializationLength(f.message) + serializationLength(f.trajectory.header) +
                      serializationLength(f.trajectory.joint_names);
    n += r.sampled ? 4 + static_cast<std::uint32_t>(r.pointCount()) * scara_planner_ros::kSerializedPointBytes
                   : serializationLength(f.trajectory.points);
    return n + serializationLength(f.cell_ids) + serializationLength(f.planning_time) +
           serializationLength(f.total_planning_time) + serializationLength(f.obstacles_header);
  }
};
}  // namespace serialization
}  // namespace ros
