#include "plan_reply.hpp"

namespace scara_planner_ros {

sp::Status PlanReply::setTrajectory(const sp::Trajectory<>& t, double period, const JointNames& names,
                                    const std::string& frame_id) {
  if (sp::sampleCount(t, period) == 0) return sp::Status::kInvalidArgument;
  trajectory = t;
  sample_period = period;
  sampled = true;
  fields.trajectory.points.clear();
  fields.trajectory.header.frame_id = frame_id;
  fields.trajectory.joint_names.assign(names.begin(), names.end());
  return sp::Status::kOk;
}

scara_planner::PlanResponse toMessage(const PlanReply& reply) {
  scara_planner::PlanResponse msg = reply.fields;
  if (reply.sampled) {
    // The points of toMessage(states): the converter the node publishes trajectories with.
    sp::Buffer<sp::TrajectoryState, 0> samples;
    if (sp::sampleTrajectory(reply.trajectory, reply.sample_period, &samples) != sp::Status::kOk) samples.clear();
    msg.trajectory.points = toMessage(samples.data(), samples.size(), JointNames{}, "").points;
  }
  return msg;
}

}  // namespace scara_planner_ros
